#pragma once
// A loaded scene: the ECS world plus the assets its components refer to by index.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "assets/image.hpp"
#include "assets/material.hpp"
#include "assets/mesh.hpp"
#include "core/ecs.hpp"
#include "scene/components.hpp"
#include "graph/tone_mapping.hpp"
#include "graph/view_mode.hpp"

namespace eclat {

struct CameraSettings {
    glm::vec3 position{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_degrees = 45.0f;
    float near_plane = 0.05f;
    float far_plane = 100.0f;
    bool orthographic = false;
    float ortho_half_height = 1.0f;  // orthographic: half the view's height in world units
    // The camera's own width / height (glTF aspectRatio, or xmag / ymag); 0 = none, the output's.
    // With one, an output of another aspect keeps the field of view (or ortho extent) along the
    // larger dimension, Blender's sensor fit "Auto" (camera_projection, frame_builder.hpp).
    float aspect_ratio = 0.0f;
};

// A view the user can pick by name (--camera): the scene file's "cameras", then each glTF camera
// node the scene places (named by its node, also found by its camera's name and its entity path).
struct NamedCamera {
    std::string name;
    std::vector<std::string> aliases;
    CameraSettings settings;
};

struct AmbientLight {
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
};

// Switches that turn a map off for every material at once (the lab's before/after flags).
struct MapToggles {
    bool occlusion = true;
    bool normal = true;
    bool height = true;
};

struct Scene {
    std::filesystem::path file;
    std::filesystem::path pipeline;  // resolved path of the pass graph
    World world;
    std::vector<MeshData> meshes;
    std::vector<Material> materials;
    std::vector<ImageData> images;
    std::vector<std::string> image_files;  // same index as images
    std::vector<std::filesystem::path> dependencies;  // every file the load read, for live reload
    CameraSettings camera;
    std::vector<NamedCamera> cameras;  // named alternatives to `camera` (see NamedCamera)
    AmbientLight ambient;
    ViewMode view = ViewMode::lit;
    MapToggles maps;
    std::optional<Displacement> displacement;  // overrides every material's mode when set
    // The camera frames the scene's bounds (a bare glTF file without a camera): posing an
    // animation re-frames it around the pose drawn (refresh_camera(), scene/gltf_instance.hpp).
    bool camera_automatic = false;
    DisplaySettings display;  // "exposure", "tonemap": over the pass graph's, under the command line's
    bool shadows = true;      // "shadows": false turns every shadow map off (glTF lights cast by default)
    // What patch_scene() (scene/scene_patch.hpp) needs to update a loaded scene in place: the
    // loaded file's own "materials" (not those of its includes, prefabs or glTF files) by name →
    // index into `materials`, and whether named cameras were made from glTF camera nodes' world
    // transforms at load (a transform edit then rebuilds, as those cameras would move).
    std::map<std::string, std::uint32_t> file_materials;
    bool gltf_camera_nodes = false;
};

}  // namespace eclat
