#pragma once
// Named cameras: a scene file's "cameras" and every glTF camera node a scene places, picked
// by name (or by number for a glTF file rendered directly) with --camera.
#include <string>
#include <vector>

#include "assets/gltf_asset.hpp"
#include "scene/scene.hpp"

namespace eclat {

// A glTF camera node placed in the world, named by its node (else its camera's name, else
// "camera N"), also found by its camera's name and its entity path.
struct GltfCameraNode {
    Entity node;
    GltfCamera camera;
    std::string name;
    std::vector<std::string> aliases;
};

// The camera nodes of an instantiated asset below `root`, depth first (the order in which the
// first one is the file's default camera).
std::vector<GltfCameraNode> gltf_camera_nodes(const World& world, Entity root, const GltfAsset& asset);

// Appends each as a NamedCamera; world transforms must be up to date.
void add_gltf_cameras(Scene& scene, const std::vector<GltfCameraNode>& nodes);

// Makes the named camera the scene's camera: a name or alias of Scene::cameras, or a number N,
// the Nth of them (0-based; for a glTF file, its camera nodes in file order). Throws Error
// naming the scene file and listing the available names when none matches.
void select_camera(Scene& scene, const std::string& name);

}  // namespace eclat
