// eclat-editor: a Dear ImGui scene editor. Errors print one line naming the file and the place
// (a script's command index and pointer), and exit with code 2.
#include <cstdio>
#include <exception>

#include "cli_common.hpp"
#include "core/error.hpp"
#include "editor.hpp"
#include "editor_options.hpp"
#include "global_options.hpp"

int main(int argc, char** argv) {
    using namespace eclat;
    CLI::App app{"eclat-editor — edit an Éclat scene (JSON) with panels, picking, undo and scripted runs"};
    app.set_version_flag("--version", "eclat-editor 0.1.0");
    cli::GlobalOptions global;
    cli::add_global_options(app, global);
    editor::EditorOptions options;
    editor::add_editor_options(app, options);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? cli::kExitOk : cli::kExitBadInput;
    }
    try {
        cli::apply_global_options(global);
        return editor::run_editor(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "eclat-editor: error: %s\n", e.what());
        return cli::kExitBadInput;
    }
}
