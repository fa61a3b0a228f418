#include "editor_world.hpp"

#include <chrono>

#include "core/json.hpp"
#include "core/transform.hpp"
#include "graph/editor_passes.hpp"
#include "scene/node_paths.hpp"
#include "scene/placement_nodes.hpp"
#include "scene/scene_dependencies.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::editor {

EditorWorld::EditorWorld(GraphicsContext& window, const SceneDocument& doc, WorldOptions o) : doc_(doc), target_(window) {
    cli::LiveSceneOptions live_options;
    live_options.scene_file = doc.path();
    OffscreenRequest choice;  // the same --pipeline / --pass handling as the other verbs
    cli::apply_pipeline_options(o.pipeline, choice);
    live_options.pipeline = choice.pipeline;
    live_options.pass_enabled = choice.pass_enabled;
    prepare_ = [o](Scene& scene) {
        cli::apply_scene_options(o.frame, scene);
        cli::apply_camera_options(o.camera, scene);
        cli::apply_animation_options(o.animation, scene);
        FrameSettings settings = cli::frame_settings(o.frame, scene);
        cli::apply_display_options(o.display, settings);
        return settings;
    };
    live_options.prepare = prepare_;
    // The document's text, not the file: an unsaved edit is what the viewport shows.
    live_options.load = [this](const std::filesystem::path& file) {
        Scene scene = load_scene(JsonDocument::parse(doc_.text(), file.string()));
        add_scene_dependencies(scene);
        return scene;
    };
    live_options.adapt_graph = [](PassGraph graph) { return with_editor_passes(std::move(graph)); };
    live_.emplace(target_, std::move(live_options));
    drawn_text_ = doc.text();
}

ReloadResult EditorWorld::rebuild(const std::vector<std::filesystem::path>& changed) {
    ReloadResult r = live_->reload(changed);
    if (r.ok) {
        // The world is the document's text again; what LiveScene keeps to go back to is its own.
        stale_ = false;
        patched_since_drawn_.clear();
        changed_since_drawn_ = true;
    }
    return r;
}

std::optional<ReloadResult> EditorWorld::render() {
    try {
        std::optional<ReloadResult> r = live_->render();
        if (r) {
            stale_ = true;  // the rebuild's first frame failed: the world before it drew
        } else if (changed_since_drawn_) {
            drawn_text_ = doc_.text();
            patched_since_drawn_.clear();
            changed_since_drawn_ = false;
        }
        return r;
    } catch (const Error& e) {
        // A patch's first frame failed (a program it needs does not build): the pieces go back
        // to what the last frame drew, which then draws.
        if (patched_since_drawn_.empty()) throw;
        ReloadResult r;
        r.ok = false;
        r.error = e.what();
        r.error_file = e.where().file;
        const JsonDocument drawn = JsonDocument::parse(drawn_text_, doc_.path().string());
        if (!patch_scene(live_->scene(), drawn, patched_since_drawn_)) throw;
        prepare_(live_->scene());  // its scene options; the frame's settings stay the caller's
        patched_since_drawn_.clear();
        changed_since_drawn_ = false;
        stale_ = true;
        live_->render();
        return r;
    }
}

std::optional<ReloadResult> EditorWorld::patch(const std::vector<ScenePiece>& pieces) {
    const auto start = std::chrono::steady_clock::now();
    ReloadResult r;
    r.scene = true;
    try {
        // The same name the load gives the text, so the scene's SourceRefs and the errors match.
        const JsonDocument text = JsonDocument::parse(doc_.text(), doc_.path().string());
        if (!patch_scene(live_->scene(), text, pieces)) return std::nullopt;
        patched_since_drawn_.insert(patched_since_drawn_.end(), pieces.begin(), pieces.end());
        changed_since_drawn_ = true;
        live_->settings() = prepare_(live_->scene());
    } catch (const Error& e) {
        r.ok = false;
        r.error = e.what();
        r.error_file = e.where().file;
    }
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return r;
}

std::optional<EntityRef> EditorWorld::owner(Entity e) const {
    const World& world = scene().world;
    const std::string file = doc_.path().string();
    for (Entity at = e; at && world.valid(at);) {
        if (const SourceRef* ref = world.try_get<SourceRef>(at); ref && ref->file == file && !ref->pointer.empty())
            return EntityRef{ref->file, ref->pointer, ""};
        const Hierarchy* h = world.try_get<Hierarchy>(at);
        at = h ? h->parent : Entity::null();
    }
    return std::nullopt;
}

std::optional<EntityRef> EditorWorld::ref_of(Entity e) const {
    const World& world = scene().world;
    const std::optional<PlacedNode> placed = placed_node(world, e, doc_.path().string());
    if (!placed) return std::nullopt;
    const SourceRef& ref = world.get<SourceRef>(placed->placement);
    return EntityRef{ref.file, ref.pointer, placed->path};
}

Entity EditorWorld::find(const EntityRef& ref) const {
    Entity found;
    scene().world.view<SourceRef>().each([&](Entity e, const SourceRef& s) {
        if (!found && s.file == ref.file && s.pointer == ref.pointer) found = e;
    });
    if (!found || ref.node.empty()) return found;
    bool ambiguous = false;
    return find_by_path(scene().world, override_root(scene().world, found), ref.node, ambiguous);
}

std::vector<Entity> EditorWorld::subtree(Entity root) const {
    std::vector<Entity> out;
    const World& world = scene().world;
    if (!world.valid(root)) return out;
    std::vector<Entity> stack{root};
    while (!stack.empty()) {
        Entity e = stack.back();
        stack.pop_back();
        out.push_back(e);
        if (const Hierarchy* h = world.try_get<Hierarchy>(e))
            for (Entity c = h->first_child; c; c = world.get<Hierarchy>(c).next_sibling) stack.push_back(c);
    }
    return out;
}

}  // namespace eclat::editor
