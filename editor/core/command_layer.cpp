#include "editor/core/command_layer.hpp"

#include "core/json_pointer.hpp"
#include "editor/core/defined_elsewhere.hpp"
#include "editor/core/patch_ops.hpp"

namespace eclat::editor {

namespace {

// An error from a script step: the script's file:line:col, the step's pointer (and member), the message.
[[noreturn]] void fail_at(const ScriptStep* step, const std::string& member, const std::string& message,
                          const std::string& fallback_file) {
    if (!step) throw Error(SourceLocation{fallback_file}, message);
    SourceLocation where = step->where;
    where.pointer = step->pointer + (member.empty() ? "" : "/" + member);
    throw Error(where, message);
}

std::string label_of(const DocJson& patch) {
    const DocJson& op = patch.is_array() && !patch.empty() ? patch.front() : patch;
    std::string label = op.value("op", std::string("edit"));
    if (op.contains("path") && op["path"].is_string()) label += " " + op["path"].get<std::string>();
    return label;
}

}  // namespace

void UiHandler::input(const Command&) { throw Error("input events need the editor's window (eclat-editor)"); }
void UiHandler::wait(const WaitCommand&) { throw Error("waiting for a change on disk needs the editor (eclat-editor)"); }

CommandLayer::CommandLayer(SceneDocument& doc, EditHistory& history, UiHandler& ui) : doc_(&doc), history_(&history), ui_(&ui) {}

void CommandLayer::run(const ScriptStep& step) { execute(step.command, &step); }
void CommandLayer::run(const Command& command) { execute(command, nullptr); }

void CommandLayer::run_script(const std::vector<ScriptStep>& steps) {
    for (const auto& step : steps) run(step);
}

void CommandLayer::execute(const Command& command, const ScriptStep* step) {
    const std::string file = doc_->path().string();
    try {
        if (const auto* edit = std::get_if<PatchCommand>(&command)) {
            try {
                const DocJson patch = edit->operation.is_array() ? edit->operation : DocJson::array({edit->operation});
                const DocJson& applied = history_->apply(patch, label_of(edit->operation));
                ui_->document_changed(applied);
            } catch (const PatchError& e) {
                std::string message;
                if (!e.pointer().empty() && pointer_problem(e.pointer()).empty())
                    message = defined_elsewhere(*doc_, split_pointer(e.pointer()));
                if (message.empty()) message = e.problem() + " in " + file;
                fail_at(step, e.member(), message, file);
            }
        } else if (const auto* select = std::get_if<SelectCommand>(&command)) {
            try {
                ui_->select(select->entity);
            } catch (const Error& e) {
                if (!step) throw;
                fail_at(step, "entity", e.what(), file);  // the address is at fault: its pointer
            }
        } else if (std::holds_alternative<UndoCommand>(command)) {
            if (!history_->can_undo()) fail_at(step, "", "nothing to undo", file);
            ui_->document_changed(history_->undo());
        } else if (std::holds_alternative<RedoCommand>(command)) {
            if (!history_->can_redo()) fail_at(step, "", "nothing to redo", file);
            ui_->document_changed(history_->redo());
        } else if (const auto* view = std::get_if<ViewCommand>(&command)) {
            ui_->view(view->mode);
        } else if (const auto* frames = std::get_if<FramesCommand>(&command)) {
            ui_->frames(frames->count);
        } else if (const auto* save = std::get_if<SaveCommand>(&command)) {
            // Another file is a copy: the scene's own file is still what is saved against.
            std::error_code ec;
            const bool own = !save->file || std::filesystem::weakly_canonical(*save->file, ec) ==
                                                std::filesystem::weakly_canonical(doc_->path(), ec);
            doc_->save(own ? std::filesystem::path{} : *save->file);
            if (own) history_->mark_saved();
        } else if (const auto* wait = std::get_if<WaitCommand>(&command)) {
            ui_->wait(*wait);
        } else {
            ui_->input(command);  // mouse, drag, key
        }
    } catch (const Error& e) {
        // Errors already placed in the script pass as they are; others (the app's select, a
        // save refused) get the step's place in front.
        if (!step || (e.where().file == step->where.file && e.where().line == step->where.line)) throw;
        fail_at(step, "", e.what(), file);
    }
}

}  // namespace eclat::editor
