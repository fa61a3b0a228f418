#pragma once
// C++ mirror of the std140 uniform blocks in shaders/include/interface.glsl.
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace eclat {

inline constexpr int kMaxLights = 8;
inline constexpr unsigned kFrameBlockBinding = 0;
inline constexpr unsigned kObjectBlockBinding = 1;
inline constexpr unsigned kUnitBaseColor = 0;  // then 1 occlusion, 2 normal, 3 height
inline constexpr unsigned kUnitPassInput0 = 4;
inline constexpr unsigned kMaxTextureUnits = 16;

struct LightBlock {
    glm::vec4 position;  // view space; w = 0: directional (xyz towards the light)
    glm::vec4 color;     // rgb = colour × intensity; w = 1: falls off with 1/d²
};

struct FrameBlock {
    glm::mat4 view;
    glm::mat4 projection;
    glm::vec4 ambient;
    glm::ivec4 params;  // x = view mode, y = light count, z = 1 if the view shows data (no sRGB)
    glm::vec4 viewport; // x, y = output size in pixels; z = target tessellated edge length (px); w = TBN line length
    LightBlock lights[kMaxLights];
};

struct ObjectBlock {
    glm::mat4 model_view;
    glm::mat4 normal_matrix;
    glm::vec4 base_color_factor;
    glm::vec4 phong;       // k_a, k_d, k_s, shininess
    glm::ivec4 maps;       // 1 where the map is bound and on: x base colour, y occlusion, z normal, w height
    glm::ivec4 uv_sets;    // UV set of each map, same order
    glm::vec4 map_params;  // x occlusionStrength, y normalScale, z heightScale, w heightOffset
    glm::ivec4 mode;       // x displacement: 0 off, 1 vertex, 2 tessellated; y alpha: 0 opaque, 1 mask, 2 blend
    glm::vec4 specular;    // x specular tint (0 white … 1 base colour)
    glm::vec4 emissive;    // rgb linear emission, a = alpha cutoff
    glm::vec4 uv_transform[8];  // per map (same order as maps), two rows of an affine UV transform
};

static_assert(sizeof(FrameBlock) == 2 * 64 + 3 * 16 + kMaxLights * 32, "std140 layout of Frame");
static_assert(sizeof(ObjectBlock) == 2 * 64 + 16 * 16, "std140 layout of Object");

}  // namespace eclat
