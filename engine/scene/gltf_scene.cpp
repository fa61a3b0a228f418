#include "scene/gltf_scene.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "assets/gltf_asset.hpp"
#include "core/file_io.hpp"
#include "core/transform.hpp"
#include "scene/gltf_instance.hpp"
#include "scene/scene_dependencies.hpp"
#include "scene/scene_loader.hpp"

namespace eclat {

Scene scene_from_gltf(const std::filesystem::path& file) {
    GltfAsset asset = load_gltf(file);
    Scene scene;
    scene.file = file;
    scene.pipeline = default_pipeline_path();
    GltfResources resources = append_gltf_resources(scene, asset);
    GltfCameraPlacement camera;
    instantiate_gltf(scene, asset, resources, Transform{}, Entity::null(), &camera);
    update_world_transforms(scene.world);
    if (camera.found) use_gltf_camera(scene, camera.node, camera.camera);
    else scene.camera = frame_bounds(scene);
    if (scene.world.size<Light>() == 0) {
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
    scene.ambient = {glm::vec3(1.0f), 1.0f};
    return scene;
}

Scene load_any_scene(const std::filesystem::path& file) {
    std::string ext = lowercase_extension(file);
    Scene scene = ext == ".gltf" || ext == ".glb" ? scene_from_gltf(file) : load_scene(file);
    add_scene_dependencies(scene);
    return scene;
}

}  // namespace eclat
