#pragma once
// Undo/redo over a SceneDocument: each step keeps the patch, its inverse and a label; the dirty
// flag compares the current step with the one that was last saved.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "editor/core/doc_json.hpp"
#include "editor/core/scene_document.hpp"

namespace eclat::editor {

class EditHistory {
public:
    explicit EditHistory(SceneDocument& doc);
    // Applies `patch` as one undoable step; returns the patch actually applied (for world updates).
    const DocJson& apply(const DocJson& patch, std::string label = {});
    bool can_undo() const;
    bool can_redo() const;
    DocJson undo();  // returns the patch applied to the document (the inverse); throws if nothing to undo
    DocJson redo();
    std::size_t size() const;  // steps on the undo stack
    void clear();
    bool dirty() const;  // document differs from the last save
    void mark_saved();

    // The label of the step undo() would revert / redo() would re-apply ("" when none).
    std::string undo_label() const;
    std::string redo_label() const;

private:
    struct Step {
        DocJson patch;
        DocJson inverse;
        std::string label;
    };
    SceneDocument* doc_;
    std::vector<Step> undo_;
    std::vector<Step> redo_;
    // Identifies the state that was saved: the serial of the step on top of the undo stack then
    // (0 = no step). nullopt = the saved state is no longer reachable (cleared or branched away).
    std::optional<std::size_t> saved_serial_ = 0;
    std::vector<std::size_t> undo_serials_;
    std::vector<std::size_t> redo_serials_;
    std::size_t next_serial_ = 1;
};

}  // namespace eclat::editor
