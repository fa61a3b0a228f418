#include "scene/gltf_scene.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "assets/gltf_asset.hpp"
#include "core/file_io.hpp"
#include "core/transform.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_instance.hpp"
#include "scene/scene_cameras.hpp"
#include "scene/scene_dependencies.hpp"
#include "scene/scene_loader.hpp"

namespace eclat {

Scene scene_from_gltf(const std::filesystem::path& file, const SceneLoadOptions& options) {
    GltfLoadOptions gltf_options;
    gltf_options.decode_images = options.decode_images;
    gltf_options.build_mip_chains = options.build_mip_chains;
    gltf_options.handoff = options.handoff;
    GltfAsset asset = load_gltf(file, gltf_options);
    Scene scene;
    scene.file = file;
    scene.pipeline = default_pipeline_path();
    GltfResources resources = append_gltf_resources(scene, asset);
    GltfCameraPlacement camera;
    Entity root = instantiate_gltf(scene, asset, resources, Transform{}, Entity::null(), &camera);
    pose_scene(scene);  // skins follow the rest pose's joints
    add_gltf_cameras(scene, gltf_camera_nodes(scene.world, root, asset));
    if (camera.found) follow_gltf_camera(scene, camera.node, camera.camera);
    else scene.camera = frame_bounds(scene);
    scene.camera_automatic = !camera.found;
    // A file with its own lights is lit as Blender lights it: the ambient stands in for Blender's
    // default world (grey 0.0509), which a dielectric's k_a = 0.25 sees as 0.25 × 0.2 ≈ 0.05.
    // A file without lights gets a readable preview instead: a key light and a full ambient.
    scene.ambient = {glm::vec3(1.0f), kGltfWorldAmbient};
    if (scene.world.size<Light>() == 0) {
        scene.ambient = {glm::vec3(1.0f), 1.0f};
        // A key light from the upper left behind the camera, so an unlit file still reads.
        glm::vec3 forward = glm::normalize(scene.camera.target - scene.camera.position);
        glm::vec3 right = glm::normalize(glm::cross(forward, scene.camera.up));
        glm::vec3 up = glm::cross(right, forward);
        Entity e = scene.world.create();
        scene.world.emplace<Name>(e, Name{"default key light"});
        scene.world.emplace<Transform>(e);
        scene.world.emplace<WorldTransform>(e);
        Light key;
        key.direction = glm::normalize(forward - 0.6f * up + 0.5f * right);
        key.intensity = 1.0f;
        scene.world.emplace<Light>(e, key);
    }
    return scene;
}

Scene load_any_scene(const std::filesystem::path& file, const SceneLoadOptions& options) {
    std::string ext = lowercase_extension(file);
    Scene scene = ext == ".gltf" || ext == ".glb" ? scene_from_gltf(file, options) : load_scene(file, options);
    add_scene_dependencies(scene);
    return scene;
}

}  // namespace eclat
