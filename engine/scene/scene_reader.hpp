#pragma once
// The scene reader's parts, shared by the files that implement it: scene_loader.cpp (files,
// includes, top-level settings, cameras), scene_entities.cpp (entities, prefabs, glTF
// placements), scene_materials.cpp (materials, textures, images), scene_overrides.cpp.
// Internal to the scene layer: load_scene() (scene_loader.hpp) is the way in.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assets/gltf_asset.hpp"
#include "assets/material_params.hpp"
#include "core/json.hpp"
#include "core/path_policy.hpp"
#include "scene/gltf_instance.hpp"
#include "scene/scene_cameras.hpp"
#include "scene/scene.hpp"
#include "scene/scene_load_options.hpp"

namespace eclat::scene_reading {

struct ImageUse {
    MapKind kind;
    std::string pointer;
};

struct PendingImage {
    std::filesystem::path path;
    std::string pointer;  // where the scene first named it, for errors
    const JsonDocument* doc = nullptr;  // the file that named it
    std::vector<ImageUse> uses;
    std::size_t index = 0;  // its slot in Scene::images, reserved when first named
};

struct LoadedGltf {
    std::unique_ptr<GltfAsset> asset;
    GltfResources resources;
};

// What one load_scene() call shares across every file it reads.
struct LoadState {
    LoadState(Scene& s, const SceneLoadOptions& o) : scene(s), options(o) {}

    Scene& scene;
    SceneLoadOptions options;
    PathPolicy paths;  // the roots every file of this load may name (core/path_policy.hpp)
    std::filesystem::path top_directory;  // chains in messages are relative to it
    std::map<std::string, std::unique_ptr<JsonDocument>> documents;  // resolved path → parsed once
    std::map<std::string, std::size_t> image_index;  // resolved path → index into pending
    std::vector<PendingImage> pending;
    std::map<std::string, LoadedGltf> gltf_cache;
    std::map<std::string, std::uint32_t> shape_meshes;  // shape and its parameters → Scene::meshes index
    std::optional<std::uint32_t> default_material;
    std::map<std::uint32_t, std::string> material_pointer;  // material index → where it was defined
    // Entity names per level (parent entity's bits; null = the scene's roots) → where named first.
    std::map<std::uint32_t, std::map<std::string, std::string>> names_at_level;
    std::vector<GltfCameraNode> gltf_cameras;  // named cameras once world transforms are known
    bool scene_camera_given = false;
    GltfCameraPlacement gltf_camera;  // the first glTF camera, used when the scene sets none

    // Runs `f`; in check mode (options.errors set) an Error it throws is recorded and the load
    // goes on with the next piece, otherwise it propagates.
    template <class F>
    void attempt(F&& f) {
        if (!options.errors) return f();
        try {
            f();
        } catch (const Error& e) {
            options.errors->push_back(e);
        }
    }

    // The parsed file at `path`, read once per load. `chain` holds the files being read
    // around this one (the includer first); naming one of them again is a cycle, refused at
    // `pointer` of `from` with the chain spelt out.
    const JsonDocument& document(const std::filesystem::path& path, const JsonDocument& from, const std::string& pointer,
                                 const std::vector<std::string>& chain);
};

// The names one file and its includes share: materials by name (later definitions win), and
// the entity their top-level entities hang under.
struct Scope {
    Entity parent;        // null for the scene file, the instance entity for a prefab
    bool prefab = false;  // a prefab's own settings (camera, ambient, pipeline, ...) are not used
    struct MaterialDef {
        class SceneReader* reader = nullptr;
        const Json* value = nullptr;
        std::string pointer;
    };
    std::map<std::string, MaterialDef> material_defs;  // winners, read once every file was seen
    std::map<std::string, std::uint32_t> materials;    // name → Scene::materials index
};

class SceneReader {
public:
    SceneReader(const JsonDocument& doc, Scene& scene, LoadState& state, Scope& scope, std::vector<std::string> chain);

    // The whole file: its includes (depth first), every file's settings and materials, then
    // every file's entities in order.
    void read();
    // What the top-level file alone does at the end: images, world transforms, cameras.
    void finish_scene();

    // scene_patch.cpp reads one piece of a file again (a transform, a light, a material's
    // values, the camera, the ambient light) with these same readers, so an edited value gives
    // the scene and the error a full load would.
    friend struct ScenePatcher;

private:
    std::filesystem::path resolve(const std::string& named, const std::string& pointer) const;

    // scene_loader.cpp
    void gather(std::vector<SceneReader*>& files, std::vector<std::unique_ptr<SceneReader>>& owned);
    void read_settings();
    void read_camera(JsonObject camera, CameraSettings& c) const;
    void read_ambient(JsonObject ambient, AmbientLight& a) const;
    void read_cameras(JsonObject cameras);
    void read_entities();
    void finish_root();

    // scene_materials.cpp
    void collect_material_defs(JsonObject materials);
    void read_material(const std::string& name, const Json& value, const std::string& pointer);
    // Every key a scene material takes, onto `mat` (absent keys keep its values); an override
    // (`with_toggles`) also takes "maps": {"occlusion": false, ...}. With `keep_maps` the texture
    // keys are accepted but not read: `mat` keeps the slots it has (scene_patch.cpp).
    void read_material_keys(JsonObject& m, Material& mat, bool with_toggles, bool keep_maps = false);
    static void read_params(JsonObject& m, Material& mat, bool overridable);
    static void read_param(JsonObject& o, const MaterialParam& row, Material& mat);
    static void read_map_toggles(JsonObject maps, Material& mat);
    TextureSlot read_texture(JsonObject& owner, const std::string& key, MapKind kind);
    std::uint32_t default_material();
    void check_uv_sets(JsonObject& entity, const MeshRenderer& r) const;

    // scene_entities.cpp
    void read_entity(const Json& value, const std::string& pointer, Entity parent);
    void claim_name(JsonObject& o, Entity parent, const std::string& name);
    void place_gltf(JsonObject& o, Entity e);
    void read_animation(JsonObject a, Entity root);
    void place_prefab(JsonObject& o, Entity e);
    void read_transform(JsonObject t, Transform& out) const;
    std::uint32_t read_mesh(JsonObject m);
    Light read_light(JsonObject l) const;

    // scene_overrides.cpp
    // Material overrides of a glTF placement, on copies of its materials: the new resources.
    GltfResources override_gltf_materials(JsonObject& by_name, const GltfAsset& asset, GltfResources resources);
    // Material overrides of a prefab instance, onto its own materials (`names`: the prefab's).
    void override_prefab_materials(JsonObject& by_name, const std::map<std::string, std::uint32_t>& names);
    // "nodes": {"path/to/node": {...}} under `root`; `own` are the placement's material names.
    void override_nodes(JsonObject& nodes, Entity root, const std::map<std::string, std::uint32_t>& own);
    std::uint32_t material_by_name(JsonObject& o, const std::string& key, const std::map<std::string, std::uint32_t>& own);

    const JsonDocument& doc_;
    Scene& scene_;
    LoadState& state_;
    Scope& scope_;
    std::vector<std::string> chain_;  // resolved files from the top-level one to this
    std::filesystem::path base_;
    std::optional<JsonObject> root_;
};

// Scene-file keys of the material maps, in MapKind order.
inline constexpr const char* kMapKeys[kMapCount] = {"baseColorTexture", "occlusionTexture", "normalTexture", "heightTexture",
                                                    "emissiveTexture"};

// Reads every pending image (decoding it, or only its header when the options say so) and
// checks it suits each map that uses it; errors carry the pointer of the key that named it.
void read_images(LoadState& state);

}  // namespace eclat::scene_reading
