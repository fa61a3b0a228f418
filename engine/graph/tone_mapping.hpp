#pragma once
// The display transform's choices: exposure in stops and a tone-mapping curve, settable by the
// pass graph, the scene and the command line (CLI over scene over pass graph). Names only; the
// curves live in render/frame/tone_curves.hpp (CPU mirror) and shaders/include/tonemap.glsl.
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace eclat {

class JsonObject;  // core/json.hpp

// The TONEMAP_* values of shaders/include/tonemap.glsl.
enum class ToneMapper {
    none = 0,     // clamp to [0, 1]: Blender's Standard view; the lab's analytic default
    neutral = 1,  // Khronos PBR Neutral
    aces = 2,     // ACES RRT + ODT, Stephen Hill's fit
    agx = 3,      // AgX base contrast (Blender 4's default view), the Filament/three.js fit
    filmic = 4,   // Blender 3's Filmic view, look None: OpenColorIO tables (assets/filmic_tables.hpp)
};

const std::vector<std::string>& tone_mapper_names();  // "none", "neutral", "aces", "agx", "filmic"
std::optional<ToneMapper> parse_tone_mapper(const std::string& name);
std::string tone_mapper_name(ToneMapper mapper);

// A pure function of the pixel (no table): these may be merged into another pass's shader.
// Filmic samples its OpenColorIO table on a texture unit of its own, so it keeps the separate
// tone-map pass.
inline bool tone_mapper_is_analytic(ToneMapper mapper) { return mapper != ToneMapper::filmic; }

// Blender 3.4's looks of the Filmic view (its config's names, which its menu shows; Blender 2.8x
// called them "Filmic - High Contrast" and so on, also accepted). `none` is the view alone; every other one is the config's look transform
// run as Blender runs it (assets/filmic_tables.hpp), even "Medium Contrast", whose
// transform is empty but still sends the image through the Filmic Log space twice in Blender.
enum class FilmicLook {
    none = 0,
    very_low_contrast,
    low_contrast,
    medium_low_contrast,
    medium_contrast,
    medium_high_contrast,
    high_contrast,
    very_high_contrast,
};

// The config's names: "None", "Very Low Contrast", …, "Very High Contrast".
const std::vector<std::string>& filmic_look_names();
std::string filmic_look_name(FilmicLook look);
// A config name, the older "Filmic - NAME", or the same in lower case with hyphens for spaces
// ("high-contrast", "filmic-high-contrast"); nullopt for anything else.
std::optional<FilmicLook> parse_filmic_look(const std::string& text);
// One line listing what parse_filmic_look takes, for error messages and --help.
std::string filmic_look_choices();

// What one layer (pass graph, scene or command line) says; unset = the layer below decides.
struct DisplaySettings {
    std::optional<float> exposure;  // stops, like Blender's Film ▸ Exposure: linear × 2^exposure
    std::optional<ToneMapper> tonemap;
    // Filmic's look: only where the tone mapper in effect is filmic. A layer that sets a tonemap
    // also sets the look (unset = none), so a command line's --tonemap replaces a scene's pair.
    std::optional<FilmicLook> look{};
    SourceLocation look_where{};  // where `look` was set ("--look", or a file and its /look pointer)
};

// `over` where it says something, else `under`; a tonemap in `over` takes its look along.
DisplaySettings layered(const DisplaySettings& over, const DisplaySettings& under);

// One file's "tonemap" and "look" (scene or pass graph, at the top level), layered over what
// `display` holds (an including file's keys are read after its includes). A "look" other than
// "None" beside a "tonemap" that is not "filmic" is an error at /look.
void read_tonemap_and_look(JsonObject& root, DisplaySettings& display);

// The look in effect for fully layered settings: none unless set; throws Error at look_where
// when a look other than none is set and the tone mapper in effect is not filmic.
FilmicLook effective_look(const DisplaySettings& display);

// Exposure values are bounded so 2^exposure stays a finite, non-zero float16-safe factor.
inline constexpr double kMaxExposureStops = 24.0;

}  // namespace eclat
