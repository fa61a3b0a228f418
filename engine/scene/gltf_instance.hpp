#pragma once
// Puts a loaded glTF asset into a scene: its meshes, materials and images are appended once per
// asset (several placements share them), and each placement becomes entities — one per node,
// plus one child per extra primitive or instance — under a root with the placement's transform.
#include <string>
#include <vector>

#include "assets/gltf_asset.hpp"
#include "scene/scene.hpp"

namespace eclat {

// Where an asset's resources start in the scene's arrays after it was appended.
struct GltfResources {
    std::uint32_t first_mesh = 0;
    std::uint32_t first_material = 0;
    std::uint32_t default_material = 0;  // for primitives without a material
    int first_image = 0;
};

// Moves the asset's mesh data and decoded images into the scene (they are the bulk of its
// memory, and instantiating needs only the node tree, meshes and materials, which stay).
GltfResources append_gltf_resources(Scene& scene, GltfAsset& asset);

// Creates the asset's node tree under a new root entity (returned) placed by `root_transform`,
// parented to `parent` (may be null). Lights become Light components in Phong units (see
// docs/gltf.md); the first camera node found, depth-first, is reported through `camera`.
struct GltfCameraPlacement {
    bool found = false;
    Entity node;
    GltfCamera camera;
};
Entity instantiate_gltf(Scene& scene, const GltfAsset& asset, const GltfResources& resources, const Transform& root_transform,
                        Entity parent, GltfCameraPlacement* camera = nullptr);

// Phong intensity from KHR_lights_punctual units, undoing Blender's watt conversion and adding
// Lambert's 1/π: a sun's lux / 683 is Blender's strength in W/m², a point or spot light's
// candela / 683 is W/sr (falling off with 1/d², Light::inverse_square); divided by π, so a
// diffuse k_d = 1 surface gives the radiance Cycles gives.
float phong_intensity_from_gltf(const GltfLight& light);

// A camera that frames the world-space bounds of every mesh (for files without a camera).
CameraSettings frame_bounds(const Scene& scene);

// Sets the scene camera from a glTF camera node's world transform (−Z forward, +Y up).
void use_gltf_camera(Scene& scene, Entity node, const GltfCamera& camera);
// The same, and marks the node (CameraFollow, the only one marked) so the scene camera follows
// it when an animation moves it: the file's default camera.
void follow_gltf_camera(Scene& scene, Entity node, const GltfCamera& camera);

// On the glTF camera node the scene camera comes from (at most one entity has it).
struct CameraFollow {
    GltfCamera camera;
};

// After the scene is posed (an animation applied): the camera follows its glTF camera node, or
// re-frames the pose when it is automatic (Scene::camera_automatic); a scene file's stays.
void refresh_camera(Scene& scene);

}  // namespace eclat
