#pragma once
// A loaded scene: the ECS world plus the assets its components refer to by index.
#include <filesystem>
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
    AmbientLight ambient;
    ViewMode view = ViewMode::lit;
    MapToggles maps;
    std::optional<Displacement> displacement;  // overrides every material's mode when set
};

}  // namespace eclat
