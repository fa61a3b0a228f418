#include "editor/core/edit_history.hpp"

#include <algorithm>

namespace eclat::editor {

EditHistory::EditHistory(SceneDocument& doc) : doc_(&doc) {}

const DocJson& EditHistory::apply(const DocJson& patch, std::string label) {
    DocJson inverse = doc_->apply(patch);
    undo_.push_back({without_text_hints(patch), std::move(inverse), std::move(label)});
    undo_serials_.push_back(next_serial_++);
    // A new edit forks the history: the redo steps are gone, and the saved state with them if
    // it was one of them.
    if (saved_serial_ && std::find(redo_serials_.begin(), redo_serials_.end(), *saved_serial_) != redo_serials_.end())
        saved_serial_.reset();
    redo_.clear();
    redo_serials_.clear();
    return undo_.back().patch;
}

bool EditHistory::can_undo() const { return !undo_.empty(); }
bool EditHistory::can_redo() const { return !redo_.empty(); }

DocJson EditHistory::undo() {
    if (undo_.empty()) throw Error("nothing to undo");
    // Applying the inverse returns the inverse of the inverse, which carries the spans to put
    // the edited text back: redo is byte-identical too. The step leaves the stack only once it
    // applied, so a failing apply leaves the history as it was.
    DocJson redo_patch = doc_->apply(undo_.back().inverse);
    Step step = std::move(undo_.back());
    DocJson applied = without_text_hints(step.inverse);
    undo_.pop_back();
    redo_.push_back({std::move(redo_patch), std::move(step.inverse), std::move(step.label)});
    redo_serials_.push_back(undo_serials_.back());
    undo_serials_.pop_back();
    return applied;
}

DocJson EditHistory::redo() {
    if (redo_.empty()) throw Error("nothing to redo");
    DocJson inverse = doc_->apply(redo_.back().patch);  // as in undo(): off the stack only once applied
    Step step = std::move(redo_.back());
    DocJson applied = without_text_hints(step.patch);
    redo_.pop_back();
    undo_.push_back({applied, std::move(inverse), std::move(step.label)});
    undo_serials_.push_back(redo_serials_.back());
    redo_serials_.pop_back();
    return applied;
}

std::size_t EditHistory::size() const { return undo_.size(); }

void EditHistory::clear() {
    undo_.clear();
    redo_.clear();
    undo_serials_.clear();
    redo_serials_.clear();
    // The document as it is now (a reload) is the baseline; whether it matches the saved file is
    // the document's own question (changed_on_disk).
    saved_serial_ = 0;
}

bool EditHistory::dirty() const {
    std::size_t current = undo_serials_.empty() ? 0 : undo_serials_.back();
    return !saved_serial_ || *saved_serial_ != current;
}

void EditHistory::mark_saved() { saved_serial_ = undo_serials_.empty() ? 0 : undo_serials_.back(); }

std::string EditHistory::undo_label() const { return undo_.empty() ? "" : undo_.back().label; }
std::string EditHistory::redo_label() const { return redo_.empty() ? "" : redo_.back().label; }

}  // namespace eclat::editor
