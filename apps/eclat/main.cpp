// eclat: render, view and snapshot-test scenes. Errors print one line naming the file and the
// place, and exit with code 2; a failed snapshot comparison exits with 1.
#include <cstdio>
#include <exception>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "global_options.hpp"
#include "huge_pages.hpp"
#include "malloc_arenas.hpp"

int main(int argc, char** argv) {
    using namespace eclat::cli;
    use_one_malloc_arena();  // before any thread starts
    CLI::App app{"Éclat — render, view and snapshot-test glTF and JSON scenes (OpenGL 4.5)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "eclat 0.1.0");
    // Global: every verb reads files that other files name, all confined the same way.
    GlobalOptions global;
    add_global_options(app, global);
    // Verbs pass the global options they do not know up to here, so both
    // `eclat --allow-path D render x` and `eclat render x --allow-path D` work.
    app.fallthrough();
    std::vector<std::pair<CLI::App*, Action>> commands;
    auto add = [&](Action (*factory)(CLI::App&)) {
        std::size_t before = app.get_subcommands({}).size();
        Action action = factory(app);
        commands.emplace_back(app.get_subcommands({})[before], std::move(action));
    };
    add(add_render_command);
    add(add_view_command);
    add(add_snapshot_command);
    add(add_graph_command);
    add(add_info_command);
    add(add_contact_sheet_command);
    add(add_check_command);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? kExitOk : kExitBadInput;
    }
    try {
        apply_global_options(global);
        for (auto& [sub, action] : commands) {
            if (!sub->parsed()) continue;
            // A one-shot render touches ~250 MiB once, a snapshot worker that much per new file
            // (its forked workers inherit the heap's advice); the other verbs are small or
            // long-lived.
            if (sub->get_name() == "render" || sub->get_name() == "snapshot") reexec_with_huge_pages(argv);
            return action();
        }
    } catch (const eclat::Error& e) {
        std::fprintf(stderr, "eclat: error: %s\n", e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "eclat: error: %s\n", e.what());
        return kExitBadInput;
    }
    return kExitBadInput;
}
