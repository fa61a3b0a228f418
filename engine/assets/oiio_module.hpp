#pragma once
// The one door to OpenImageIO (internal to engine/assets). OpenImageIO and the ~260 shared
// libraries it pulls in are not linked into eclat: they live in a module, libeclat_oiio.so
// (built from engine/assets/oiio/), that load_oiio_module() dlopen()s the first time a process needs
// it (EXR/HDR/TIFF and other formats beyond PNG and JPEG, Yee and non-PNG snapshot comparisons,
// text). A start that needs none of that (eclat --help, info, graph, check, a render of PNG/JPEG
// textures to PNG, a snapshot run against PNG goldens) never loads it.
//
// The table below is the whole interface. Both sides are built by the same build with the same
// compiler and standard library, so std::string crosses it; exceptions and eclat's own symbols
// do not (the module links nothing of ours, so there is one limits table, one error type, and
// every check that uses them stays on this side). A failing call returns false or nullptr and
// puts a message, without the file's name, in `error`.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace eclat::oiio_module {

// Bumped whenever the table changes, so a stale module from another build is refused.
inline constexpr int kApiVersion = 3;

// What a file's header says. `type`: 0 = 8-bit, 1 = 16-bit, 2 = float (half, float and double
// are read as float), the order of PixelType in image.hpp.
struct ImageHeader {
    int width = 0;
    int height = 0;
    int channels = 0;
    int type = 0;
};

struct Reader;  // an open ImageInput (and, for bytes in memory, the proxy it reads from)

struct CompareRequest {
    double threshold = 0.0;  // per channel, in [0, 1]
    bool yee = false;        // also count Yee's perceptually different pixels (they replace `failing`)
    // Fill CompareReport::diff_rgba8 when the images do not match: more than
    // max_failing_fraction of the pixels fail (the rule image_compare.cpp passes them by).
    bool want_diff = false;
    double max_failing_fraction = 0.0;
};

struct CompareReport {
    bool size_mismatch = false;
    double max_error = 0.0;
    double mean_error = 0.0;
    long long failing = 0;  // over the threshold, or visibly different (yee)
    int unreadable = 0;     // when compare() fails reading a file: 1 the actual one, 2 the expected one
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> diff_rgba8;  // heat map, width × height RGBA8, when asked for
};

// Blender 3's Filmic view ("Filmic" on display "sRGB", look None) as OpenColorIO runs it, split
// into its two stages so a shader can repeat them exactly: a log2 shaper over [log2_min,
// log2_max] indexing a cube_size³ RGB cube (the config's Linear → "Filmic Log" stage, its nodes
// sampled through OCIO; OCIO interpolates it tetrahedrally), then a curve_size-entry 1D curve over
// [0, 1] (the view's base-contrast file, linear interpolation) whose output is the display value
// (sRGB-encoded). Cube index: (b × n + g) × n + r.
//
// With a look, Blender (intern/opencolorio) puts the config's LookTransform (Linear → the look's
// process space "Filmic Log") before the view, whose colour space starts from Linear again: the
// image goes through the cube, the look's two curves, Filmic Log's to_reference (an inverse lg2),
// then the cube and the base curve once more. `look` holds the per-channel middle part, from the
// first cube's output to the second cube's shaper coordinate in [0, 1] (curve_size entries over
// [0, look_max], linear interpolation, clamped); empty for look None. look_max is 1 where the
// look's first curve clamps there (every look but the empty "Medium Contrast"), else the cube's
// largest output (1/0.66: nothing clamps it before the second cube).
struct FilmicTables {
    float log2_min = 0.0f;
    float log2_max = 0.0f;
    int cube_size = 0;
    std::vector<float> cube;  // cube_size³ × 3
    std::vector<float> curve;
    std::vector<float> look;
    float look_max = 1.0f;
};

struct Api {
    int version = kApiVersion;
    // Opens `name` (a file when `data` is null; else `size` encoded bytes whose format `name`'s
    // extension picks) and reads its header.
    Reader* (*open)(const char* name, const std::uint8_t* data, std::size_t size, ImageHeader* header, std::string* error);
    // Decodes all pixels to RGBA (grey → RGB replicated, missing alpha = 1) in the header's type,
    // straight alpha, into `rgba` (width × height × 4 components).
    bool (*read_rgba)(Reader* reader, void* rgba, std::string* error);
    void (*close)(Reader* reader);
    // Writes RGBA (8-bit, or float when `f32`) to `path` as the format `format` names ("exr").
    bool (*save)(const char* path, const char* format, int width, int height, bool f32, const void* rgba, std::string* error);
    // Compares a render (RGBA8 at `actual_rgba8`, width × height) or, when that is null, the file
    // `actual_path`, with the file `expected_path`.
    bool (*compare)(const char* actual_path, const std::uint8_t* actual_rgba8, int width, int height, const char* expected_path,
                    const CompareRequest* request, CompareReport* report, std::string* error);
    // Draws `text` over an RGBA8 image in place at (x, y): the baseline's left end, or, with
    // `centre_y`, the left end of the line's vertical centre. False (no error) when no font
    // named `font` (a path or a name in OpenImageIO's font path) can be used.
    bool (*draw_text)(std::uint8_t* rgba8, int width, int height, int x, int y, const char* text, int font_px, const char* font,
                      const float* colour, int colour_channels, bool centre_y, std::string* error);
    // Reads Blender's OCIO config at `config_path` and fills `tables` (see FilmicTables) for the
    // config's look named `look` ("" = None); false when the config has no sRGB/Filmic view of
    // that two-stage shape or no such look.
    bool (*bake_filmic)(const char* config_path, const char* look, FilmicTables* tables, std::string* error);
    // The whole view with `look` ("" = None) through OCIO's own processor, built as Blender 3.4
    // builds its display processor, in place on `count` linear RGB triples (the reference the
    // tables are tested against).
    bool (*apply_filmic)(const char* config_path, const char* look, float* rgb, std::size_t count, std::string* error);
};

}  // namespace eclat::oiio_module

// The module's one exported symbol: its table, or null when `api_version` is not its own.
extern "C" const eclat::oiio_module::Api* eclat_oiio_module_api(int api_version);

namespace eclat {
// The module, loaded once per process (thread-safe). Throws Error naming `needed_for` (a file,
// or what needs the module) and every path it tried when the module cannot be found or loaded.
// Where it looks, first match wins: $ECLAT_OIIO_MODULE (that path only, when set), the
// executable's folder, ../lib/eclat beside it (an installed layout), this build's own copy.
const oiio_module::Api& load_oiio_module(const std::string& needed_for);
}  // namespace eclat
