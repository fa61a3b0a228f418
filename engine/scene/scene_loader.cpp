#include "scene/scene_loader.hpp"

#include <future>
#include <map>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>

#include "assets/gltf_asset.hpp"
#include "assets/material_params.hpp"
#include "assets/shapes.hpp"
#include "core/json.hpp"
#include "core/path_policy.hpp"
#include "core/paths.hpp"
#include "core/suggest.hpp"
#include "core/transform.hpp"
#include "scene/gltf_instance.hpp"

namespace eclat {

std::filesystem::path default_pipeline_path() { return data_directory() / "scenes" / "pipelines" / "forward.json"; }

namespace {

// Scene-file keys of the material maps, in MapKind order.
constexpr const char* kMapKeys[kMapCount] = {"baseColorTexture", "occlusionTexture", "normalTexture", "heightTexture",
                                             "emissiveTexture"};

struct ImageUse {
    MapKind kind;
    std::string pointer;
};

struct PendingImage {
    std::filesystem::path path;
    std::string pointer;  // where the scene first named it, for errors
    std::vector<ImageUse> uses;
    std::size_t index = 0;  // its slot in Scene::images, reserved when first named
};

class SceneReader {
public:
    SceneReader(const JsonDocument& doc, Scene& scene, PathPolicy paths)
        : doc_(doc), scene_(scene), base_(std::filesystem::path(doc.file()).parent_path()), paths_(std::move(paths)) {}

    void read() {
        JsonObject root(doc_, doc_.root(), "");
        root.allow("$schema");
        root.string("description", "");
        scene_.pipeline = root.has("pipeline") ? resolve(root.string("pipeline"), "/pipeline") : default_pipeline_path();
        std::error_code ec;
        if (!std::filesystem::is_regular_file(scene_.pipeline, ec))
            root.fail("pipeline", "pipeline file not found: " + scene_.pipeline.string());
        scene_camera_given_ = root.has("camera");
        if (root.has("camera")) read_camera(root.object("camera"));
        if (root.has("ambient")) read_ambient(root.object("ambient"));
        if (root.has("view")) {
            std::string name = root.choice("view", "lit", view_mode_names());
            scene_.view = *parse_view_mode(name);
        }
        if (root.has("maps")) read_map_toggles(root.object("maps"));
        if (root.has("displacement")) scene_.displacement = read_displacement(root);
        if (root.has("materials")) read_materials(root.object("materials"));
        if (root.has("entities")) {
            const Json& list = root.at("entities");
            if (!list.is_array()) root.fail("entities", "expected an array of entities, found " + json_type_name(list));
            for (std::size_t i = 0; i < list.size(); ++i) read_entity(list[i], "/entities/" + std::to_string(i), Entity::null());
        }
        root.finish();
        decode_images();
        update_world_transforms(scene_.world);
        if (gltf_camera_.found) use_gltf_camera(scene_, gltf_camera_.node, gltf_camera_.camera);
    }

private:
    // Every path the scene names (pipeline, textures, glTF files) passes here: relative to the
    // scene's folder, confined to the load's roots (core/path_policy.hpp). A refusal throws at
    // `pointer`, naming the path as written and as resolved, before the file is opened.
    std::filesystem::path resolve(const std::string& named, const std::string& pointer) const {
        ResolvedPath r = paths_.resolve(base_, named);
        if (!r.refusal.empty()) doc_.fail(pointer, r.refusal);
        return r.path;
    }

    void read_camera(JsonObject camera) {
        CameraSettings& c = scene_.camera;
        c.position = camera.vec3("position", c.position);
        c.target = camera.vec3("target", c.target);
        c.up = camera.vec3("up", c.up);
        c.fov_y_degrees = static_cast<float>(camera.number("fovY", c.fov_y_degrees, 1.0, 179.0));
        c.near_plane = static_cast<float>(camera.number("near", c.near_plane, 1e-6, 1e6));
        c.far_plane = static_cast<float>(camera.number("far", c.far_plane, 1e-6, 1e9));
        if (c.far_plane <= c.near_plane) camera.fail("far", "far plane must be beyond the near plane");
        if (glm::length(c.position - c.target) < 1e-6f) camera.fail("target", "camera target equals its position");
        camera.finish();
    }

    void read_ambient(JsonObject ambient) {
        scene_.ambient.color = ambient.vec3("color", scene_.ambient.color);
        scene_.ambient.intensity = static_cast<float>(ambient.number("intensity", scene_.ambient.intensity, 0.0, 1e6));
        ambient.finish();
    }

    void read_materials(JsonObject materials) {
        for (const auto& [name, value] : materials.json().items()) {
            JsonObject m(doc_, value, materials.pointer_of(name));
            materials.allow(name);
            Material mat;
            mat.name = name;
            // A texture alone should glow as painted (glTF's factor defaults to 0 instead).
            if (m.has("emissiveTexture")) mat.emissive = glm::vec3(1.0f);
            read_params(m, mat, false);
            for (int k = 0; k < kMapCount; ++k)
                if (m.has(kMapKeys[k])) mat.maps[k] = read_texture(m, kMapKeys[k], static_cast<MapKind>(k));
            read_params(m, mat, true);
            m.finish();
            material_index_[name] = static_cast<std::uint32_t>(scene_.materials.size());
            material_pointer_.push_back(m.pointer());
            scene_.materials.push_back(std::move(mat));
        }
        materials.finish();
    }

    // The material parameters (assets/material_params.hpp) with a scene key: those a glTF
    // override may also set (`overridable`), or those only a scene material sets. Absent keys
    // keep the current value; rows of one scene_group are read from that sub-object ("phong").
    static void read_params(JsonObject& m, Material& mat, bool overridable) {
        std::string_view group_done;
        for (const MaterialParam& row : material_params()) {
            if (row.scene_key.empty() || row.scene_override != overridable) continue;
            if (row.scene_group.empty()) {
                read_param(m, row, mat);
                continue;
            }
            if (row.scene_group == group_done) continue;
            group_done = row.scene_group;
            const std::string group(row.scene_group);
            if (!m.has(group)) continue;
            JsonObject sub = m.object(group);
            for (const MaterialParam& member : material_params())
                if (member.scene_group == row.scene_group && !member.scene_key.empty()) read_param(sub, member, mat);
            sub.finish();
        }
    }

    // One row at its scene key, through JsonObject's checked readers (their messages are the
    // scene file's, and the glTF door words its own errors alike).
    static void read_param(JsonObject& o, const MaterialParam& row, Material& mat) {
        const std::string key(row.scene_key);
        const ParamValue current = row.get(mat);
        switch (row.type) {
            case ParamType::number:
                row.set(mat, static_cast<float>(o.number(key, std::get<float>(current), row.min, row.max)));
                break;
            case ParamType::choice:
                if (o.has(key)) {
                    int index = o.choice_index(key, 0, choice_names(row));
                    row.set(mat, ParamValue(std::in_place_type<int>, row.choices[static_cast<std::size_t>(index)].value));
                }
                break;
            case ParamType::boolean: row.set(mat, o.boolean(key, std::get<bool>(current))); break;
            case ParamType::rgb: row.set(mat, o.vec3(key, std::get<glm::vec3>(current))); break;
            case ParamType::rgba: row.set(mat, o.vec4(key, std::get<glm::vec4>(current))); break;
        }
    }

    // The scene-wide displacement mode: the material row's choices, parsed straight to the enum.
    static Displacement read_displacement(JsonObject& o) {
        const MaterialParam& row = material_param("displacement");
        int index = o.choice_index("displacement", 0, choice_names(row));
        return static_cast<Displacement>(row.choices[static_cast<std::size_t>(index)].value);
    }

    void read_map_toggles(JsonObject maps) {
        scene_.maps.occlusion = maps.boolean("occlusion", true);
        scene_.maps.normal = maps.boolean("normal", true);
        scene_.maps.height = maps.boolean("height", true);
        maps.finish();
    }

    // A texture is a path string or {"file": path, "uvSet": 0|1, "enabled": bool,
    // "wrap": ..., "filter": ..., "mipmaps": ...}.
    TextureSlot read_texture(JsonObject& owner, const std::string& key, MapKind kind) {
        TextureSlot slot;
        const Json& v = owner.at(key);
        std::string file;
        std::string pointer = owner.pointer_of(key);
        if (v.is_string()) {
            file = v.get<std::string>();
        } else if (v.is_object()) {
            JsonObject t(doc_, v, pointer);
            file = t.string("file");
            pointer = t.pointer_of("file");
            slot.uv_set = t.integer("uvSet", 0, 0, 1);
            slot.enabled = t.boolean("enabled", true);
            constexpr TextureWrap kWraps[] = {TextureWrap::repeat, TextureWrap::clamp, TextureWrap::mirror};
            constexpr TextureFilter kFilters[] = {TextureFilter::linear, TextureFilter::nearest};
            slot.wrap = kWraps[t.choice_index("wrap", 0, {"repeat", "clamp", "mirror"})];
            slot.wrap_t = slot.wrap;
            slot.filter = kFilters[t.choice_index("filter", 0, {"linear", "nearest"})];
            slot.mipmaps = t.boolean("mipmaps", true);
            t.finish();
        } else {
            owner.fail(key, "expected a texture path or object, found " + json_type_name(v));
        }
        std::filesystem::path path = resolve(file, pointer);
        auto found = image_index_.find(path.string());
        std::size_t pending;
        if (found != image_index_.end()) {
            pending = found->second;
        } else {
            // Reserve the image's slot now; glTF assets placed later append after it.
            pending = pending_.size();
            image_index_[path.string()] = pending;
            pending_.push_back({path, pointer, {}, scene_.images.size()});
            scene_.images.emplace_back();
            scene_.image_files.push_back(path.string());
        }
        pending_[pending].uses.push_back({kind, pointer});
        slot.image = static_cast<int>(pending_[pending].index);
        return slot;
    }

    // What each map needs from its file, checked once the image is decoded.
    void check_image_use(const ImageData& image, const PendingImage& pending) const {
        for (const auto& use : pending.uses) {
            if (is_color_map(use.kind) && image.type != PixelType::u8)
                doc_.fail(use.pointer, pending.path.string() +
                                           ": a colour texture (base colour, emissive) must be 8-bit sRGB, this one has " +
                                           (image.type == PixelType::u16 ? "16-bit" : "floating-point") + " pixels");
            if (use.kind == MapKind::normal && image.source_channels < 3)
                doc_.fail(use.pointer, pending.path.string() + ": a normal map needs RGB (tangent-space xyz), this image has " +
                                           std::to_string(image.source_channels) + " channel(s)");
        }
    }

    // Decodes every referenced image in parallel; the first failure is reported with the JSON
    // pointer of the key that named the file.
    void decode_images() {
        std::vector<std::future<ImageData>> jobs;
        for (const auto& p : pending_)
            jobs.push_back(std::async(std::launch::async, [path = p.path] { return load_image(path); }));
        for (std::size_t i = 0; i < jobs.size(); ++i) {
            try {
                ImageData& image = scene_.images[pending_[i].index];
                image = jobs[i].get();
                check_image_use(image, pending_[i]);
            } catch (const Error& e) {
                if (!e.where().pointer.empty()) {
                    for (std::size_t k = i + 1; k < jobs.size(); ++k) jobs[k].wait();
                    throw;
                }
                for (std::size_t k = i + 1; k < jobs.size(); ++k) jobs[k].wait();
                doc_.fail(pending_[i].pointer, e.what());
            }
        }
    }

    void read_entity(const Json& value, const std::string& pointer, Entity parent) {
        JsonObject o(doc_, value, pointer);
        World& world = scene_.world;
        Entity e = world.create();
        world.emplace<SourceRef>(e, SourceRef{doc_.file(), pointer});
        if (o.has("name")) world.emplace<Name>(e, Name{o.string("name")});
        Transform& t = world.emplace<Transform>(e);
        if (o.has("transform")) read_transform(o.object("transform"), t);
        world.emplace<WorldTransform>(e);
        if (parent) set_parent(world, e, parent);

        if (o.has("mesh")) {
            MeshRenderer r;
            r.mesh = read_mesh(o.object("mesh"));
            if (o.has("material")) {
                std::string name = o.string("material");
                auto it = material_index_.find(name);
                if (it == material_index_.end()) {
                    std::vector<std::string> names;
                    for (const auto& [n, _] : material_index_) names.push_back(n);
                    o.fail("material", "unknown material '" + name + "'" + did_you_mean(name, names));
                }
                r.material = it->second;
                check_uv_sets(o, r);
            } else {
                r.material = default_material();
            }
            world.emplace<MeshRenderer>(e, r);
        } else if (o.has("material")) {
            o.fail("material", "a material needs a mesh on the same entity");
        }
        if (o.has("light")) world.emplace<Light>(e, read_light(o.object("light")));
        if (o.has("gltf")) {
            if (o.has("mesh")) o.fail("gltf", "an entity places either a 'mesh' or a 'gltf', not both");
            place_gltf(o, e);
        } else if (o.has("overrides")) {
            o.fail("overrides", "'overrides' apply to a placed glTF: add a 'gltf' key");
        }
        if (o.has("children")) {
            const Json& children = o.at("children");
            if (!children.is_array()) o.fail("children", "expected an array of entities, found " + json_type_name(children));
            for (std::size_t i = 0; i < children.size(); ++i)
                read_entity(children[i], o.pointer_of("children") + "/" + std::to_string(i), e);
        }
        o.finish();
    }

    // A glTF file under this entity. The file is read once however often it is placed; its
    // meshes, images and materials are shared by every placement without overrides.
    void place_gltf(JsonObject& o, Entity e) {
        std::filesystem::path path = resolve(o.string("gltf"), o.pointer_of("gltf"));
        auto it = gltf_cache_.find(path.string());
        if (it == gltf_cache_.end()) {
            LoadedGltf loaded;
            try {
                GltfLoadOptions options;
                options.paths = &paths_;  // the scene's roots, not the glTF's own project
                loaded.asset = std::make_unique<GltfAsset>(load_gltf(path, options));
            } catch (const Error& err) {
                o.fail("gltf", err.what());
            }
            loaded.resources = append_gltf_resources(scene_, *loaded.asset);
            it = gltf_cache_.emplace(path.string(), std::move(loaded)).first;
        }
        const GltfAsset& asset = *it->second.asset;
        GltfResources resources = it->second.resources;
        if (o.has("overrides")) resources = apply_overrides(o.object("overrides"), asset, resources);
        GltfCameraPlacement* camera = scene_camera_given_ || gltf_camera_.found ? nullptr : &gltf_camera_;
        instantiate_gltf(scene_, asset, resources, Transform{}, e, camera);
    }

    // Per-placement material changes, by material name (names survive a re-export; indices do
    // not): {"materials": {"Rock": {"phong": {...}, "normalScale": 0.5, "maps": {"occlusion": false}}}}.
    GltfResources apply_overrides(JsonObject overrides, const GltfAsset& asset, GltfResources resources) {
        JsonObject by_name = overrides.object("materials");
        overrides.finish();
        // This placement gets its own copies of the asset's materials.
        std::uint32_t copies = static_cast<std::uint32_t>(scene_.materials.size());
        for (std::uint32_t i = 0; i < asset.materials.size(); ++i)
            scene_.materials.push_back(scene_.materials[resources.first_material + i]);
        resources.first_material = copies;
        std::vector<std::string> names;
        for (const auto& m : asset.materials) names.push_back(m.name);
        for (const auto& [name, value] : by_name.json().items()) {
            auto found = std::find(names.begin(), names.end(), name);
            if (found == names.end()) by_name.fail(name, "the glTF has no material '" + name + "'" + did_you_mean(name, names));
            by_name.allow(name);
            Material& m = scene_.materials[copies + static_cast<std::uint32_t>(found - names.begin())];
            JsonObject mo(doc_, value, by_name.pointer_of(name));
            read_params(mo, m, true);
            if (mo.has("maps")) {
                JsonObject maps = mo.object("maps");
                m.map(MapKind::base_color).enabled = maps.boolean("baseColor", m.map(MapKind::base_color).enabled);
                m.map(MapKind::occlusion).enabled = maps.boolean("occlusion", m.map(MapKind::occlusion).enabled);
                m.map(MapKind::normal).enabled = maps.boolean("normal", m.map(MapKind::normal).enabled);
                m.map(MapKind::height).enabled = maps.boolean("height", m.map(MapKind::height).enabled);
                m.map(MapKind::emissive).enabled = maps.boolean("emissive", m.map(MapKind::emissive).enabled);
                maps.finish();
            }
            mo.finish();
        }
        by_name.finish();
        return resources;
    }

    // A map sampled with UV set 1 needs a mesh that has one.
    void check_uv_sets(JsonObject& entity, const MeshRenderer& r) const {
        const Material& mat = scene_.materials[r.material];
        const MeshData& mesh = scene_.meshes[r.mesh];
        for (int k = 0; k < kMapCount; ++k) {
            if (mat.maps[k].image >= 0 && mat.maps[k].uv_set == 1 && mesh.uv1.empty())
                entity.fail("material", "material '" + mat.name + "' samples its " + kMapKeys[k] +
                                            " with uvSet 1, but this mesh has only one UV set (see " +
                                            material_pointer_[r.material] + ")");
        }
    }

    void read_transform(JsonObject t, Transform& out) {
        out.translation = t.vec3("translation", out.translation);
        if (t.has("rotation") && t.has("rotationEuler"))
            t.fail("rotationEuler", "give either 'rotation' (quaternion) or 'rotationEuler' (degrees), not both");
        if (t.has("rotation")) {
            glm::vec4 q = t.vec4("rotation", {0, 0, 0, 1});
            if (glm::length(q) < 1e-6f) t.fail("rotation", "quaternion [x, y, z, w] has zero length");
            out.rotation = glm::normalize(glm::quat(q.w, q.x, q.y, q.z));
        }
        if (t.has("rotationEuler")) {
            glm::vec3 deg = t.vec3("rotationEuler", glm::vec3(0));
            out.rotation = glm::quat(glm::radians(deg));
        }
        if (t.has("scale") && t.at("scale").is_number()) {
            float s = static_cast<float>(t.number("scale", 1.0, -1e6, 1e6));
            out.scale = glm::vec3(s);
        } else {
            out.scale = t.vec3("scale", out.scale);
        }
        t.finish();
    }

    std::uint32_t read_mesh(JsonObject m) {
        m.at("shape");  // required: a missing shape is reported as such, at the mesh
        std::string shape = m.choice("shape", "", {"uvsphere", "plane", "cube", "mirrored-plane"});
        MeshData mesh;
        if (shape == "uvsphere") {
            int segments = m.integer("segments", 64, 3, 4096);
            int rings = m.integer("rings", 32, 2, 4096);
            mesh = make_uv_sphere(segments, rings, static_cast<float>(m.number("radius", 1.0, 1e-6, 1e6)));
        } else if (shape == "plane" || shape == "mirrored-plane") {
            glm::vec2 size = m.vec2("size", {2.0f, 2.0f});
            if (size.x <= 0 || size.y <= 0) m.fail("size", "plane size must be positive");
            int sub = m.integer("subdivisions", shape == "plane" ? 1 : 2, 1, 4096);
            if (shape == "mirrored-plane" && sub % 2 != 0)
                m.fail("subdivisions", "a mirrored plane needs an even number of subdivisions (the mirror line is a grid line)");
            mesh = shape == "plane" ? make_plane(size.x, size.y, sub) : make_mirrored_uv_plane(size.x, size.y, sub);
        } else {
            mesh = make_cube(static_cast<float>(m.number("size", 1.0, 1e-6, 1e6)));
        }
        m.finish();
        scene_.meshes.push_back(std::move(mesh));
        return static_cast<std::uint32_t>(scene_.meshes.size() - 1);
    }

    Light read_light(JsonObject l) {
        Light light;
        l.at("type");  // required: a missing type is reported as such, at the light
        std::string type = l.choice("type", "", {"directional", "point", "spot"});
        light.type = type == "point" ? LightType::point : type == "spot" ? LightType::spot : LightType::directional;
        light.color = l.vec3("color", light.color);
        light.intensity = static_cast<float>(l.number("intensity", light.intensity, 0.0, 1e9));
        if (light.type != LightType::point) {
            light.direction = l.vec3("direction", light.direction);
            if (glm::length(light.direction) < 1e-6f) l.fail("direction", "direction has zero length");
            light.direction = glm::normalize(light.direction);
        }
        if (light.type == LightType::spot) {
            // Degrees in scene files (people write 30, not 0.5236); radians inside.
            float inner = static_cast<float>(l.number("innerConeDegrees", 0.0, 0.0, 90.0));
            float outer = static_cast<float>(l.number("outerConeDegrees", 45.0, 0.0, 90.0));
            if (inner >= outer)
                l.fail(l.has("innerConeDegrees") ? "innerConeDegrees" : "outerConeDegrees",
                       "innerConeDegrees must be smaller than outerConeDegrees");
            light.inner_cone = glm::radians(inner);
            light.outer_cone = glm::radians(outer);
        }
        light.cast_shadows = l.boolean("castShadows", false);
        l.finish();
        return light;
    }

    std::uint32_t default_material() {
        if (!default_material_) {
            Material m;
            m.name = "(default)";
            default_material_ = static_cast<std::uint32_t>(scene_.materials.size());
            scene_.materials.push_back(m);
            material_pointer_.push_back("(default material)");
        }
        return *default_material_;
    }

    const JsonDocument& doc_;
    Scene& scene_;
    std::filesystem::path base_;
    PathPolicy paths_;
    std::map<std::string, std::uint32_t> material_index_;
    std::map<std::string, std::size_t> image_index_;  // resolved path → index into pending_
    std::vector<PendingImage> pending_;
    std::optional<std::uint32_t> default_material_;
    std::vector<std::string> material_pointer_;  // JSON pointer of each material, by index
    struct LoadedGltf {
        std::unique_ptr<GltfAsset> asset;
        GltfResources resources;
    };
    std::map<std::string, LoadedGltf> gltf_cache_;
    bool scene_camera_given_ = false;
    GltfCameraPlacement gltf_camera_;  // the first glTF camera, used when the scene sets none
};

}  // namespace

Scene load_scene(const std::filesystem::path& file) {
    JsonDocument doc = JsonDocument::load(file);
    Scene scene;
    scene.file = file;
    SceneReader(doc, scene, PathPolicy::for_file(file)).read();
    return scene;
}

}  // namespace eclat
