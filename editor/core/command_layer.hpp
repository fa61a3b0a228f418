#pragma once
// The ONE layer the UI and scripts call: document edits go through the EditHistory (undoable,
// saved), UI-only commands (select, view, frames) go to the app's UiHandler.
#include <string>
#include <vector>

#include "editor/core/doc_json.hpp"
#include "editor/core/edit_history.hpp"
#include "editor/core/scene_document.hpp"
#include "editor/core/script.hpp"

namespace eclat::editor {

struct UiHandler {  // the app implements these (tests use a recording fake)
    virtual ~UiHandler() = default;
    virtual void select(const std::string& entity) = 0;  // throws Error if no such entity
    virtual void view(const std::string& mode) = 0;
    virtual void frames(int count) = 0;
    virtual void document_changed(const DocJson& applied_patch) = 0;  // update the world from it
    // Raw input (a MouseCommand, DragCommand or KeyCommand) and waiting for a change on disk: only
    // an app with a window takes them; the default refuses.
    virtual void input(const Command& command);
    virtual void wait(const WaitCommand& command);
};

class CommandLayer {
public:
    CommandLayer(SceneDocument& doc, EditHistory& history, UiHandler& ui);
    // Runs one command; an edit to a value defined in an include or a prefab is refused with a message
    // naming that file (until written there). Errors: eclat::Error naming the step's index and pointer.
    void run(const ScriptStep& step);
    void run(const Command& command);  // from the UI (no script position)
    void run_script(const std::vector<ScriptStep>& steps);

private:
    void execute(const Command& command, const ScriptStep* step);

    SceneDocument* doc_;
    EditHistory* history_;
    UiHandler* ui_;
};

}  // namespace eclat::editor
