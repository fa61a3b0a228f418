#include "scene/scene_cameras.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/suggest.hpp"
#include "core/transform.hpp"
#include "scene/gltf_instance.hpp"
#include "scene/node_paths.hpp"

namespace eclat {

namespace {

void walk(const World& world, Entity e, const GltfAsset& asset, std::vector<GltfCameraNode>& out) {
    const SourceRef* ref = world.try_get<SourceRef>(e);
    if (ref && ref->pointer.rfind("/nodes/", 0) == 0) {
        const GltfNode& n = asset.nodes[std::stoul(ref->pointer.substr(7))];
        if (n.camera >= 0) {
            const GltfCamera& cam = asset.cameras[static_cast<std::size_t>(n.camera)];
            const std::string path = entity_path(world, e);
            std::vector<std::string> aliases;
            if (!cam.name.empty() && cam.name != n.name) aliases.push_back(cam.name);
            if (!n.name.empty() && path != n.name) aliases.push_back(path);
            // Unnamed (as in many exports): its camera's name, else its number, as --camera takes it.
            std::string name = !n.name.empty() ? n.name : !cam.name.empty() ? cam.name : "camera " + std::to_string(out.size());
            out.push_back({e, cam, name, aliases});
        }
    }
    for (Entity child : children_of(world, e)) walk(world, child, asset, out);
}

}  // namespace

std::vector<GltfCameraNode> gltf_camera_nodes(const World& world, Entity root, const GltfAsset& asset) {
    std::vector<GltfCameraNode> out;
    walk(world, root, asset, out);
    return out;
}

void add_gltf_cameras(Scene& scene, const std::vector<GltfCameraNode>& nodes) {
    // use_gltf_camera is the one conversion from a node to camera settings and it writes the
    // scene camera: convert there, move the result out, put the scene's camera back.
    const CameraSettings own = scene.camera;
    for (const GltfCameraNode& n : nodes) {
        use_gltf_camera(scene, n.node, n.camera);
        scene.cameras.push_back({n.name, n.aliases, scene.camera});
    }
    scene.camera = own;
}

void select_camera(Scene& scene, const std::string& name) {
    // A chosen camera stays where it was named: the default camera's node no longer leads it
    // (refresh_camera() after an animation pose would otherwise move it back there).
    auto choose = [&](const NamedCamera& c) {
        std::vector<Entity> marked;
        scene.world.view<CameraFollow>().each([&](Entity e, const CameraFollow&) { marked.push_back(e); });
        for (Entity e : marked) scene.world.remove<CameraFollow>(e);
        scene.camera = c.settings;
        scene.camera_automatic = false;
    };
    for (const NamedCamera& c : scene.cameras) {
        if (c.name == name || std::find(c.aliases.begin(), c.aliases.end(), name) != c.aliases.end()) return choose(c);
    }
    const bool number = !name.empty() && name.size() < 9 &&
                        std::all_of(name.begin(), name.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (number && std::stoul(name) < scene.cameras.size()) return choose(scene.cameras[std::stoul(name)]);
    std::vector<std::string> names;
    std::string list;
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        names.push_back(scene.cameras[i].name);
        list += (i ? ", " : "") + std::to_string(i) + ": '" + scene.cameras[i].name + "'";
    }
    if (names.empty())
        throw Error({scene.file.string()}, "--camera " + name + ": the scene has no named cameras (add \"cameras\" to it)");
    throw Error({scene.file.string()},
                "--camera " + name + ": no camera '" + name + "'" + did_you_mean(name, names) + "; the scene has " + list);
}

}  // namespace eclat
