#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace eclat::cli {

// Each subcommand registers itself on the app and returns the action to run when chosen;
// the action returns the process exit code.
using Action = std::function<int()>;

Action add_render_command(CLI::App& app);
Action add_view_command(CLI::App& app);
Action add_snapshot_command(CLI::App& app);
Action add_graph_command(CLI::App& app);
Action add_info_command(CLI::App& app);
Action add_contact_sheet_command(CLI::App& app);
Action add_check_command(CLI::App& app);

}  // namespace eclat::cli
