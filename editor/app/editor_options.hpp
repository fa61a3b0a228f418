#pragma once
// eclat-editor's command line: the scene, the scripted-run flags (--script, --screenshot, --quit),
// the window size, and every option the other rendering verbs take (cli_common.hpp), so the
// editor opens a scene the way `eclat view` shows it.
#include <string>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"

namespace eclat::editor {

struct EditorOptions {
    std::string scene;
    std::string script;
    std::string screenshot;
    bool quit = false;
    std::string size = "1280x720";
    bool no_watch = false;
    std::string report;          // --report: the UI state after the last command, as JSON
    bool watch_in_script = false;  // a script with a "wait" op watches files like an interactive run
    cli::FrameOptions frame;
    cli::PipelineOptions pipeline;
    cli::CameraOptions camera;
    cli::AnimationOptions animation;
    cli::DisplayOptions display;

    // A run that ends by itself or takes a picture: the camera stays as the scene says and no
    // file is watched, so the screenshot is reproducible.
    bool scripted() const { return quit || !screenshot.empty() || !script.empty(); }
};

void add_editor_options(CLI::App& app, EditorOptions& options);

}  // namespace eclat::editor
