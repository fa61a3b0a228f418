// First commit only: the public API links so edapp can build against it; each function is
// replaced by its real implementation in the following commits.
#include "editor/core/command_layer.hpp"
#include "editor/core/edit_history.hpp"
#include "editor/core/scene_document.hpp"
#include "editor/core/script.hpp"

namespace eclat::editor {

namespace {
[[noreturn]] void pending(const char* what) { throw Error(std::string(what) + ": not implemented yet (edcore in progress)"); }
}  // namespace

PatchError::PatchError(std::size_t index, std::string pointer, const std::string& problem)
    : Error(SourceLocation{"", 0, 0, pointer}, problem), index_(index), pointer_(std::move(pointer)), problem_(problem) {}

SceneDocument SceneDocument::load(const std::filesystem::path&) { pending("SceneDocument::load"); }
SceneDocument SceneDocument::from_text(std::string, std::filesystem::path) { pending("SceneDocument::from_text"); }
const std::filesystem::path& SceneDocument::path() const { return path_; }
const DocJson& SceneDocument::value() const { return value_; }
const std::string& SceneDocument::text() const { return text_; }
DocJson SceneDocument::apply(const DocJson&) { pending("SceneDocument::apply"); }
bool SceneDocument::changed_on_disk() const { return false; }
void SceneDocument::save(const std::filesystem::path&, bool) { pending("SceneDocument::save"); }
void SceneDocument::reload_from_disk() { pending("SceneDocument::reload_from_disk"); }

EditHistory::EditHistory(SceneDocument& doc) : doc_(&doc) {}
const DocJson& EditHistory::apply(const DocJson&, std::string) { pending("EditHistory::apply"); }
bool EditHistory::can_undo() const { return false; }
bool EditHistory::can_redo() const { return false; }
DocJson EditHistory::undo() { pending("EditHistory::undo"); }
DocJson EditHistory::redo() { pending("EditHistory::redo"); }
std::size_t EditHistory::size() const { return 0; }
void EditHistory::clear() {}
bool EditHistory::dirty() const { return false; }
void EditHistory::mark_saved() {}
std::string EditHistory::undo_label() const { return {}; }
std::string EditHistory::redo_label() const { return {}; }

std::vector<ScriptStep> load_script(const std::filesystem::path&) { pending("load_script"); }
std::vector<ScriptStep> parse_script(std::string, const std::string&) { pending("parse_script"); }

CommandLayer::CommandLayer(SceneDocument& doc, EditHistory& history, UiHandler& ui) : doc_(&doc), history_(&history), ui_(&ui) {}
void CommandLayer::run(const ScriptStep&) { pending("CommandLayer::run"); }
void CommandLayer::run(const Command&) { pending("CommandLayer::run"); }
void CommandLayer::run_script(const std::vector<ScriptStep>&) { pending("CommandLayer::run_script"); }
void CommandLayer::execute(const Command&, const ScriptStep*) { pending("CommandLayer::execute"); }

}  // namespace eclat::editor
