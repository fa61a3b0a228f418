#include "graph/direct_path.hpp"

#include <algorithm>

#include <glm/vec3.hpp>

#include "graph/editor_passes.hpp"

namespace eclat {

namespace {

bool writes(const PassDesc& pass, std::string_view resource) {
    return std::find(pass.color.begin(), pass.color.end(), resource) != pass.color.end() || pass.depth == resource;
}

bool reads(const PassDesc& pass, std::string_view resource) {
    return std::find(pass.read.begin(), pass.read.end(), resource) != pass.read.end();
}

bool ends_with(const std::string& s, std::string_view tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// tonemap.frag as shipped (by name in the shader library or beside a graph), with no variant.
bool is_plain_tone_map(const ProgramDesc& program) {
    auto shipped = [](const std::string& file, std::string_view name) {
        return file == name || ends_with(file, "/" + std::string(name));
    };
    return shipped(program.fragment, "tonemap.frag") && shipped(program.vertex, "fullscreen.vert") && program.defines.empty() &&
           program.geometry.empty() && program.tess_control.empty();
}

DirectPathPlan refuse(std::string reason) { return DirectPathPlan{std::nullopt, std::move(reason)}; }

}  // namespace

DirectPathPlan plan_direct_path(const PassGraph& graph) {
    if (has_editor_passes(graph)) return refuse("the graph has the editor's passes");
    const PassDesc* tone_map = nullptr;
    for (const PassDesc& pass : graph.passes) {
        if (!pass.enabled || !writes(pass, kOutputResource)) continue;
        if (tone_map) return refuse("more than one pass writes $output");
        tone_map = &pass;
    }
    if (!tone_map) return refuse("no pass writes $output");
    const ProgramDesc* tone_program = graph.find_program(tone_map->program);
    if (tone_map->type != "fullscreen" || !tone_program || !is_plain_tone_map(*tone_program) || tone_map->read.size() != 1 ||
        !tone_map->only_in_views.empty())
        return refuse("the pass writing $output ('" + tone_map->name +
                      "') is not the plain tone map (fullscreen.vert + tonemap.frag reading one resource)");
    // A sampler name other than tonemap.frag's is an error only the executor finds (GL): the
    // full graph must run to report it.
    if (tone_map->read_samplers.size() == 1 && !tone_map->read_samplers[0].empty() && tone_map->read_samplers[0] != "u_hdr")
        return refuse("the tone map binds '" + tone_map->read[0] + "' to sampler '" + tone_map->read_samplers[0] +
                      "', which tonemap.frag does not declare");
    const std::string hdr = tone_map->read[0];

    const PassDesc* scene = nullptr;
    std::vector<const PassDesc*> view_only;
    for (const PassDesc& pass : graph.passes) {
        if (!pass.enabled || &pass == tone_map) continue;
        if (reads(pass, hdr)) return refuse("pass '" + pass.name + "' reads '" + hdr + "' besides the tone map");
        if (!writes(pass, hdr)) continue;
        if (!pass.only_in_views.empty()) {
            view_only.push_back(&pass);
            continue;
        }
        if (scene) return refuse("more than one pass draws '" + hdr + "' in every view");
        scene = &pass;
    }
    if (!scene) return refuse("no pass draws '" + hdr + "' in every view");
    const ProgramDesc* scene_program = graph.find_program(scene->program);
    if (scene->type != "scene" || scene->view.kind != ViewRef::Kind::camera || scene->color.size() != 1 ||
        scene->color[0] != hdr || scene->depth.empty() || !scene_program || scene->state.blend != Blend::none)
        return refuse("pass '" + scene->name + "' is not a camera scene pass drawing '" + hdr + "' alone with depth");
    // The output has the output's size, so the depth target must too (the tone map's
    // texelFetch at gl_FragCoord already asks the same of the HDR target).
    for (const std::string& name : {hdr, scene->depth}) {
        const ResourceDesc* r = graph.find_resource(name);
        if (!r || r->is_absolute() || r->scale != 1.0f || !r->relative_to.empty() || r->imported || r->layers != 1)
            return refuse("'" + name + "' is not a plain target at the output's size");
    }
    if (!scene->clear_color || glm::vec3(*scene->clear_color) != glm::vec3(0.0f))
        return refuse("pass '" + scene->name + "' does not clear '" + hdr + "' to black");
    for (const PassDesc* pass : view_only)
        if (pass->type != "debug") return refuse("view-only pass '" + pass->name + "' is not a debug pass");

    DirectPath direct;
    direct.scene_pass = scene->name;
    direct.merged_pass = tone_map->name;
    direct.hdr = hdr;
    for (const PassDesc* pass : view_only) {
        direct.dropped.push_back(pass->name);
        for (const auto& view : pass->only_in_views)
            if (std::find(direct.full_views.begin(), direct.full_views.end(), view) == direct.full_views.end())
                direct.full_views.push_back(view);
    }

    PassGraph& out = direct.graph;
    out = graph;
    std::erase_if(out.passes, [&](const PassDesc& pass) {
        return pass.name == direct.merged_pass ||
               std::find(direct.dropped.begin(), direct.dropped.end(), pass.name) != direct.dropped.end();
    });
    std::erase_if(out.resources, [&](const ResourceDesc& r) { return r.name == hdr; });
    out.linear_output.clear();

    // A program of its own, so the two-pass graph's program (and its cache entry) stays as it is.
    ProgramDesc program = *scene_program;
    std::string name = program.name + "+direct";
    while (out.find_program(name)) name += "+";
    program.name = name;
    program.defines[kDirectOutputDefine] = "1";
    ProgramDesc srgb_program = program;
    srgb_program.name = name + "+srgb";
    while (out.find_program(srgb_program.name)) srgb_program.name += "+";
    srgb_program.defines[kSrgbTargetDefine] = "1";
    const std::string srgb_name = srgb_program.name;
    out.programs.push_back(std::move(program));
    out.programs.push_back(std::move(srgb_program));

    for (PassDesc& pass : out.passes) {
        if (pass.name != direct.scene_pass) continue;
        pass.color = {std::string(kOutputResource)};
        pass.program = name;
        pass.srgb_target_program = srgb_name;
        pass.clear_color = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // the tone map writes alpha 1
        pass.direct_output = true;
    }
    return DirectPathPlan{std::move(direct), ""};
}

std::string describe_direct_path(const DirectPathPlan& plan) {
    if (!plan.direct) return "direct path: off (" + plan.reason + ")";
    const DirectPath& d = *plan.direct;
    std::string line = "direct path: '" + d.scene_pass + "' writes $output with '" + d.merged_pass + "' merged in, no '" + d.hdr +
                       "' target";
    if (!d.dropped.empty()) {
        std::string views;
        for (const auto& v : d.full_views) views += (views.empty() ? "" : ", ") + v;
        line += "; the full graph for the view(s) " + views;
    }
    line += "; the full graph for linear output, blended materials, a non-analytic tone mapper, windows and --no-direct";
    return line;
}

}  // namespace eclat
