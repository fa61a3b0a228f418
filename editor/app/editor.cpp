#include "editor.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "assets/image.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/suggest.hpp"
#include "editor/core/override_patch.hpp"
#include "editor/core/patch_pointers.hpp"
#include "panels.hpp"
#include "scene/node_paths.hpp"
#include "scene/placement_nodes.hpp"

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
    file_camera_ = world_->scene().camera;
    if (!options_.no_watch && (!options_.scripted() || options_.watch_in_script)) {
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

namespace {

// The document entity named `name` (names are unique among siblings, the loader checks): the
// first match in document order, top level before children, is the one a person means by a
// bare name.
Entity entity_named(const World& world, const std::string& file, const std::string& name) {
    Entity found;
    std::size_t best_depth = SIZE_MAX;
    world.view<SourceRef, Name>().each([&](Entity e, const SourceRef& ref, const Name& n) {
        if (n.value != name || ref.file != file || ref.pointer.empty()) return;
        const std::size_t depth = static_cast<std::size_t>(std::count(ref.pointer.begin(), ref.pointer.end(), '/'));
        if (depth < best_depth) {
            best_depth = depth;
            found = e;
        }
    });
    return found;
}

}  // namespace

void Editor::select(const std::string& entity) {
    if (entity.empty()) return select_ref(std::nullopt);
    const World& world = world_->scene().world;
    const std::string file = doc_.path().string();
    // A bare name first (an entity's name may hold a '/'), then "placement/node/path".
    if (Entity e = entity_named(world, file, entity)) return select_ref(world_->ref_of(e));
    const EntityAddress address = split_entity_address(entity);
    const Entity placement = address.below.empty() ? Entity::null() : entity_named(world, file, address.entity);
    if (!placement) {
        std::string names;
        world.view<SourceRef, Name>().each([&](Entity, const SourceRef& ref, const Name& name) {
            if (ref.file == file) names += (names.empty() ? "" : ", ") + name.value;
        });
        throw Error("select: no entity named '" + entity + "' in " + file + (names.empty() ? "" : " (entities: " + names + ")") +
                    "; a node of a glTF or prefab placement is PLACEMENT/NODE/PATH, a '/' inside a name written ~1");
    }
    // Document children and prefab entities hang below the placement itself, glTF nodes below
    // its instance root: the path is looked for in both, as "overrides" writes it.
    const Entity root = override_root(world, placement);
    bool ambiguous = false;
    Entity node = find_by_path(world, placement, address.below, ambiguous);
    if (!node && root != placement) node = find_by_path(world, root, address.below, ambiguous);
    if (!node) {
        std::vector<std::string> paths = paths_below(world, root);
        if (root != placement)
            for (const std::string& p : paths_below(world, placement))
                if (p.rfind(entity_path(world, root, placement), 0) != 0) paths.push_back(p);
        throw Error("select: no node at path '" + address.below + "' below '" + address.entity + "' in " + file +
                    did_you_mean(address.below, paths) + " (node names joined by '/', a '/' inside a name written ~1)");
    }
    if (ambiguous) throw Error("select: more than one node has the path '" + address.below + "' below '" + address.entity + "'");
    select_ref(world_->ref_of(node));
}

void Editor::view(const std::string& mode) { view_override = cli::parse_view(mode); }

void Editor::frames(int count) {
    for (int i = 0; i < count; ++i) frame();
}

void Editor::document_changed(const DocJson& applied_patch) {
    world_dirty_ = true;
    // Undo and redo come here too, with the patch they applied: the same classification.
    for (std::string& p : changed_pointers(applied_patch)) changed_pointers_.push_back(std::move(p));
    // A camera edit shows the edited camera, not the orbit the user had moved to.
    for (const auto& op : applied_patch)
        if (op.contains("path") && op["path"].is_string() && op["path"].get<std::string>().rfind("/camera", 0) == 0)
            user_camera.reset();
}

// ---- input ----

X11Input& Editor::x11() {
    if (!x11_) x11_ = std::make_unique<X11Input>();
    return *x11_;
}

void Editor::note_widget(const std::string& name) {
    if (!ImGui::IsItemVisible()) return;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    // Clipped by its panel: only the part inside can be clicked.
    const ImVec2 wa = ImGui::GetWindowPos();
    const ImVec2 wb{wa.x + ImGui::GetWindowSize().x, wa.y + ImGui::GetWindowSize().y};
    WidgetRect r{{std::max(a.x, wa.x), std::max(a.y, wa.y)}, {std::min(b.x, wb.x), std::min(b.y, wb.y)}};
    if (r.max.x > r.min.x && r.max.y > r.min.y) widgets_next_[name] = r;
}

glm::ivec2 Editor::pointer_position(const PointerTarget& at) const {
    if (!at.widget.empty()) {
        auto it = widgets_.find(at.widget);
        if (it == widgets_.end()) {
            std::vector<std::string> names;
            std::string list;
            for (const auto& [name, rect] : widgets_) {
                names.push_back(name);
                if (list.size() < 600) list += (list.empty() ? "" : ", ") + name;
            }
            throw Error("no widget '" + at.widget + "' on screen" + did_you_mean(at.widget, names) +
                        (list.empty() ? "" : "; the widgets now are: " + list));
        }
        const glm::vec2 centre = (it->second.min + it->second.max) * 0.5f;
        return {static_cast<int>(centre.x), static_cast<int>(centre.y)};
    }
    glm::ivec2 origin{0};
    if (at.panel == "hierarchy") origin = layout_.hierarchy.pos;
    else if (at.panel == "assets") origin = layout_.assets.pos;
    else if (at.panel == "toolbar") origin = layout_.toolbar.pos;
    else if (at.panel == "viewport") origin = layout_.viewport.pos;
    else if (at.panel == "inspector") origin = layout_.inspector.pos;
    else if (at.panel == "pass-graph") origin = layout_.pass_graph.pos;
    else if (at.panel == "errors") origin = layout_.errors.pos;
    return origin + glm::ivec2{at.x, at.y};
}

void Editor::input(const Command& command) {
    X11Input& x = x11();
    input_sent_ = true;
    // One frame after each event: Dear ImGui sees a button go down in one frame and up in a
    // later one, as with a hand on the mouse.
    if (const auto* mouse = std::get_if<MouseCommand>(&command)) {
        x.move(pointer_position(mouse->at));
        frame();
        if (mouse->action == "click" || mouse->action == "press") {
            x.button(mouse->button, true);
            frame();
        }
        if (mouse->action == "click" || mouse->action == "release") {
            x.button(mouse->button, false);
            frame();
        }
    } else if (const auto* drag = std::get_if<DragCommand>(&command)) {
        const glm::ivec2 from = pointer_position(drag->from);
        x.move(from);
        frame();
        x.button(drag->button, true);
        frame();
        for (int i = 1; i <= drag->steps; ++i) {
            x.move(from + glm::ivec2{drag->dx * i / drag->steps, drag->dy * i / drag->steps});
            frame();
        }
        x.button(drag->button, false);
        frame();
    } else if (const auto* key = std::get_if<KeyCommand>(&command)) {
        for (const std::string& m : key->mods) x.key(m, true);
        x.key(key->key, true);
        frame();
        x.key(key->key, false);
        for (auto m = key->mods.rbegin(); m != key->mods.rend(); ++m) x.key(*m, false);
        frame();
    }
}

void Editor::wait(const WaitCommand& command) {
    if (!watcher_) throw Error("wait: files are not watched in this run (--no-watch)");
    const int before = changes_handled_;
    // The line a test (or a person) waits for before changing a file.
    std::printf("eclat-editor: waiting for a change on disk\n");
    std::fflush(stdout);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(command.timeout_s);
    while (changes_handled_ == before) {
        if (std::chrono::steady_clock::now() > deadline)
            throw Error("wait: no file the scene uses changed on disk within " + std::to_string(command.timeout_s) + " s");
        frame();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

void Editor::write_report(const fs::path& file) {
    nlohmann::ordered_json r;
    r["scene"] = doc_.path().string();
    if (selection_) {
        nlohmann::ordered_json sel{{"file", selection_->file}, {"pointer", selection_->pointer}};
        if (!selection_->node.empty()) sel["node"] = selection_->node;
        const Entity e = world_->find(*selection_);
        if (e)
            if (const Name* name = world_->scene().world.try_get<Name>(e)) sel["name"] = name->value;
        r["selection"] = sel;
    } else {
        r["selection"] = nullptr;
    }
    const CameraSettings camera = user_camera.value_or(world_->scene().camera);
    const CameraSettings& scene_camera = file_camera_;
    r["camera"] = {{"position", {camera.position.x, camera.position.y, camera.position.z}},
                   {"target", {camera.target.x, camera.target.y, camera.target.z}},
                   {"moved", camera.position != scene_camera.position || camera.target != scene_camera.target}};
    r["dirty"] = history_.dirty();
    r["undo_steps"] = history_.size();
    r["can_redo"] = history_.can_redo();
    r["disk_conflict"] = disk_conflict_;
    r["world_error"] = world_error_;
    // World builds from the document's text (a patch, undo or redo that is not all pieces, a
    // reload of the scene file, the first patch after one that left the scene unloadable).
    r["rebuilds"] = {{"count", rebuilds_}, {"total_ms", rebuild_ms_total_}, {"last_ms", last_rebuild_ms_}};
    // Updates in place (scene/scene_patch.hpp): each patch, undo or redo that touched only pieces.
    r["incremental"] = {{"count", incremental_}, {"total_ms", incremental_ms_total_}, {"last_ms", last_incremental_ms_}};
    nlohmann::ordered_json errors = nlohmann::ordered_json::array();
    for (const ErrorLine& e : errors_) errors.push_back(e.text);
    r["errors"] = errors;
    nlohmann::ordered_json off = nlohmann::ordered_json::array();
    for (const auto& [name, on] : world_->live().pass_enabled())
        if (!on) off.push_back(name);
    r["passes_off"] = off;
    nlohmann::ordered_json widgets = nlohmann::ordered_json::array();
    for (const auto& [name, rect] : widgets_) widgets.push_back(name);
    r["widgets"] = widgets;
    write_text_file_durably(file, r.dump(2) + "\n");
}

// ---- commands ----

void Editor::run_script(const std::vector<ScriptStep>& steps) {
    for (const ScriptStep& step : steps) {
        const bool loaded_before = world_error_.empty();
        commands_.run(step);
        update_world();
        // A bad external edit a "wait" saw is shown, not a failure of the script; a command
        // that made the scene unloadable is.
        if (!world_error_.empty() && loaded_before && !std::holds_alternative<WaitCommand>(step.command)) {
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

bool Editor::edit_built(const std::function<DocJson(const DocJson&)>& make_patch, const std::string& gesture) {
    const bool continuing = !gesture.empty() && gesture == gesture_ && history_.can_undo();
    if (continuing && !command(UndoCommand{})) return false;
    // Built after the drag's earlier step came off: an override the drag added is absent again,
    // so the patch adds it again rather than replacing what is no longer there.
    DocJson patch;
    try {
        patch = make_patch(doc_.value());
    } catch (const Error& e) {
        report(e.what());
        gesture_.clear();
        return false;
    }
    if (patch.empty()) return true;
    const bool ok = command(PatchCommand{std::move(patch)});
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
    select_ref(hit ? world_->ref_of(*hit) : std::nullopt);
}

void Editor::resolve_disk_conflict(bool reload) {
    disk_conflict_ = false;
    if (!reload) {
        doc_.keep_mine();  // the next save replaces the disk's version without asking again
        return;
    }
    try {
        doc_.reload_from_disk();
        history_.clear();
        scene_file_changed_ = true;
    } catch (const Error& e) {
        report(e.what());
    }
}

// ---- the world ----

void Editor::update_world() {
    if (!world_dirty_ && !scene_file_changed_) return;
    // In place only from a world that is the document before these patches: not after a reload
    // from disk, nor while an earlier patch left the document unloadable or its first frame
    // failed (the world is older).
    std::optional<std::vector<ScenePiece>> pieces;
    if (!scene_file_changed_ && world_error_.empty() && !world_->stale()) pieces = scene_pieces(changed_pointers_);
    world_dirty_ = scene_file_changed_ = false;
    changed_pointers_.clear();
    std::optional<ReloadResult> patched;
    if (pieces) patched = world_->patch(*pieces);
    ReloadResult r;
    if (patched) {
        r = *patched;
        last_incremental_ms_ = r.ms;
        ++incremental_;
        incremental_ms_total_ += r.ms;
    } else {
        r = world_->rebuild({doc_.path()});
        last_rebuild_ms_ = r.ms;
        ++rebuilds_;
        rebuild_ms_total_ += r.ms;
    }
    world_error_ = r.ok ? std::string{} : r.error;
    if (!r.ok) report(r.error);
    if (r.ok) file_camera_ = world_->scene().camera;
    if (r.ok && !user_camera) orbit_ = cli::OrbitCamera(world_->scene().camera);
    if (watcher_ && !patched) watch_dependencies();  // a patch in place reads no other file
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
    ++changes_handled_;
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
                scene_file_changed_ = true;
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
    widgets_next_.clear();
    draw_panels(*this, input);
    widgets_.swap(widgets_next_);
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
    EditorOptions run_options = options;
    for (const ScriptStep& step : steps) run_options.watch_in_script |= std::holds_alternative<WaitCommand>(step.command);
    WindowOptions wo;
    wo.size = size;
    wo.title = "Éclat editor — " + options.scene;
    auto window = create_window(wo);
    Editor editor(*window, std::move(doc), run_options);
    editor.frame();
    editor.run_script(steps);
    if (!options.screenshot.empty()) editor.frame(options.screenshot);
    if (!options.report.empty()) editor.write_report(options.report);
    if (options.quit) return cli::kExitOk;
    editor.run();
    return cli::kExitOk;
}

}  // namespace eclat::editor
