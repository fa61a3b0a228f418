// Scene entities: transforms, shapes, lights, children, and what an entity places: a glTF file
// ("gltf") or another scene file as a prefab ("scene"), either with "overrides".
#include <glm/gtc/quaternion.hpp>

#include <bit>
#include <string>

#include "assets/shapes.hpp"
#include "core/suggest.hpp"
#include "core/transform.hpp"
#include "scene/animation.hpp"
#include "scene/node_paths.hpp"
#include "scene/scene_reader.hpp"

namespace eclat::scene_reading {

void SceneReader::read_entity(const Json& value, const std::string& pointer, Entity parent) {
    JsonObject o(doc_, value, pointer);
    World& world = scene_.world;
    Entity e = world.create();
    world.emplace<SourceRef>(e, SourceRef{doc_.file(), pointer});
    if (o.has("name")) {
        std::string name = o.string("name");
        claim_name(o, parent, name);
        world.emplace<Name>(e, Name{name});
    }
    Transform& t = world.emplace<Transform>(e);
    if (o.has("transform")) read_transform(o.object("transform"), t);
    world.emplace<WorldTransform>(e);
    if (parent) set_parent(world, e, parent);

    int placements = (o.has("mesh") ? 1 : 0) + (o.has("gltf") ? 1 : 0) + (o.has("scene") ? 1 : 0);
    if (placements > 1)
        o.fail(o.has("scene") ? "scene" : "gltf", "an entity places one of 'mesh', 'gltf' or 'scene', not several");
    if (o.has("mesh")) {
        MeshRenderer r;
        r.mesh = read_mesh(o.object("mesh"));
        if (o.has("material")) {
            r.material = material_by_name(o, "material", {});
            check_uv_sets(o, r);
        } else {
            r.material = default_material();
        }
        world.emplace<MeshRenderer>(e, r);
    } else if (o.has("material")) {
        o.fail("material", "a material needs a mesh on the same entity");
    }
    if (o.has("light")) world.emplace<Light>(e, read_light(o.object("light")));
    if (o.has("gltf")) place_gltf(o, e);
    if (o.has("children")) {
        const Json& children = o.at("children");
        if (!children.is_array()) o.fail("children", "expected an array of entities, found " + json_type_name(children));
        for (std::size_t i = 0; i < children.size(); ++i)
            state_.attempt([&] { read_entity(children[i], o.pointer_of("children") + "/" + std::to_string(i), e); });
    }
    // After the children: a prefab's node paths may name them too.
    if (o.has("scene")) place_prefab(o, e);
    else if (o.has("overrides") && !o.has("gltf"))
        o.fail("overrides", "'overrides' apply to a placed glTF or scene: add a 'gltf' or 'scene' key");
    o.finish();
}

// Two entities of one name under one parent would make node paths ambiguous.
void SceneReader::claim_name(JsonObject& o, Entity parent, const std::string& name) {
    auto& names = state_.names_at_level[parent.bits()];
    const std::string where = doc_.file() + ": " + o.pointer();
    auto [it, fresh] = names.emplace(name, where);
    if (!fresh) o.fail("name", "two entities named '" + name + "' at one level (the other is " + it->second + ")");
}

// A glTF file under this entity. The file is read once however often it is placed; its
// meshes, images and materials are shared by every placement without material overrides.
void SceneReader::place_gltf(JsonObject& o, Entity e) {
    std::filesystem::path path = resolve(o.string("gltf"), o.pointer_of("gltf"));
    auto it = state_.gltf_cache.find(path.string());
    if (it == state_.gltf_cache.end()) {
        LoadedGltf loaded;
        try {
            GltfLoadOptions gltf_options;
            gltf_options.paths = &state_.paths;  // the scene's roots, not the glTF's own project
            gltf_options.decode_images = state_.options.decode_images;  // eclat check reads headers only
            gltf_options.build_mip_chains = state_.options.build_mip_chains;
            gltf_options.handoff = state_.options.handoff;
            loaded.asset = std::make_unique<GltfAsset>(load_gltf(path, gltf_options));
        } catch (const Error& err) {
            o.fail("gltf", err.what());
        }
        loaded.resources = append_gltf_resources(scene_, *loaded.asset);
        it = state_.gltf_cache.emplace(path.string(), std::move(loaded)).first;
    }
    const GltfAsset& asset = *it->second.asset;
    GltfResources resources = it->second.resources;
    std::optional<JsonObject> overrides;
    if (o.has("overrides")) {
        overrides = o.object("overrides");
        if (overrides->has("materials")) {
            JsonObject by_name = overrides->object("materials");
            resources = override_gltf_materials(by_name, asset, resources);
        }
    }
    GltfCameraPlacement* camera = state_.scene_camera_given || state_.gltf_camera.found ? nullptr : &state_.gltf_camera;
    Entity root = instantiate_gltf(scene_, asset, resources, Transform{}, e, camera);
    if (o.has("animation")) read_animation(o.object("animation"), root);
    std::vector<GltfCameraNode> cameras = gltf_camera_nodes(scene_.world, root, asset);
    state_.gltf_cameras.insert(state_.gltf_cameras.end(), cameras.begin(), cameras.end());
    if (overrides) {
        std::map<std::string, std::uint32_t> own;
        for (std::uint32_t i = 0; i < asset.materials.size(); ++i)
            own.emplace(asset.materials[i].name, resources.first_material + i);
        if (overrides->has("nodes")) {
            JsonObject nodes = overrides->object("nodes");
            override_nodes(nodes, root, own);
        }
        overrides->finish();
    }
}

// "animation": {"clip": NAME or 0-based INDEX, "time": SECONDS} on a glTF placement.
void SceneReader::read_animation(JsonObject a, Entity root) {
    AnimationPlayer* player = scene_.world.try_get<AnimationPlayer>(root);
    if (!player) a.fail("clip", "the glTF file has no animations");
    AnimationChoice choice;
    if (a.has("clip")) {
        const Json& clip = a.at("clip");
        if (clip.is_string()) choice.clip = clip.get<std::string>();
        else if (clip.is_number_integer()) choice.clip = std::to_string(clip.get<long long>());
        else a.fail("clip", "expected an animation name or a 0-based index, found " + json_type_name(clip));
        if (find_clip(*player->clips, choice.clip) < 0) {
            std::string names;
            for (std::size_t i = 0; i < player->clips->size(); ++i)
                names += (i ? ", " : "") + std::to_string(i) + " '" + (*player->clips)[i].name + "'";
            a.fail("clip", "no animation '" + choice.clip + "' in the file (it has " + names + ")");
        }
    }
    choice.time = static_cast<float>(a.number("time", 0.0, -1e9, 1e9));
    a.finish();
    choose_animation(*player, choice);
}

// Another scene file as a subtree of this entity: its entities become children (with their
// own materials, read per instance so overrides stay per instance; images are shared).
void SceneReader::place_prefab(JsonObject& o, Entity e) {
    std::filesystem::path path = resolve(o.string("scene"), o.pointer_of("scene"));
    const JsonDocument& doc = state_.document(path, doc_, o.pointer_of("scene"), chain_);
    Scope scope;
    scope.parent = e;
    scope.prefab = true;
    std::vector<std::string> chain = chain_;
    chain.push_back(path.string());
    SceneReader reader(doc, scene_, state_, scope, std::move(chain));
    reader.read();
    if (!o.has("overrides")) return;
    JsonObject overrides = o.object("overrides");
    if (overrides.has("materials")) {
        JsonObject by_name = overrides.object("materials");
        override_prefab_materials(by_name, scope.materials);
    }
    if (overrides.has("nodes")) {
        JsonObject nodes = overrides.object("nodes");
        override_nodes(nodes, e, scope.materials);
    }
    overrides.finish();
}

void SceneReader::read_transform(JsonObject t, Transform& out) const {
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

std::uint32_t SceneReader::read_mesh(JsonObject m) {
    m.at("shape");  // required: a missing shape is reported as such, at the mesh
    std::string shape = m.choice("shape", "", {"uvsphere", "plane", "cube", "mirrored-plane"});
    // The parameters as read (defaults filled in) name the mesh: equal keys build equal meshes.
    std::string key = shape;
    auto add_key = [&](auto value) { key += ' ' + std::to_string(value); };
    int segments = 0, rings = 0, sub = 0;
    float radius = 0.0f, cube = 0.0f;
    glm::vec2 size{0.0f};
    if (shape == "uvsphere") {
        segments = m.integer("segments", 64, 3, 4096);
        rings = m.integer("rings", 32, 2, 4096);
        radius = static_cast<float>(m.number("radius", 1.0, 1e-6, 1e6));
        add_key(segments), add_key(rings), add_key(std::bit_cast<std::uint32_t>(radius));
    } else if (shape == "plane" || shape == "mirrored-plane") {
        size = m.vec2("size", {2.0f, 2.0f});
        if (size.x <= 0 || size.y <= 0) m.fail("size", "plane size must be positive");
        sub = m.integer("subdivisions", shape == "plane" ? 1 : 2, 1, 4096);
        if (shape == "mirrored-plane" && sub % 2 != 0)
            m.fail("subdivisions", "a mirrored plane needs an even number of subdivisions (the mirror line is a grid line)");
        add_key(std::bit_cast<std::uint32_t>(size.x)), add_key(std::bit_cast<std::uint32_t>(size.y)), add_key(sub);
    } else {
        cube = static_cast<float>(m.number("size", 1.0, 1e-6, 1e6));
        add_key(std::bit_cast<std::uint32_t>(cube));
    }
    m.finish();
    if (state_.options.share_shapes)
        if (auto it = state_.shape_meshes.find(key); it != state_.shape_meshes.end()) return it->second;
    MeshData mesh;
    if (shape == "uvsphere") mesh = make_uv_sphere(segments, rings, radius);
    else if (shape == "plane") mesh = make_plane(size.x, size.y, sub);
    else if (shape == "mirrored-plane") mesh = make_mirrored_uv_plane(size.x, size.y, sub);
    else mesh = make_cube(cube);
    scene_.meshes.push_back(std::move(mesh));
    const auto index = static_cast<std::uint32_t>(scene_.meshes.size() - 1);
    if (state_.options.share_shapes) state_.shape_meshes.emplace(std::move(key), index);
    return index;
}

Light SceneReader::read_light(JsonObject l) const {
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

}  // namespace eclat::scene_reading
