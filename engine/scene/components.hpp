#pragma once
// Scene components: plain structs stored in the World (core/ecs.hpp). Transform, WorldTransform
// and the hierarchy live in core/transform.hpp.
#include <cstdint>
#include <string>

#include <vector>

#include <glm/mat4x4.hpp>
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

// Draws the entity's mesh once per matrix (each applied before the entity's world transform),
// in one instanced draw call: EXT_mesh_gpu_instancing.
struct Instances {
    std::vector<glm::mat4> matrices;
};

enum class LightType { directional, point, spot };

// Directional lights shine along `direction` (in their entity's frame; world space for scene
// files, −Z of the node for glTF); point and spot lights sit at their entity's world position,
// spots shining along `direction` within their cone. Scene-file point lights do not fall off
// (the seed's Phong model has no attenuation term); glTF point and spot lights are physical and
// fall off with the inverse square of distance, windowed to zero at `range` (KHR_lights_punctual).
struct Light {
    LightType type = LightType::directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    bool inverse_square = false;
    float range = 0.0f;  // 0 = unbounded
    // Spot cone half-angles in radians: full intensity inside `inner_cone`, none outside
    // `outer_cone`, the glTF spec's smooth falloff between.
    float inner_cone = 0.0f;
    float outer_cone = 0.7853982f;
    // Drawn into a shadow map by pipelines with a shadow pass: "view": "lights" renders every
    // caster (suns and spots into a 2D array, points into cube maps; at most kMaxShadowedLights
    // a frame, docs/shadows.md), "view": "light:N" the N-th caster in scene order alone.
    bool cast_shadows = false;
};

}  // namespace eclat
