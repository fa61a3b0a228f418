#include "editor_options.hpp"

namespace eclat::editor {

void add_editor_options(CLI::App& app, EditorOptions& o) {
    app.add_option("scene", o.scene, "Scene file to edit (.json)")->required();
    app.add_option("--script", o.script,
                   "Run this JSON array of commands (JSON Patch operations on the scene, select, undo, redo, view, frames, "
                   "save, and the input events mouse, drag, key, and wait for a change on disk) through the editor's "
                   "command layer, one frame or more each");
    app.add_option("--screenshot", o.screenshot,
                   "After the last command, save the whole window (panels and viewport) to this PNG");
    app.add_option("--report", o.report,
                   "After the last command, write the editor's state as JSON to this file: selection, camera, unsaved "
                   "changes, undo depth, disk conflict, errors, passes switched off, widgets");
    app.add_flag("--quit", o.quit, "Exit after the last command (and the screenshot)");
    app.add_option("--size", o.size, "Window size WIDTHxHEIGHT")->capture_default_str();
    app.add_flag("--no-watch", o.no_watch,
                 "Do not reload when the scene, its includes, glTF files, textures, pipeline or shaders change on disk");
    cli::add_frame_options(app, o.frame);
    cli::add_pipeline_options(app, o.pipeline);
    cli::add_camera_options(app, o.camera);
    cli::add_animation_options(app, o.animation);
    cli::add_display_options(app, o.display);
}

}  // namespace eclat::editor
