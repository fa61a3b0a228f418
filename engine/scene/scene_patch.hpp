#pragma once
// Updating a loaded scene in place after an edit of its file, instead of loading it again: the
// editor's cheap, common edits (an entity's transform or light, a material's values, the camera,
// the ambient light). An edit is classified by the JSON pointers it touches; each piece it
// touches is read again from the file's new text with the loader's own readers and written into
// the scene, so the result is what load_scene() of that text gives (tests/editor/world/ check
// it) and a bad value fails with the error load_scene() would give. Everything else (entities
// added or removed, meshes, textures, includes, prefabs, glTF placements, overrides, names) is
// not a piece: the caller loads the scene again.
#include <optional>
#include <string>
#include <vector>

#include "core/json.hpp"
#include "scene/scene.hpp"

namespace eclat {

enum class ScenePieceKind { transform, light, material, camera, ambient };

// One object of the scene file that is read again: an entity's "transform" or "light"
// (`pointer` is the entity's: "/entities/2", "/entities/0/children/1"), a material
// ("/materials/rock"), "/camera" or "/ambient".
struct ScenePiece {
    ScenePieceKind kind = ScenePieceKind::transform;
    std::string pointer;
    friend bool operator==(const ScenePiece&, const ScenePiece&) = default;
    friend auto operator<=>(const ScenePiece&, const ScenePiece&) = default;
};

// The pieces that JSON pointers into a scene file touch (every "path" and "from" of a JSON
// Patch), each once, in a stable order; nullopt when any pointer touches something that is not
// a piece. Pieces:
//   /entities/I(/children/J)*/transform[/...]     the entity's transform
//   /entities/I(/children/J)*/light[/...]         the entity's light
//   /materials/NAME/KEY[/...]                     the material's values; KEY is not a texture key
//   /camera[/...], /ambient[/...]
std::optional<std::vector<ScenePiece>> scene_pieces(const std::vector<std::string>& pointers);

// Reads each piece again from `doc`, the new text of the file `scene` was loaded from (by
// load_scene(), with doc.file() the same name), and writes it into the scene; entities that
// moved are posed again (scene/animation.hpp's pose_scene(), then refresh_camera()), which
// recomputes every WorldTransform. The result equals load_scene(doc).
//
// Returns false, changing nothing, where the scene cannot be patched and must be loaded again:
// a piece's entity or material is not in this scene, a light appears or disappears, a material's
// textures are named differently, the camera or ambient light is absent or layered over an
// include's, the followed glTF camera or glTF camera nodes would need moving. Throws Error, as
// load_scene() would and changing nothing, when a piece's new value is bad.
bool patch_scene(Scene& scene, const JsonDocument& doc, const std::vector<ScenePiece>& pieces);

}  // namespace eclat
