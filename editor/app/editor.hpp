#pragma once
// The editor: one window, the document being edited with its undo history, the command layer
// every edit goes through (panels and --script alike), the world built from the document, and
// the UI state that is never saved (selection, view, viewport switches, the error list).
#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/core/command_layer.hpp"
#include "editor/core/edit_history.hpp"
#include "editor/core/scene_document.hpp"
#include "editor_options.hpp"
#include "editor_world.hpp"
#include "imgui_layer.hpp"
#include "layout.hpp"
#include "orbit_camera.hpp"
#include "platform/file_watcher.hpp"
#include "platform/window.hpp"
#include "x11_input.hpp"

namespace eclat::editor {

// A line of the error panel: what failed, as the CLI would print it (file:line:col: …).
struct ErrorLine {
    std::string text;
    int frame = 0;
};

class Editor final : public UiHandler {
public:
    Editor(Window& window, SceneDocument doc, const EditorOptions& options);
    ~Editor() override;

    // UiHandler: what a script's select/view/frames and every applied patch do here.
    void select(const std::string& entity) override;
    void view(const std::string& mode) override;
    void frames(int count) override;
    void document_changed(const DocJson& applied_patch) override;
    // Mouse, drag and key commands: real X events (x11_input.hpp), a frame after each.
    void input(const Command& command) override;
    void wait(const WaitCommand& command) override;

    // Runs each step through the command layer and draws at least one frame after it. A failing
    // step throws Error naming its index and pointer (the document keeps its earlier state).
    void run_script(const std::vector<ScriptStep>& steps);
    // Draws one frame (input, reloads, panels, scene) and, with `screenshot`, saves the whole
    // window as drawn before showing it.
    void frame(const std::filesystem::path& screenshot = {});
    // The interactive loop, until the window closes.
    void run();

    // For the panels.
    SceneDocument& doc() { return doc_; }
    EditHistory& history() { return history_; }
    EditorWorld& world() { return *world_; }
    const Layout& layout() const { return layout_; }
    // Runs a command from the UI: errors go to the error panel instead of throwing.
    bool command(const Command& command);
    // One patch operation from the UI. `gesture` names a drag in progress: each new value of
    // the same gesture replaces the previous one's step, so a drag is one undo step.
    bool edit(DocJson operation, const std::string& gesture = {});
    // The same with a patch of any length built from the document as it is once a continuing
    // drag's earlier step came off (an override edit adds its parents only when they are absent).
    bool edit_built(const std::function<DocJson(const DocJson&)>& make_patch, const std::string& gesture = {});
    void end_gesture() { gesture_.clear(); }
    void report(const std::string& error);
    const std::deque<ErrorLine>& errors() const { return errors_; }
    void clear_errors() { errors_.clear(); }

    const std::optional<EntityRef>& selection() const { return selection_; }
    void select_ref(std::optional<EntityRef> ref);
    // The view the viewport shows: the scene's (or --view's) until the picker chooses another.
    std::optional<ViewMode> view_override;
    MapToggles maps;
    std::optional<Displacement> displacement_override;
    bool gpu_timings = true;
    bool watching() const { return watcher_ != nullptr; }
    // The external change waiting for "reload / keep mine" (the scene file changed on disk while
    // the editor had unsaved changes).
    bool disk_conflict() const { return disk_conflict_; }
    void resolve_disk_conflict(bool reload);
    // The camera the user moved to (orbit, pan, zoom, fly): it survives rebuilds of the world.
    std::optional<CameraSettings> user_camera;
    cli::OrbitCamera& orbit() { return orbit_; }
    bool scripted() const { return options_.scripted(); }
    // Picks the entity under a viewport pixel (top-left origin) and selects its placement.
    void pick(glm::ivec2 pixel);
    double last_rebuild_ms() const { return last_rebuild_ms_; }
    // Whether the viewport's camera follows the mouse and keys: always in an interactive run; in a
    // scripted one only once the script sent input (so a script without it shows the scene's camera
    // whatever the display's pointer does).
    bool camera_input() const { return !scripted() || input_sent_; }

    // Widgets a script can point at by name ({"op": "mouse", "widget": "pass:ssao"}): the panels
    // name them as they draw; a frame's names replace the previous frame's.
    void note_widget(const std::string& name);
    // The UI state a test or a user reads after a scripted run (--report).
    void write_report(const std::filesystem::path& file);

private:
    void update_world();
    void poll_files();
    void watch_dependencies();
    void apply_frame_state();
    glm::ivec2 pointer_position(const PointerTarget& at) const;
    X11Input& x11();

    struct WidgetRect {
        glm::vec2 min{0.0f}, max{0.0f};
    };

    Window& window_;
    EditorOptions options_;
    SceneDocument doc_;
    EditHistory history_;
    CommandLayer commands_;
    std::unique_ptr<ImGuiLayer> imgui_;
    std::unique_ptr<EditorWorld> world_;
    std::unique_ptr<FileWatcher> watcher_;
    Layout layout_;
    cli::OrbitCamera orbit_;
    std::optional<EntityRef> selection_;
    std::deque<ErrorLine> errors_;
    std::string gesture_;          // the drag whose step is on top of the undo stack
    bool world_dirty_ = false;     // the document changed since the world was built
    bool scene_file_changed_ = false;  // the document was replaced (reloaded from disk): rebuild
    // What the patches since the world was last updated changed (patch_pointers.hpp): the world
    // is patched in place when these are all pieces (scene/scene_patch.hpp), else rebuilt.
    std::vector<std::string> changed_pointers_;
    bool disk_conflict_ = false;
    bool in_frame_ = false;
    int frame_count_ = 0;
    double last_rebuild_ms_ = 0;
    int rebuilds_ = 0;             // world builds from the document's text after patches (for --report)
    double rebuild_ms_total_ = 0;
    int incremental_ = 0;          // world updates in place after patches (for --report)
    double incremental_ms_total_ = 0;
    double last_incremental_ms_ = 0;
    std::string world_error_;      // why the current document does not load (empty when it does)
    std::unique_ptr<X11Input> x11_;
    CameraSettings file_camera_;   // the scene's camera as the world was last built (before the user's orbit)
    bool input_sent_ = false;
    int changes_handled_ = 0;      // external changes poll_files() dealt with (for "wait")
    std::map<std::string, WidgetRect> widgets_;       // named in the last frame
    std::map<std::string, WidgetRect> widgets_next_;  // being named in this one
};

// Loads the document and the script, opens the window and runs (eclat-editor's main).
int run_editor(const EditorOptions& options);

}  // namespace eclat::editor
