#pragma once
// Scene components: plain structs stored in the World (core/ecs.hpp). Transform, WorldTransform
// and the hierarchy live in core/transform.hpp.
#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

namespace eclat {

struct Name {
    std::string value;
};

// Which scene-file entry an entity came from, for error messages and (later) the editor.
struct SourceRef {
    std::string file;
    std::string pointer;
};

struct MeshRenderer {
    std::uint32_t mesh = 0;      // index into Scene::meshes
    std::uint32_t material = 0;  // index into Scene::materials
};

enum class LightType { directional, point };

// Directional lights shine along `direction` (in their entity's frame; world space for scene
// files, −Z of the node for glTF); point lights sit at their entity's world position. Scene-file
// point lights do not fall off (the seed's Phong model has no attenuation term); glTF point
// lights are physical and fall off with the inverse square of distance.
struct Light {
    LightType type = LightType::directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    bool inverse_square = false;
};

}  // namespace eclat
