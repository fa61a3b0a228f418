#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "render/graph/graph_compiler.hpp"
#include "render/graph/pipeline_parse.hpp"

namespace eclat::cli {

Action add_graph_command(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("graph", "Compile a pass graph (no GL needed) and print its plan");
    cmd->add_option("pipeline", *file, "Pipeline file (.json)")->required();
    return [file] {
        PipelineDesc desc = load_pipeline(*file);
        CompiledGraph graph = compile(desc);
        std::printf("%s", graph.describe().c_str());
        return kExitOk;
    };
}

}  // namespace eclat::cli
