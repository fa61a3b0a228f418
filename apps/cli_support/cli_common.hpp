#pragma once
// Pieces every eclat subcommand shares: size and view parsing, exit codes.
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include <CLI/CLI.hpp>

#include <vector>

#include "render/offscreen_renderer.hpp"
#include "render/renderer.hpp"
#include "graph/view_mode.hpp"

namespace eclat::cli {

// Exit codes: 0 success, 1 a test (snapshot) failed, 2 bad input or an error.
inline constexpr int kExitOk = 0;
inline constexpr int kExitTestFailure = 1;
inline constexpr int kExitBadInput = 2;

// "1280x720" → {1280, 720}; throws Error for anything else or sizes outside 1..16384.
glm::ivec2 parse_size(const std::string& text);
ViewMode parse_view(const std::string& text);

// What every drawing command accepts: which view, which maps, which displacement.
struct FrameOptions {
    std::string view;
    bool no_ao = false, no_normal = false, no_height = false;
    std::string displacement;
    bool shadows = false;
};
void add_frame_options(CLI::App& cmd, FrameOptions& options);
// The pipeline choices the offscreen commands share: --pipeline and --pass NAME=on|off.
struct PipelineOptions {
    std::string pipeline;
    std::vector<std::string> passes;
};
void add_pipeline_options(CLI::App& cmd, PipelineOptions& options);
// Fills request.pipeline and request.pass_enabled; a malformed --pass throws.
void apply_pipeline_options(const PipelineOptions& options, OffscreenRequest& request);

// The frame settings for `scene`: the scene's own view unless --view is given.
FrameSettings frame_settings(const FrameOptions& options, const Scene& scene);
// What the options change in the scene itself: --shadows makes every light cast shadows (the
// pipeline's shadow pass then draws its light's map; glTF files carry no shadow flag).
void apply_scene_options(const FrameOptions& options, Scene& scene);

// --camera NAME: a named camera of the scene ("cameras", a glTF camera's node or camera name)
// or a number, the Nth camera (0-based) of a glTF file rendered directly.
struct CameraOptions {
    std::string camera;
};
void add_camera_options(CLI::App& cmd, CameraOptions& options);
// Sets the scene's camera from --camera; an unknown name throws, listing the scene's cameras.
void apply_camera_options(const CameraOptions& options, Scene& scene);

}  // namespace eclat::cli

namespace eclat::cli {

// glTF animation on every verb that renders: --animation NAME|INDEX (0-based) and --time
// SECONDS (glTF sampler time). Neither given: each placement keeps its scene file's
// "animation", else the file's rest pose.
struct AnimationOptions {
    std::string clip;
    std::string time;  // as typed; empty = not given
};
void add_animation_options(CLI::App& cmd, AnimationOptions& options);
// The --time value (nullopt when not given); throws Error for anything but a finite number.
std::optional<float> animation_time(const AnimationOptions& options);
// Sets the clip and time on every AnimationPlayer, poses the scene (scene/animation.hpp) and
// lets the camera follow (the automatic camera frames the pose drawn). Throws Error for an
// --animation no placement has, unless `lenient` (contact-sheet: files without it stay at rest).
void apply_animation_options(const AnimationOptions& options, Scene& scene, bool lenient = false);

}  // namespace eclat::cli

namespace eclat::cli {

// The display transform and shadow switch every verb that renders takes: --exposure STOPS,
// --tonemap none|neutral|aces|agx|filmic (over the scene's "exposure"/"tonemap", which are over the
// pass graph's) and --no-shadows (no shadow map at all, whatever the lights ask); --no-direct
// draws the full pass graph where it has a direct path (graph/direct_path.hpp), to compare.
struct DisplayOptions {
    std::optional<double> exposure;
    std::string exposure_camera;  // --exposure-camera f/N,T,ISO (graph/camera_exposure.hpp)
    std::string tonemap;
    bool no_shadows = false;
    bool no_direct = false;
    bool no_shader_variants = false;  // --no-shader-variants: each pass's all-features program
    std::string look;  // --look NAME: a Filmic look (graph/tone_mapping.hpp), only with filmic in effect
};
void add_display_options(CLI::App& cmd, DisplayOptions& options);
// Writes the options into the frame settings (they override the scene and the pass graph there).
void apply_display_options(const DisplayOptions& options, FrameSettings& settings);

}  // namespace eclat::cli

namespace eclat::cli {

// --size for a verb that renders one camera: "WIDTHxHEIGHT" as parse_size, or "WIDTH" alone, the
// height then following the camera's own aspect (glTF aspectRatio, else 16:9).
glm::ivec2 parse_output_size(const std::string& text, const CameraSettings& camera);

}  // namespace eclat::cli
