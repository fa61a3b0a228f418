#pragma once
// The world the editor shows: the Scene built from the document's current (unsaved) text, the
// Renderer drawing it into the viewport's texture with the editor's passes added to whatever
// pass graph is in use, and the mapping between what the renderer picks and the document's
// entities. Built on LiveScene, so a failed rebuild (a patch that leaves the scene invalid, a bad
// external edit, a shader that does not compile) keeps the last good world on screen.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "editor/core/scene_document.hpp"
#include "live_scene.hpp"
#include "scene/scene_patch.hpp"
#include "viewport_target.hpp"

namespace eclat::editor {

using cli::LiveScene;
using cli::ReloadResult;

// What the user selects: an entity of the document (a glTF or prefab placement, a mesh, a
// light), by the file and JSON pointer it came from, or one node that placement brought (a glTF
// node, a prefab's entity), by its node path below the placement as "overrides" address it.
struct EntityRef {
    std::string file;
    std::string pointer;  // "/entities/2" or "/entities/0/children/1"
    std::string node;     // escaped node path ("Cube/Pebble", "a~1b"); "" = the document entity itself
    friend bool operator==(const EntityRef&, const EntityRef&) = default;
};

struct WorldOptions {
    cli::FrameOptions frame;
    cli::PipelineOptions pipeline;
    cli::CameraOptions camera;
    cli::AnimationOptions animation;
    cli::DisplayOptions display;
};

class EditorWorld {
public:
    // The first build: throws Error (exit 2) when the document does not load.
    EditorWorld(GraphicsContext& window, const SceneDocument& doc, WorldOptions options);

    Scene& scene() { return live_->scene(); }
    const Scene& scene() const { return live_->scene(); }
    Renderer& renderer() { return live_->renderer(); }
    LiveScene& live() { return *live_; }
    ViewportTarget& target() { return target_; }
    FrameSettings& settings() { return live_->settings(); }

    // Rebuilds the scene from the document's text (and the pipeline when `changed` names one of
    // its files). On failure the last good world stays; the result says why.
    ReloadResult rebuild(const std::vector<std::filesystem::path>& changed);
    // Updates the world in place from the document's text: each piece (scene/scene_patch.hpp) is
    // read again into the scene, then the scene options are applied again as after a rebuild.
    // Nothing is uploaded (the renderer reads transforms, lights, materials and the camera every
    // frame). nullopt when the pieces cannot be patched in this world (the caller rebuilds); a
    // bad value comes back as a failed result, the world unchanged.
    std::optional<ReloadResult> patch(const std::vector<ScenePiece>& pieces);
    std::vector<std::filesystem::path> dependencies() const { return live_->dependencies(); }

    // The document entity a world entity belongs to: itself or its nearest ancestor that came
    // from the document file (a glTF node's placement, a prefab's placement).
    std::optional<EntityRef> owner(Entity e) const;
    // What a click on `e` selects: the node it is (a glTF node, a prefab entity; a glTF
    // primitive's extra entity gives its node), or the document entity itself.
    std::optional<EntityRef> ref_of(Entity e) const;
    // The world entity `ref` names (null when the current world has none): the placement, or
    // the node at `ref.node` below its override root (scene/placement_nodes.hpp).
    Entity find(const EntityRef& ref) const;
    // `root` and every entity below it: what the outline pass draws around.
    std::vector<Entity> subtree(Entity root) const;

    // Renders one frame into the viewport texture (sized by target().resize() before the panels
    // record it); an error of the first frame after a rebuild or a patch comes back (the previous
    // world drew: LiveScene's after a rebuild, the pieces read again from the last drawn text
    // after a patch; the next update then rebuilds).
    std::optional<ReloadResult> render();
    // Whether the world is older than the document (a patch's first frame failed): the next
    // update must rebuild it.
    bool stale() const { return stale_; }

private:
    const SceneDocument& doc_;
    ViewportTarget target_;
    std::function<FrameSettings(Scene&)> prepare_;  // the command line's scene options, after each load or patch
    // Since the last frame drew: the pieces patched, and the text that frame drew (to put those
    // pieces back when the next frame fails).
    std::vector<ScenePiece> patched_since_drawn_;
    std::string drawn_text_;
    bool changed_since_drawn_ = false;
    bool stale_ = false;
    std::optional<LiveScene> live_;
};

}  // namespace eclat::editor
