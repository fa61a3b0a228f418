#pragma once
// A loaded scene: the ECS world plus the assets its components refer to by index.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "assets/image.hpp"
#include "assets/mesh.hpp"
#include "core/ecs.hpp"
#include "scene/components.hpp"
#include "scene/view_mode.hpp"

namespace eclat {

struct CameraSettings {
    glm::vec3 position{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_degrees = 45.0f;
    float near_plane = 0.05f;
    float far_plane = 100.0f;
};

struct AmbientLight {
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
};

enum class TextureWrap { repeat, clamp, mirror };
enum class TextureFilter { nearest, linear };

struct TextureSlot {
    int image = -1;  // index into Scene::images; -1 = none
    int uv_set = 0;  // which UV set samples it (0 or 1)
    bool enabled = true;  // false keeps the file but draws as if the map were absent
    TextureWrap wrap = TextureWrap::repeat;
    TextureFilter filter = TextureFilter::linear;
    bool mipmaps = true;
};

struct PhongParameters {
    float ka = 0.1f;
    float kd = 0.9f;
    float ks = 0.5f;
    float shininess = 32.0f;
};

// How a height map moves the surface: not at all, per vertex of the mesh, or per vertex of a
// GPU-tessellated mesh (detail beyond the stored vertices).
enum class Displacement { off, vertex, tessellated };

// The material maps on their fixed texture units (shaders/include/interface.glsl).
enum class MapKind { base_color = 0, occlusion = 1, normal = 2, height = 3 };
inline constexpr int kMapCount = 4;

struct Material {
    std::string name;
    glm::vec4 base_color{1.0f};  // linear RGBA factor
    TextureSlot maps[kMapCount];  // base colour is sRGB; occlusion, normal and height are linear
    float occlusion_strength = 1.0f;  // ambient *= mix(1, ao, strength)
    float normal_scale = 1.0f;        // scales the normal map's xy
    float height_scale = 0.2f;        // displacement = (height - offset) * scale, along the normal
    float height_offset = 0.0f;
    Displacement displacement = Displacement::vertex;  // used only when a height map is present
    PhongParameters phong;

    TextureSlot& map(MapKind k) { return maps[static_cast<int>(k)]; }
    const TextureSlot& map(MapKind k) const { return maps[static_cast<int>(k)]; }
    // Bound, enabled, and not switched off for the whole frame.
    bool uses(MapKind k) const { return map(k).image >= 0 && map(k).enabled; }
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
    CameraSettings camera;
    AmbientLight ambient;
    ViewMode view = ViewMode::lit;
    MapToggles maps;
    std::optional<Displacement> displacement;  // overrides every material's mode when set
};

}  // namespace eclat
