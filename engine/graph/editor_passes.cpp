#include "graph/editor_passes.hpp"

namespace eclat {

namespace {

// Built in code, so every location names the graph's file: an error about these passes points
// at the pipeline the editor added them to.
SourceLocation at_graph(const PassGraph& graph) { return SourceLocation(graph.file); }

void refuse_taken(const PassGraph& graph, std::string_view name, const char* what, bool taken) {
    if (taken)
        throw Error(at_graph(graph), "the pipeline already has a " + std::string(what) + " named '" + std::string(name) +
                                         "', which the editor's passes use");
}

}  // namespace

bool has_editor_passes(const PassGraph& graph) { return graph.find_resource(kEditorIdResource) != nullptr; }

PassGraph with_editor_passes(PassGraph graph) {
    const std::string id(kEditorIdResource), depth(kEditorDepthResource);
    const std::string id_program(kEditorIdPass), outline_program(kEditorOutlinePass);
    refuse_taken(graph, id, "resource", graph.find_resource(id) != nullptr);
    refuse_taken(graph, depth, "resource", graph.find_resource(depth) != nullptr);
    refuse_taken(graph, id_program, "program", graph.find_program(id_program) != nullptr);
    refuse_taken(graph, outline_program, "program", graph.find_program(outline_program) != nullptr);
    for (const PassDesc& pass : graph.passes) {
        refuse_taken(graph, kEditorIdPass, "pass", pass.name == kEditorIdPass);
        refuse_taken(graph, kEditorOutlinePass, "pass", pass.name == kEditorOutlinePass);
    }
    const SourceLocation where = at_graph(graph);

    auto resource = [&](const std::string& name, Format format) {
        ResourceDesc r;
        r.name = name;
        r.format = format;
        r.where = where;
        graph.resources.push_back(std::move(r));
    };
    // Imported: a root of the graph, so the ID pass runs (and picking works) even with the
    // outline switched off, and a texture of its own that no other resource aliases, still
    // holding the frame's IDs when pick() reads it afterwards.
    resource(id, Format::r32ui);
    graph.resources[graph.resources.size() - 1].imported = true;
    resource(depth, Format::depth24);
    auto program = [&](const std::string& name, const char* vertex, const char* fragment, bool tessellated) {
        ProgramDesc p;
        p.name = name;
        p.vertex = vertex;
        p.fragment = fragment;
        if (tessellated) {
            p.tess_control = "phong.tesc";
            p.tess_eval = "phong.tese";
        }
        p.where = where;
        graph.programs.push_back(std::move(p));
    };
    // The shadow program's stages: the same vertex and tessellation code as the lit passes, so
    // an entity's ID covers the pixels its colour does.
    program(id_program, "phong.vert", "editor_id.frag", true);
    program(outline_program, "fullscreen.vert", "editor_outline.frag", false);

    PassDesc id_pass;
    id_pass.name = id_program;
    id_pass.type = "scene";
    id_pass.program = id_program;
    id_pass.color = {id};
    id_pass.depth = depth;
    id_pass.clear_color = glm::vec4(0.0f);  // 0 = no entity
    id_pass.clear_depth = 1.0f;
    // The lit passes' state: back faces culled unless the material is double-sided (draw_meshes
    // decides per material), so the IDs cover what the image shows.
    id_pass.state = RasterState{true, true, Cull::back, Blend::none};
    id_pass.where.pass = id_pass.where.name = id_pass.where.type = id_pass.where.program = id_pass.where.depth = where;
    id_pass.where.color = {where};
    graph.passes.push_back(std::move(id_pass));

    // Draws on top of $output without clearing: the compiler orders it after the graph's last
    // writer of $output, and pixels away from a selected entity keep their bytes.
    PassDesc outline;
    outline.name = outline_program;
    outline.type = "fullscreen";
    outline.program = outline_program;
    outline.read = {id};
    outline.read_samplers = {""};
    outline.color = {std::string(kOutputResource)};
    outline.state = RasterState{false, false, Cull::none, Blend::none};
    outline.where.pass = outline.where.name = outline.where.type = outline.where.program = where;
    outline.where.read = {where};
    outline.where.read_samplers = {SourceLocation()};
    outline.where.color = {where};
    graph.passes.push_back(std::move(outline));
    return graph;
}

}  // namespace eclat
