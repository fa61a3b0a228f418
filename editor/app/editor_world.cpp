#include "editor_world.hpp"

#include "core/json.hpp"
#include "core/transform.hpp"
#include "graph/editor_passes.hpp"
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
    live_options.prepare = [o](Scene& scene) {
        cli::apply_scene_options(o.frame, scene);
        cli::apply_camera_options(o.camera, scene);
        cli::apply_animation_options(o.animation, scene);
        FrameSettings settings = cli::frame_settings(o.frame, scene);
        cli::apply_display_options(o.display, settings);
        return settings;
    };
    // The document's text, not the file: an unsaved edit is what the viewport shows.
    live_options.load = [this](const std::filesystem::path& file) {
        Scene scene = load_scene(JsonDocument::parse(doc_.text(), file.string()));
        add_scene_dependencies(scene);
        return scene;
    };
    live_options.adapt_graph = [](PassGraph graph) { return with_editor_passes(std::move(graph)); };
    live_.emplace(target_, std::move(live_options));
}

ReloadResult EditorWorld::rebuild(const std::vector<std::filesystem::path>& changed) { return live_->reload(changed); }

std::optional<EntityRef> EditorWorld::owner(Entity e) const {
    const World& world = scene().world;
    const std::string file = doc_.path().string();
    for (Entity at = e; at && world.valid(at);) {
        if (const SourceRef* ref = world.try_get<SourceRef>(at); ref && ref->file == file && !ref->pointer.empty())
            return EntityRef{ref->file, ref->pointer};
        const Hierarchy* h = world.try_get<Hierarchy>(at);
        at = h ? h->parent : Entity::null();
    }
    return std::nullopt;
}

Entity EditorWorld::find(const EntityRef& ref) const {
    Entity found;
    scene().world.view<SourceRef>().each([&](Entity e, const SourceRef& s) {
        if (!found && s.file == ref.file && s.pointer == ref.pointer) found = e;
    });
    return found;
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
