// "overrides" on a glTF or prefab placement: materials by name, taking every key a scene
// material takes, and nodes by path (transform, visible, material).
#include <algorithm>

#include "core/suggest.hpp"
#include "core/transform.hpp"
#include "scene/node_paths.hpp"
#include "scene/scene_reader.hpp"

namespace eclat::scene_reading {

namespace {

std::vector<std::string> keys_of(const std::map<std::string, std::uint32_t>& a, const std::map<std::string, std::uint32_t>& b) {
    std::vector<std::string> names;
    for (const auto& [n, _] : a) names.push_back(n);
    for (const auto& [n, _] : b)
        if (!a.count(n)) names.push_back(n);
    return names;
}

// Hidden: nothing in the subtree draws or lights (its meshes also leave the bounds).
void hide(World& world, Entity root) {
    for (Entity e : subtree(world, root)) {
        world.remove<MeshRenderer>(e);
        world.remove<Instances>(e);
        world.remove<Light>(e);
    }
}

}  // namespace

// A material name as a scene entity or node override gives it: the file's own materials
// first, then the placement's (`own`: the glTF's or the prefab's).
std::uint32_t SceneReader::material_by_name(JsonObject& o, const std::string& key,
                                            const std::map<std::string, std::uint32_t>& own) {
    std::string name = o.string(key);
    if (auto it = scope_.materials.find(name); it != scope_.materials.end()) return it->second;
    if (auto it = own.find(name); it != own.end()) return it->second;
    std::vector<std::string> names = keys_of(scope_.materials, own);
    o.fail(key, "unknown material '" + name + "'" + did_you_mean(name, names));
}

// Per-placement material changes, by material name (names survive a re-export; indices do
// not): {"Rock": {"baseColor": [...], "phong": {...}, "normalTexture": "...", "maps": {...}}}.
GltfResources SceneReader::override_gltf_materials(JsonObject& by_name, const GltfAsset& asset, GltfResources resources) {
    // This placement gets its own copies of the asset's materials.
    std::uint32_t copies = static_cast<std::uint32_t>(scene_.materials.size());
    for (std::uint32_t i = 0; i < asset.materials.size(); ++i)
        scene_.materials.push_back(scene_.materials[resources.first_material + i]);
    resources.first_material = copies;
    std::vector<std::string> names;
    for (const auto& m : asset.materials) names.push_back(m.name);
    for (const auto& [name, value] : by_name.json().items()) {
        by_name.allow(name);
        state_.attempt([&, &name = name, &value = value] {
            auto found = std::find(names.begin(), names.end(), name);
            if (found == names.end()) by_name.fail(name, "the glTF has no material '" + name + "'" + did_you_mean(name, names));
            Material& m = scene_.materials[copies + static_cast<std::uint32_t>(found - names.begin())];
            JsonObject mo(doc_, value, by_name.pointer_of(name));
            read_material_keys(mo, m, true);
            mo.finish();
        });
    }
    by_name.finish();
    return resources;
}

// A prefab's materials are its instance's own already: overrides change them in place.
void SceneReader::override_prefab_materials(JsonObject& by_name, const std::map<std::string, std::uint32_t>& names) {
    std::vector<std::string> list;
    for (const auto& [n, _] : names) list.push_back(n);
    for (const auto& [name, value] : by_name.json().items()) {
        by_name.allow(name);
        state_.attempt([&, &name = name, &value = value] {
            auto found = names.find(name);
            if (found == names.end()) by_name.fail(name, "the scene has no material '" + name + "'" + did_you_mean(name, list));
            JsonObject mo(doc_, value, by_name.pointer_of(name));
            read_material_keys(mo, scene_.materials[found->second], true);
            mo.finish();
        });
    }
    by_name.finish();
}

void SceneReader::override_nodes(JsonObject& nodes, Entity root, const std::map<std::string, std::uint32_t>& own) {
    World& world = scene_.world;
    for (const auto& [path, value] : nodes.json().items()) {
        nodes.allow(path);
        state_.attempt([&, &path = path, &value = value] {
            bool ambiguous = false;
            Entity node = find_by_path(world, root, path, ambiguous);
            if (!node) {
                nodes.fail(path, "no node at path '" + path + "'" + did_you_mean(path, paths_below(world, root)) +
                                     " (node names joined by '/', a '/' inside a name written ~1)");
            }
            if (ambiguous) nodes.fail(path, "more than one node has the path '" + path + "'; rename one of them");
            JsonObject no(doc_, value, nodes.pointer_of(path));
            if (no.has("transform")) read_transform(no.object("transform"), world.get<Transform>(node));
            if (no.has("material")) {
                std::uint32_t material = material_by_name(no, "material", own);
                // The node's mesh, and the primitives a glTF node carries as unnamed-step children.
                bool any = false;
                for (Entity e : subtree(world, node)) {
                    const SourceRef* ref = world.try_get<SourceRef>(e);
                    bool own_primitive = e == node || (ref && ref->pointer.empty() && parent_of(world, e) == node);
                    if (!own_primitive) continue;
                    if (MeshRenderer* r = world.try_get<MeshRenderer>(e)) {
                        r->material = material;
                        any = true;
                    }
                }
                if (!any) no.fail("material", "node '" + path + "' has no mesh to take a material");
            }
            if (!no.boolean("visible", true)) hide(world, node);
            no.finish();
        });
    }
    nodes.finish();
}

}  // namespace eclat::scene_reading
