#include "editor.hpp"

#include <chrono>
#include <cstdio>

#include <imgui.h>

#include "assets/image.hpp"
#include "core/error.hpp"
#include "panels.hpp"

namespace eclat::editor {

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kMaxErrorLines = 64;

fs::path normal_absolute(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    return (ec ? p : a).lexically_normal();
}

WorldOptions world_options(const EditorOptions& o) { return WorldOptions{o.frame, o.pipeline, o.camera, o.animation, o.display}; }
}  // namespace

Editor::Editor(Window& window, SceneDocument doc, const EditorOptions& options)
    : window_(window),
      options_(options),
      doc_(std::move(doc)),
      history_(doc_),
      commands_(doc_, history_, *this),
      orbit_(CameraSettings{}) {
    imgui_ = std::make_unique<ImGuiLayer>();
    world_ = std::make_unique<EditorWorld>(window_, doc_, world_options(options_));
    orbit_ = cli::OrbitCamera(world_->scene().camera);
    if (!options_.no_watch && !options_.scripted()) {
        watcher_ = std::make_unique<FileWatcher>();
        watch_dependencies();
    }
}

Editor::~Editor() {
    // The world's GL objects go before ImGui's, both while the window's context is current.
    world_.reset();
    imgui_.reset();
}

// ---- UiHandler ----

void Editor::select(const std::string& entity) {
    // Names are unique among siblings (the loader checks): the first match in document order,
    // top level before children, is the one a person means by a bare name.
    std::optional<EntityRef> found;
    const std::string file = doc_.path().string();
    std::size_t best_depth = SIZE_MAX;
    world_->scene().world.view<SourceRef, Name>().each([&](Entity, const SourceRef& ref, const Name& name) {
        if (name.value != entity || ref.file != file) return;
        const std::size_t depth = static_cast<std::size_t>(std::count(ref.pointer.begin(), ref.pointer.end(), '/'));
        if (depth < best_depth) {
            best_depth = depth;
            found = EntityRef{ref.file, ref.pointer};
        }
    });
    if (!found) {
        std::string names;
        world_->scene().world.view<SourceRef, Name>().each([&](Entity, const SourceRef& ref, const Name& name) {
            if (ref.file == file) names += (names.empty() ? "" : ", ") + name.value;
        });
        throw Error("select: no entity named '" + entity + "' in " + file + (names.empty() ? "" : " (entities: " + names + ")"));
    }
    select_ref(found);
}

void Editor::view(const std::string& mode) { view_override = cli::parse_view(mode); }

void Editor::frames(int count) {
    for (int i = 0; i < count; ++i) frame();
}

void Editor::document_changed(const DocJson& applied_patch) {
    world_dirty_ = true;
    // A camera edit shows the edited camera, not the orbit the user had moved to.
    for (const auto& op : applied_patch)
        if (op.contains("path") && op["path"].is_string() && op["path"].get<std::string>().rfind("/camera", 0) == 0)
            user_camera.reset();
}

// ---- commands ----

void Editor::run_script(const std::vector<ScriptStep>& steps) {
    for (const ScriptStep& step : steps) {
        commands_.run(step);
        update_world();
        if (!world_error_.empty()) {
            SourceLocation where = step.where;
            where.pointer = step.pointer;
            throw Error(where, "the scene no longer loads after this command: " + world_error_);
        }
        frame();
    }
}

bool Editor::command(const Command& c) {
    try {
        commands_.run(c);
        return true;
    } catch (const Error& e) {
        report(e.what());
    } catch (const std::exception& e) {
        report(e.what());
    }
    return false;
}

bool Editor::edit(DocJson operation, const std::string& gesture) {
    // The same drag again: its earlier value's step comes off first, so the drag stays one step.
    const bool continuing = !gesture.empty() && gesture == gesture_ && history_.can_undo();
    if (continuing && !command(UndoCommand{})) return false;
    const bool ok = command(PatchCommand{std::move(operation)});
    gesture_ = ok ? gesture : std::string{};
    return ok;
}

void Editor::report(const std::string& error) {
    std::fprintf(stderr, "eclat-editor: %s\n", error.c_str());
    if (!errors_.empty() && errors_.back().text == error) return;
    errors_.push_back({error, frame_count_});
    while (errors_.size() > kMaxErrorLines) errors_.pop_front();
}

void Editor::select_ref(std::optional<EntityRef> ref) { selection_ = std::move(ref); }

void Editor::pick(glm::ivec2 pixel) {
    std::optional<Entity> hit = world_->renderer().pick(pixel);
    select_ref(hit ? world_->owner(*hit) : std::nullopt);
}

void Editor::resolve_disk_conflict(bool reload) {
    disk_conflict_ = false;
    if (!reload) return;  // keep mine: the next save overwrites the file (save asks again)
    try {
        doc_.reload_from_disk();
        history_.clear();
        world_dirty_ = true;
    } catch (const Error& e) {
        report(e.what());
    }
}

// ---- the world ----

void Editor::update_world() {
    if (!world_dirty_ && !scene_file_changed_) return;
    world_dirty_ = scene_file_changed_ = false;
    ReloadResult r = world_->rebuild({doc_.path()});
    last_rebuild_ms_ = r.ms;
    world_error_ = r.ok ? std::string{} : r.error;
    if (!r.ok) report(r.error);
    if (r.ok && !user_camera) orbit_ = cli::OrbitCamera(world_->scene().camera);
    if (watcher_) watch_dependencies();
}

void Editor::watch_dependencies() {
    std::vector<fs::path> files = world_->dependencies();
    files.push_back(doc_.path());
    watcher_->watch(files);
}

void Editor::poll_files() {
    if (!watcher_) return;
    std::vector<fs::path> changed = watcher_->poll();
    if (changed.empty()) return;
    const fs::path own = normal_absolute(doc_.path());
    std::vector<fs::path> others;
    for (const fs::path& c : changed) {
        if (normal_absolute(c) != own) {
            others.push_back(c);
            continue;
        }
        // Our own save looks like any other change: only a file that differs from what we
        // loaded or saved is someone else's edit.
        if (!doc_.changed_on_disk()) continue;
        if (history_.dirty()) {
            disk_conflict_ = true;
            report(doc_.path().string() + ": changed on disk while you have unsaved changes: reload, or keep mine");
        } else {
            try {
                doc_.reload_from_disk();
                history_.clear();
                world_dirty_ = true;
            } catch (const Error& e) {
                report(e.what());  // a file that no longer parses: the last good document stays
            }
        }
    }
    if (!others.empty()) {
        ReloadResult r = world_->rebuild(others);
        last_rebuild_ms_ = r.ms;
        if (!r.ok) report(r.error);
        watch_dependencies();
    }
}

void Editor::apply_frame_state() {
    FrameSettings& s = world_->settings();
    if (view_override) s.view = *view_override;
    s.maps.occlusion = s.maps.occlusion && maps.occlusion;
    s.maps.normal = s.maps.normal && maps.normal;
    s.maps.height = s.maps.height && maps.height;
    if (displacement_override) s.displacement = displacement_override;
    s.selected.clear();
    if (selection_) {
        Entity root = world_->find(*selection_);
        if (root) s.selected = world_->subtree(root);
    }
    s.gpu_timings = gpu_timings;
    if (user_camera) world_->scene().camera = *user_camera;
}

// ---- frames ----

void Editor::frame(const fs::path& screenshot) {
    if (in_frame_) return;  // a command run from a panel never draws a nested frame
    in_frame_ = true;
    InputState input = window_.poll();
    poll_files();
    update_world();
    const OutputTarget out = window_.output();
    layout_ = editor_layout(out.size);
    // Before the panels record the viewport's texture: a resize makes a new one.
    world_->target().resize(layout_.viewport.size);

    imgui_->begin_frame();
    draw_panels(*this, input);
    update_world();  // what the panels edited shows in this frame already
    // The view, map switches and selection are set again after every rebuild (it resets them).
    const FrameSettings kept = world_->settings();
    apply_frame_state();
    if (auto failed = world_->render()) report(failed->error);
    world_->settings() = kept;
    imgui_->end_frame(out.size);
    if (!screenshot.empty()) {
        WindowPixels pixels = read_window(out.size);
        save_image_rgba8(screenshot, pixels.size.x, pixels.size.y, pixels.rgba);
    }
    window_.present();
    ++frame_count_;
    in_frame_ = false;
}

void Editor::run() {
    while (!window_.should_close()) frame();
}

int run_editor(const EditorOptions& options) {
    glm::ivec2 size = cli::parse_size(options.size);
    // Everything that can be refused is read before a window opens.
    SceneDocument doc = SceneDocument::load(options.scene);
    std::vector<ScriptStep> steps;
    if (!options.script.empty()) steps = load_script(options.script);
    WindowOptions wo;
    wo.size = size;
    wo.title = "Éclat editor — " + options.scene;
    auto window = create_window(wo);
    Editor editor(*window, std::move(doc), options);
    editor.frame();
    editor.run_script(steps);
    if (!options.screenshot.empty()) editor.frame(options.screenshot);
    if (options.quit) return cli::kExitOk;
    editor.run();
    return cli::kExitOk;
}

}  // namespace eclat::editor
