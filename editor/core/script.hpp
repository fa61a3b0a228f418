#pragma once
// `--script actions.json`: a JSON array of commands, each an RFC 6902 operation on the scene
// document or one of the editor's own (select, undo, redo, view, frames, save).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "editor/core/doc_json.hpp"

namespace eclat::editor {

struct PatchCommand {
    // One RFC 6902 op (add/remove/replace/move/copy/test); from the UI also an array of them,
    // applied as one patch and one undo step (an override and the parents it creates).
    DocJson operation;
};
struct SelectCommand {
    std::string entity;  // a name, or PLACEMENT/NODE/PATH; "" (a script's null) clears the selection
};
struct UndoCommand {};
struct RedoCommand {};
struct ViewCommand {
    std::string mode;  // a --view name (validated by the app: ViewMode parser)
};
struct FramesCommand {
    int count;
};
struct SaveCommand {
    std::optional<std::filesystem::path> file;  // relative to the working directory
};

// Raw input (mouse, drag, key): the app injects it as real window-system events, so it reaches
// the same callbacks and handlers a person's mouse and keyboard reach (docs/editor.md, "Input").
enum class MouseButton { left, right, middle };
// Where the pointer goes: a widget the panels named in the last frame (its centre), or a pixel
// of the window or of one panel (`panel` empty = the window; top-left origin).
struct PointerTarget {
    std::string widget;
    std::string panel;
    int x = 0, y = 0;
};
struct MouseCommand {
    std::string action;  // click, press, release, move
    MouseButton button = MouseButton::left;
    PointerTarget at;
};
struct DragCommand {
    MouseButton button = MouseButton::left;
    PointerTarget from;
    int dx = 0, dy = 0;  // window pixels
    int steps = 10;      // pointer moves, one frame each
};
struct KeyCommand {
    std::string key;                // a key name of input_key_names()
    std::vector<std::string> mods;  // ctrl, shift, alt
};
// Draws frames until a file the world depends on changes on disk and the change is handled
// (reloaded, refused with an error, or waiting for reload / keep mine), at most `timeout_s`.
struct WaitCommand {
    double timeout_s = 30;
};
using Command = std::variant<PatchCommand, SelectCommand, UndoCommand, RedoCommand, ViewCommand, FramesCommand, SaveCommand,
                             MouseCommand, DragCommand, KeyCommand, WaitCommand>;

// The names a script may use: keys (a letter or digit, or a named key), panels (layout.hpp's).
const std::vector<std::string>& input_key_names();
const std::vector<std::string>& input_panel_names();

struct ScriptStep {
    Command command;
    std::size_t index;
    std::string pointer;  // "/3"
    SourceLocation where;
};

// Throws eclat::Error "actions.json:4:5: /3/op: unknown op 'frobnicate' (did you mean …)" for bad scripts.
std::vector<ScriptStep> load_script(const std::filesystem::path& file);
// The same from text already in memory; `file_name` is what messages name.
std::vector<ScriptStep> parse_script(std::string text, const std::string& file_name);

}  // namespace eclat::editor
