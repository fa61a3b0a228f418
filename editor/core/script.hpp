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
    DocJson operation;  // one RFC 6902 op: add/remove/replace/move/copy/test
};
struct SelectCommand {
    std::string entity;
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
using Command = std::variant<PatchCommand, SelectCommand, UndoCommand, RedoCommand, ViewCommand, FramesCommand, SaveCommand>;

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
