#include "scene/scene_patch.hpp"

#include <algorithm>
#include <variant>

#include "core/json_pointer.hpp"
#include "core/transform.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_instance.hpp"
#include "scene/scene_reader.hpp"

namespace eclat {

namespace {

bool is_index(const std::string& token) {
    return !token.empty() && token.size() < 10 &&
           std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
           (token == "0" || token[0] != '0');
}

std::string join(const std::vector<std::string>& tokens, std::size_t count) {
    std::string out;
    for (std::size_t i = 0; i < count; ++i) out += "/" + pointer_token(tokens[i]);
    return out;
}

bool is_texture_key(const std::string& key) {
    return std::find_if(std::begin(scene_reading::kMapKeys), std::end(scene_reading::kMapKeys),
                        [&](const char* k) { return key == k; }) != std::end(scene_reading::kMapKeys);
}

std::optional<ScenePiece> piece_of(const std::vector<std::string>& t) {
    if (t.empty()) return std::nullopt;
    if (t[0] == "camera") return ScenePiece{ScenePieceKind::camera, "/camera"};
    if (t[0] == "ambient") return ScenePiece{ScenePieceKind::ambient, "/ambient"};
    // A value inside a material, not the material itself (a new or removed material changes
    // which materials exist) and not a texture (its image would have to be read).
    if (t[0] == "materials") {
        if (t.size() < 3 || is_texture_key(t[2])) return std::nullopt;
        return ScenePiece{ScenePieceKind::material, join(t, 2)};
    }
    if (t[0] != "entities") return std::nullopt;
    // /entities/I, then /children/J any number of times, then the entity's own key.
    std::size_t at = 1;
    if (at >= t.size() || !is_index(t[at])) return std::nullopt;
    ++at;
    while (at + 1 < t.size() && t[at] == "children" && is_index(t[at + 1])) at += 2;
    if (at >= t.size()) return std::nullopt;
    if (t[at] == "transform") return ScenePiece{ScenePieceKind::transform, join(t, at)};
    if (t[at] == "light") return ScenePiece{ScenePieceKind::light, join(t, at)};
    return std::nullopt;
}

Entity entity_at(const World& world, const std::string& file, const std::string& pointer) {
    Entity found;
    world.view<SourceRef>().each([&](Entity e, const SourceRef& s) {
        if (!found && s.pointer == pointer && s.file == file) found = e;
    });
    return found;
}

const Json* value_at(const Json& root, const std::string& pointer) {
    const Json::json_pointer p(pointer);
    return root.contains(p) ? &root.at(p) : nullptr;
}

}  // namespace

std::optional<std::vector<ScenePiece>> scene_pieces(const std::vector<std::string>& pointers) {
    std::vector<ScenePiece> pieces;
    for (const std::string& pointer : pointers) {
        std::optional<ScenePiece> piece = piece_of(split_pointer(pointer));
        if (!piece) return std::nullopt;
        pieces.push_back(std::move(*piece));
    }
    std::sort(pieces.begin(), pieces.end());
    pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
    return pieces;
}

namespace scene_reading {

// Reads pieces with a SceneReader over the new text. The reader's load state and scope stay
// empty: the readers used here (transform, light, camera, ambient, material values) resolve no
// path and name no image.
struct ScenePatcher {
    struct Staged {
        ScenePieceKind kind;
        Entity entity;
        std::uint32_t material = 0;
        std::variant<Transform, Light, Material, CameraSettings, AmbientLight> value;
    };

    ScenePatcher(Scene& s, const JsonDocument& d) : scene(s), doc(d) {}

    Scene& scene;
    const JsonDocument& doc;
    LoadState state{scene, SceneLoadOptions{}};
    Scope scope;
    SceneReader reader{doc, scene, state, scope, {std::filesystem::path(doc.file()).lexically_normal().string()}};

    // Settings of the file itself: where it includes others, theirs are layered under its own.
    bool layered() const { return doc.root().is_object() && doc.root().contains("include"); }

    bool has_camera_follow() const {
        bool any = false;
        scene.world.view<CameraFollow>().each([&](Entity, const CameraFollow&) { any = true; });
        return any;
    }

    // nullopt: the piece cannot be patched (the caller loads the scene again).
    std::optional<Staged> stage(const ScenePiece& piece) {
        const Json* value = value_at(doc.root(), piece.pointer);
        switch (piece.kind) {
            case ScenePieceKind::transform:
            case ScenePieceKind::light: {
                // glTF camera nodes became named cameras at load, from their world transforms.
                if (piece.kind == ScenePieceKind::transform && scene.gltf_camera_nodes) return std::nullopt;
                const Entity e = entity_at(scene.world, doc.file(), piece.pointer);
                if (!e || !value) return std::nullopt;
                JsonObject o(doc, *value, piece.pointer);
                if (piece.kind == ScenePieceKind::transform) {
                    Transform t;
                    if (o.has("transform")) reader.read_transform(o.object("transform"), t);
                    return Staged{piece.kind, e, 0, t};
                }
                // A light that comes or goes changes the scene's light order: load again.
                if (!o.has("light") || !scene.world.try_get<Light>(e)) return std::nullopt;
                return Staged{piece.kind, e, 0, reader.read_light(o.object("light"))};
            }
            case ScenePieceKind::material: {
                const std::string name = split_pointer(piece.pointer).back();
                auto index = scene.file_materials.find(name);
                if (index == scene.file_materials.end() || !value) return std::nullopt;
                const Material& before = scene.materials[index->second];
                JsonObject m(doc, *value, piece.pointer);
                Material mat;
                mat.name = name;
                for (int k = 0; k < kMapCount; ++k) {
                    // The same texture keys as at load: the slots (and their images) stay.
                    if (m.has(kMapKeys[k]) != (before.maps[k].image >= 0)) return std::nullopt;
                    mat.maps[k] = before.maps[k];
                }
                reader.read_material_keys(m, mat, false, true);
                m.finish();
                return Staged{piece.kind, {}, index->second, std::move(mat)};
            }
            case ScenePieceKind::camera: {
                // A glTF camera leads when the file sets none; an include's camera lies under this one.
                if (!value || layered() || has_camera_follow() || scene.camera_automatic) return std::nullopt;
                CameraSettings c;
                reader.read_camera(JsonObject(doc, *value, piece.pointer), c);
                return Staged{piece.kind, {}, 0, c};
            }
            case ScenePieceKind::ambient: {
                if (!value || layered()) return std::nullopt;
                AmbientLight a;
                reader.read_ambient(JsonObject(doc, *value, piece.pointer), a);
                return Staged{piece.kind, {}, 0, a};
            }
        }
        return std::nullopt;
    }

    void commit(Staged& s) {
        switch (s.kind) {
            // The component setter as the loader uses it; pose_scene() then propagates.
            case ScenePieceKind::transform: scene.world.get<Transform>(s.entity) = std::get<Transform>(s.value); break;
            case ScenePieceKind::light: scene.world.get<Light>(s.entity) = std::get<Light>(s.value); break;
            case ScenePieceKind::material: scene.materials[s.material] = std::move(std::get<Material>(s.value)); break;
            case ScenePieceKind::camera: scene.camera = std::get<CameraSettings>(s.value); break;
            case ScenePieceKind::ambient: scene.ambient = std::get<AmbientLight>(s.value); break;
        }
    }
};

}  // namespace scene_reading

bool patch_scene(Scene& scene, const JsonDocument& doc, const std::vector<ScenePiece>& pieces) {
    scene_reading::ScenePatcher patcher(scene, doc);
    // Every piece is read before any is written: a bad value leaves the scene as it was.
    std::vector<scene_reading::ScenePatcher::Staged> staged;
    for (const ScenePiece& piece : pieces) {
        auto s = patcher.stage(piece);
        if (!s) return false;
        staged.push_back(std::move(*s));
    }
    bool moved = false;
    for (auto& s : staged) {
        patcher.commit(s);
        moved = moved || s.kind == ScenePieceKind::transform;
    }
    if (moved) {
        // What load_scene() ends with: the pose (world transforms, skins), and the followed
        // glTF camera put back on its node.
        pose_scene(scene);
        refresh_camera(scene);
    }
    return true;
}

}  // namespace eclat
