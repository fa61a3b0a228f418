#include "cli_common.hpp"

#include <algorithm>
#include <cmath>
#include <regex>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/suggest.hpp"
#include "graph/camera_exposure.hpp"
#include "platform/graphics_context.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_instance.hpp"
#include "scene/scene_cameras.hpp"
#include "render/frame/frame_builder.hpp"

namespace eclat::cli {

glm::ivec2 parse_size(const std::string& text) {
    static const std::regex re(R"((\d{1,6})[xX](\d{1,6}))");
    std::smatch m;
    if (!std::regex_match(text, m, re)) throw Error("--size: expected WIDTHxHEIGHT such as 1280x720, got '" + text + "'");
    glm::ivec2 size{std::stoi(m[1]), std::stoi(m[2])};
    const std::uint64_t max_edge = limit(Limit::render_edge);
    if (static_cast<std::uint64_t>(size.x) > max_edge || static_cast<std::uint64_t>(size.y) > max_edge)
        throw Error("--size: " + text + " is larger than " + limit_text(Limit::render_edge));
    try {
        check_output_size(size);
    } catch (const Error& e) {
        throw Error("--size: " + e.message());
    }
    return size;
}

ViewMode parse_view(const std::string& text) {
    if (auto mode = parse_view_mode(text)) return *mode;
    std::string list;
    for (const auto& n : view_mode_names()) list += (list.empty() ? "" : ", ") + n;
    throw Error("--view: unknown view '" + text + "'" + did_you_mean(text, view_mode_names()) + "; expected one of: " + list);
}

void add_frame_options(CLI::App& cmd, FrameOptions& o) {
    std::string views;
    for (const auto& n : view_mode_names()) views += (views.empty() ? "" : ", ") + n;
    cmd.add_option("--view", o.view, "Show one component or input alone: " + views);
    cmd.add_flag("--no-ao", o.no_ao, "Switch ambient-occlusion maps off for every material");
    cmd.add_flag("--no-normal", o.no_normal, "Switch normal maps off for every material");
    cmd.add_flag("--no-height", o.no_height, "Switch height maps (and displacement) off for every material");
    cmd.add_option("--displacement", o.displacement, "Override every material's displacement: vertex, tessellated, off")
        ->check(CLI::IsMember({"vertex", "tessellated", "off"}));
    cmd.add_flag("--shadows", o.shadows, "Every light casts shadows (up to 4 a frame, in scene order; docs/shadows.md)");
}

void add_pipeline_options(CLI::App& cmd, PipelineOptions& o) {
    cmd.add_option("--pipeline", o.pipeline, "Pass graph file overriding the scene's pipeline");
    cmd.add_option("--pass", o.passes, "Switch a pipeline pass on or off before it compiles: NAME=on or NAME=off (repeatable)");
}

void apply_pipeline_options(const PipelineOptions& o, OffscreenRequest& request) {
    if (!o.pipeline.empty()) request.pipeline = std::filesystem::path(o.pipeline);
    static const std::regex re(R"(([^=]+)=(on|off))");
    for (const auto& text : o.passes) {
        std::smatch m;
        if (!std::regex_match(text, m, re)) throw Error("--pass: expected NAME=on or NAME=off, got '" + text + "'");
        request.pass_enabled[m[1]] = m[2] == "on";
    }
}

void apply_scene_options(const FrameOptions& o, Scene& scene) {
    if (o.shadows) scene.world.view<Light>().each([](Entity, Light& light) { light.cast_shadows = true; });
}

FrameSettings frame_settings(const FrameOptions& o, const Scene& scene) {
    FrameSettings s;
    s.view = o.view.empty() ? scene.view : parse_view(o.view);
    s.maps.occlusion = !o.no_ao;
    s.maps.normal = !o.no_normal;
    s.maps.height = !o.no_height;
    if (o.displacement == "vertex") s.displacement = Displacement::vertex;
    if (o.displacement == "tessellated") s.displacement = Displacement::tessellated;
    if (o.displacement == "off") s.displacement = Displacement::off;
    return s;
}

void add_camera_options(CLI::App& cmd, CameraOptions& o) {
    cmd.add_option("--camera", o.camera,
                   "Render from a named camera (the scene's \"cameras\", a glTF camera's node or camera name), or N: the Nth "
                   "camera (0-based) of a glTF file");
}

void apply_camera_options(const CameraOptions& o, Scene& scene) {
    if (!o.camera.empty()) select_camera(scene, o.camera);
}

}  // namespace eclat::cli

namespace eclat::cli {

void add_animation_options(CLI::App& cmd, AnimationOptions& o) {
    cmd.add_option("--animation", o.clip, "glTF animation to pose: its name or 0-based index (default: the first, with --time)");
    cmd.add_option("--time", o.time, "Animation time in seconds (glTF sampler time; loops past the clip's end)");
}

std::optional<float> animation_time(const AnimationOptions& o) {
    if (o.time.empty()) return std::nullopt;
    std::size_t used = 0;
    double t = 0.0;
    try {
        t = std::stod(o.time, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != o.time.size() || !std::isfinite(t) || std::abs(t) > 1e9)
        throw Error("--time: expected a number of seconds such as 1.25, got '" + o.time + "'");
    return static_cast<float>(t);
}

void apply_animation_options(const AnimationOptions& o, Scene& scene, bool lenient) {
    AnimationChoice choice{o.clip, animation_time(o)};
    bool has_clip = choice.clip.empty();
    scene.world.view<AnimationPlayer>().each(
        [&](Entity, const AnimationPlayer& p) { has_clip = has_clip || find_clip(*p.clips, choice.clip) >= 0; });
    if ((!choice.clip.empty() || choice.time) && (has_clip || !lenient)) choose_animation(scene.world, choice);
    pose_scene(scene);
    refresh_camera(scene);
}

}  // namespace eclat::cli

namespace eclat::cli {

void add_display_options(CLI::App& cmd, DisplayOptions& o) {
    CLI::Option* stops = cmd.add_option("--exposure", o.exposure,
                                        "Exposure in stops (linear × 2^STOPS), like Blender's Film exposure")
                             ->check(CLI::Range(-kMaxExposureStops, kMaxExposureStops));
    cmd.add_option("--exposure-camera", o.exposure_camera,
                   "Exposure of a physical camera, APERTURE,SHUTTER,ISO (f/8,1/125,100): EV100 = log2(N²/t) − log2(ISO/100), "
                   "Blender's Film exposure 0 = EV100 9.15")
        ->check([](const std::string& text) {
            std::string why;
            return parse_camera_exposure(text, &why) ? std::string() : why;
        })
        ->excludes(stops);
    std::string names;
    for (const auto& n : tone_mapper_names()) names += (names.empty() ? "" : "|") + n;
    cmd.add_option("--tonemap", o.tonemap, "Tone mapper: " + names + " (none clips, Blender's Standard view)")
        ->check(CLI::IsMember(tone_mapper_names()));
    cmd.add_flag("--no-shadows", o.no_shadows, "No shadow maps, whatever the lights ask (glTF lights cast by default)");
    cmd.add_flag("--no-direct", o.no_direct,
                 "Draw the whole pass graph (scene pass into its HDR target, then the tone map) where the graph has a "
                 "direct path (`eclat graph` says), to compare");
    cmd.add_flag("--no-shader-variants", o.no_shader_variants,
                 "Draw with each pass's all-features program (one program, runtime branches for every map, light and "
                 "view) instead of a shader variant per feature set and light set: the fallback, and to compare");
    cmd.add_option("--look", o.look,
                   "Filmic's look, as in Blender 3.4 (needs --tonemap filmic, or a scene/graph's): " + filmic_look_choices())
        ->check([](const std::string& text) {
            return parse_filmic_look(text) ? std::string()
                                           : "unknown Filmic look '" + text + "'; expected one of " + filmic_look_choices();
        });
}

void apply_display_options(const DisplayOptions& o, FrameSettings& settings) {
    if (o.exposure) settings.display.exposure = static_cast<float>(*o.exposure);
    std::string why;
    if (!o.exposure_camera.empty())
        settings.display.exposure = static_cast<float>(camera_exposure_stops(*parse_camera_exposure(o.exposure_camera, &why)));
    if (!o.tonemap.empty()) settings.display.tonemap = parse_tone_mapper(o.tonemap);
    if (o.no_shadows) settings.shadows = false;
    if (o.no_direct) settings.direct_path = false;
    if (o.no_shader_variants) settings.shader_variants = false;
    if (!o.look.empty()) {
        settings.display.look = parse_filmic_look(o.look);
        settings.display.look_where = SourceLocation("--look");
        // Beside a --tonemap of another curve it is wrong whatever the scene says.
        if (settings.display.tonemap && *settings.display.tonemap != ToneMapper::filmic &&
            *settings.display.look != FilmicLook::none)
            throw Error(settings.display.look_where, "a look of the Filmic view needs --tonemap filmic, not --tonemap " +
                                                         tone_mapper_name(*settings.display.tonemap));
    }
}

}  // namespace eclat::cli

namespace eclat::cli {

glm::ivec2 parse_output_size(const std::string& text, const CameraSettings& camera) {
    static const std::regex width_only(R"(\d{1,6})");
    if (!std::regex_match(text, width_only)) return parse_size(text);
    const int width = std::stoi(text);
    const int height = std::max(1, static_cast<int>(std::lround(width / camera_aspect(camera))));
    return parse_size(std::to_string(width) + "x" + std::to_string(height));
}

}  // namespace eclat::cli
