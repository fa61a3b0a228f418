#include "cli_common.hpp"

#include <regex>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/suggest.hpp"
#include "platform/graphics_context.hpp"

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
    cmd.add_flag("--shadows", o.shadows, "Every light casts shadows (the pipeline's shadow pass renders light 0's map)");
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

}  // namespace eclat::cli
