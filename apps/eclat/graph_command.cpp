#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "graph/direct_path.hpp"
#include "graph/editor_passes.hpp"
#include "graph/graph_alias.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/graph_dot.hpp"
#include "graph/pass_through.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_switches.hpp"

namespace eclat::cli {

namespace {

struct GraphOptions {
    std::string file;
    bool dot = false;
    std::string size = "1280x720";
    std::vector<std::string> passes;  // --pass NAME=on|off
    bool editor = false;              // --editor: with the editor's picking and outline passes
};

}  // namespace

Action add_graph_command(CLI::App& app) {
    auto options = std::make_shared<GraphOptions>();
    CLI::App* cmd = app.add_subcommand("graph", "Compile a pass graph (no GL needed) and print its plan");
    cmd->add_option("pipeline", options->file, "Pipeline file (.json)")->required();
    cmd->add_option("--pass", options->passes, "Switch a pass on or off first: NAME=on or NAME=off (repeatable)");
    cmd->add_flag("--dot", options->dot, "Print the plan as Graphviz (dot -Tsvg) instead of text");
    cmd->add_option("--size", options->size, "Output size the aliasing plan is computed for (WxH)")->capture_default_str();
    cmd->add_flag("--editor", options->editor,
                  "Add the editor's passes first (editor-id, editor-outline), as eclat-editor draws the graph");
    return [options] {
        // The size is checked first so a bad --size costs no pipeline load.
        glm::ivec2 size = parse_size(options->size);
        PassGraph desc = load_pass_graph(options->file);
        if (options->editor) desc = with_editor_passes(std::move(desc));
        OffscreenRequest switches;
        apply_pipeline_options({"", options->passes}, switches);
        set_passes_enabled(desc, switches.pass_enabled);
        apply_pass_throughs(desc);  // as the renderer does
        CompiledPassGraph graph = compile(desc);
        AliasPlan plan = plan_aliases(desc, graph, size);
        if (options->dot) {
            std::printf("%s", graph_to_dot(desc, graph, plan, size).c_str());
        } else {
            std::printf("%s%s", graph.describe().c_str(), describe_aliases(desc, plan, size).c_str());
            // What a steady headless frame runs instead, when the graph allows it (--no-direct: the above).
            const DirectPathPlan direct = plan_direct_path(desc);
            std::printf("%s\n", describe_direct_path(direct).c_str());
            if (direct.direct) {
                const CompiledPassGraph rewritten = compile(direct.direct->graph);
                std::string order;
                for (int pass : rewritten.order) order += (order.empty() ? "" : " -> ") + rewritten.pass_names[pass];
                std::printf("direct order: %s\n", order.c_str());
            }
        }
        return kExitOk;
    };
}

}  // namespace eclat::cli
