#pragma once
// A render pipeline as declared in scenes/pipelines/*.json: resources, programs and passes in
// declaration order. Plain data that the JSON parser fills (or code builds directly); the graph
// compiler derives the execution order from it. Every value keeps where it came from so that
// errors found later, in compile(), still name file:line:col and the JSON pointer.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "core/error.hpp"
#include "graph/formats.hpp"
#include "graph/tone_mapping.hpp"

namespace eclat {

// The final image (window back buffer or headless target). Passes may write it, never read it.
inline constexpr std::string_view kOutputResource = "$output";
// $output counts as this format when checking slots.
inline constexpr Format kOutputFormat = Format::rgba8;
inline constexpr int kMaxColorAttachments = 8;
// The largest texture edge a resource may have, absolute or resolved at an output size; the same
// bound as the output's (kMaxOutputDimension, engine/platform), which this layer cannot include.
inline constexpr int kMaxTextureDimension = 16384;

struct ResourceDesc {
    std::string name;
    Format format = Format::rgba8;
    float scale = 1.0f;      // multiple of the output size (or of `relative_to`'s); used when `size` is {0, 0}
    glm::ivec2 size{0, 0};   // absolute size in pixels, or {0, 0} for a relative size
    // The resource whose size `scale` multiplies; empty = the output. Resolve sizes with
    // resolved_size() (resource_size.hpp), which follows these chains.
    std::string relative_to;
    int mips = 1;
    int layers = 1;
    bool imported = false;   // contents come from outside the graph (read before any write is fine)
    SourceLocation where;
    SourceLocation relative_to_where;

    bool is_absolute() const { return size.x > 0; }
};

struct ProgramDesc {
    std::string name;
    std::string vertex;
    std::string fragment;
    std::string tess_control;  // empty = stage absent (tessControl and tessEval come together)
    std::string tess_eval;
    std::string geometry;
    // Values as GLSL text: numbers as written, booleans as 1/0 so `#if NAME` works.
    std::map<std::string, std::string> defines;
    SourceLocation where;
};

enum class Cull { back, front, none };
enum class Blend { none, alpha, additive };

struct RasterState {
    bool depth_test = true;
    bool depth_write = true;
    Cull cull = Cull::back;
    Blend blend = Blend::none;
};

// "camera", "lights" (every shadow-casting light: the pass renders their shadow maps) or
// "light:N" (the Nth shadow-casting light's alone).
struct ViewRef {
    enum class Kind { camera, light };
    Kind kind = Kind::camera;
    int light = 0;  // when kind == light: N, or -1 for "lights"
};

struct PassLocations {
    SourceLocation pass, name, type, program, depth, clear_color, clear_depth, filter;
    std::vector<SourceLocation> read, color, views;  // one per entry of PassDesc::read / color / only_in_views
    // One per entry of PassDesc::read: the "sampler" value, or an empty location for a plain name.
    std::vector<SourceLocation> read_samplers;
};

// How a scene or debug pass submits meshes: as triangles, or as their vertices alone (for debug
// passes whose geometry shader expands each vertex, such as the TBN lines).
enum class DrawMode { triangles, points };

// Which meshes a scene or debug pass draws, by material: a shadow pass wants only casters, a
// transparency pass only blended materials. Names in JSON: "all", "opaque", "masked",
// "blended", "opaqueAndMasked", "shadowCasters".
enum class DrawFilter { all, opaque, masked, blended, opaque_and_masked, shadow_casters };
std::string_view draw_filter_name(DrawFilter filter);
std::vector<std::string> draw_filter_names();  // in enum order, for "did you mean" and "expected one of"

struct PassDesc {
    std::string name;
    std::string type;                // a pass type name (see pass_types.hpp)
    std::string program;             // empty = none
    std::vector<std::string> read;   // sampled resources
    // Parallel to `read`: the GLSL sampler uniform each input binds to ({"resource": ...,
    // "sampler": "uShadowMap"}), or "" for a plain name (bound by position only, unit 5 + i).
    std::vector<std::string> read_samplers;
    std::vector<std::string> color;  // colour attachments, in attachment order
    std::string depth;               // depth attachment; empty = none
    std::optional<glm::vec4> clear_color;  // clears every colour attachment
    std::optional<float> clear_depth;
    RasterState state;
    bool enabled = true;
    // Set by apply_pass_throughs(): this pass was disabled and now runs as a copy of its input
    // (its type is then "blit").
    bool pass_through = false;
    // Set by plan_direct_path() (direct_path.hpp): this scene pass writes $output with a depth
    // attachment, the tone map merged into its program. Never set from JSON.
    bool direct_output = false;
    // With direct_output: the copy of `program` that writes linear display colour for an sRGB
    // view of the output, which encodes it (GL_FRAMEBUFFER_SRGB). Never set from JSON.
    std::string srgb_target_program;
    DrawMode draw = DrawMode::triangles;  // the pass type's default unless "draw" is given
    DrawFilter filter = DrawFilter::all;  // scene and debug passes only
    // Run only when the frame shows one of these view modes (empty = always). A skipped pass
    // draws nothing, so it must draw on top of its targets rather than clear them.
    std::vector<std::string> only_in_views;
    ViewRef view;
    PassLocations where;
};

struct PassGraph {
    std::string file;                     // the file that was loaded (includes are merged in)
    std::vector<ResourceDesc> resources;  // included files first; within a file sorted by name
    std::vector<ProgramDesc> programs;    // likewise
    std::vector<PassDesc> passes;         // declaration order, included files first
    std::string linear_output;            // resource holding the linear HDR image; empty = none
    // The view modes (--view) this pipeline can show; empty = all. A frame asking for another
    // is refused rather than drawn half-configured (deferred's G-buffer has no UVs, say).
    std::vector<std::string> views;
    std::vector<SourceLocation> views_where;
    SourceLocation linear_output_where;
    SourceLocation passes_where;          // the loaded file's "passes", for whole-graph errors
    // "exposure" (stops) and "tonemap": the output pass's defaults, under the scene's and the
    // command line's (docs/pass-graph.md).
    DisplaySettings display;

    const ResourceDesc* find_resource(std::string_view name) const;
    const ProgramDesc* find_program(std::string_view name) const;
};

}  // namespace eclat
