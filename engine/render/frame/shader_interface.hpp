#pragma once
// C++ mirror of the std140 uniform blocks in shaders/include/interface.glsl.
#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "assets/material.hpp"

namespace eclat {

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxShadowedLights = 4;  // MAX_SHADOWED_LIGHTS: maps per frame, either kind
inline constexpr unsigned kFrameBlockBinding = 0;
inline constexpr unsigned kObjectBlockBinding = 1;
inline constexpr unsigned kSelectionBufferBinding = 0;  // shader storage: editor_outline.frag's selection bits
inline constexpr unsigned kUnitBaseColor = 0;  // then 1 occlusion, 2 normal, 3 height, 4 emissive
inline constexpr unsigned kUnitPassInput0 = 5;
inline constexpr unsigned kUnitShadowMaps = 14;       // sampler2DArrayShadow: sun and spot lights
inline constexpr unsigned kUnitPointShadowMaps = 15;  // samplerCubeArrayShadow: point lights
inline constexpr unsigned kUnitJointMatrices = 12;  // the draw's joint matrices, then its morph weights
inline constexpr unsigned kUnitMorphTargets = 13;   // the mesh's morph deltas
// sampler3D: Filmic's OpenColorIO tables (include/tonemap.glsl). Pass inputs start at 5 and the
// shipped graphs use at most 6 (deferred lighting: 5–10), so 11 is the first unit nobody uses.
inline constexpr unsigned kUnitFilmicLut = 11;
inline constexpr unsigned kMaxTextureUnits = 16;

struct LightBlock {
    glm::vec4 position;  // view space; w = 0: directional (xyz towards the light)
    glm::vec4 color;     // rgb = colour × intensity; w = 1: falls off with 1/d²
    glm::vec4 spot{0.0f};    // xyz = cone axis (view space, outwards); w = cone scale, 0 = not a spot
    glm::vec4 params{0.0f, 0.0f, -1.0f, 0.0f};  // x = cone offset, y = range (0 = unbounded), z = shadow layer, -1 none
};

struct FrameBlock {
    glm::mat4 view;
    glm::mat4 projection;
    glm::vec4 ambient;
    glm::ivec4 params;  // x = view mode, y = light count, z = 1 if the view shows data (no sRGB)
    glm::vec4 viewport; // x, y = output size in pixels; z = target tessellated edge length (px); w = TBN line length
    LightBlock lights[kMaxLights];
    glm::vec4 display{1.0f, 0.0f, 0.0f, 0.0f};  // x = exposure factor 2^stops, y = ToneMapper; filmic: zw = log2 range
    glm::mat4 shadow_matrices[kMaxShadowedLights]{};  // per 2D layer: view space → its texture space
    glm::vec4 shadow_params[kMaxShadowedLights]{};    // x depth bias, y normal offset, z PCF radius, w 1 = perspective
    glm::vec4 point_shadow_params[kMaxShadowedLights]{};  // per cube: x near, y far, z PCF radius, w normal offset
};

// One material map (GLSL struct MaterialMap), in u_material_maps[MapKind].
struct MapBlock {
    glm::ivec4 state{0};   // x = 1 where the map is bound and on; y = its UV set
    glm::vec4 uv_transform[2];  // two rows of an affine UV transform
};

struct ObjectBlock {
    glm::mat4 model_view;
    glm::mat4 normal_matrix;
    glm::vec4 base_color_factor;
    glm::vec4 phong;       // k_a, k_d, k_s, shininess
    glm::vec4 map_params;  // x occlusionStrength, y normalScale, z heightScale, w heightOffset
    glm::ivec4 mode;       // x displacement: 0 off, 1 vertex, 2 tessellated; y alpha: 0 opaque, 1 mask, 2 blend;
                           // z 1 = instanced; w entity index + 1 (set per draw, for the editor's ID pass)
    glm::vec4 specular;    // x specular tint (0 white … 1 base colour)
    glm::vec4 emissive;    // rgb linear emission, a = alpha cutoff
    MapBlock maps[kMapCount];  // same order as MapKind
    glm::ivec4 deform{0};      // x joint count (0 = not skinned), y 1 = eight influences, z morph targets, w vertex count
};

// std140 by hand: every member here starts where GLSL puts it. tests/render/
// shader_interface_test.cpp asks the compiled phong program for each offset and compares.
static_assert(offsetof(LightBlock, position) == 0 && offsetof(LightBlock, color) == 16 && offsetof(LightBlock, spot) == 32 &&
                  offsetof(LightBlock, params) == 48 && sizeof(LightBlock) == 64,
              "std140 layout of Light");
static_assert(offsetof(FrameBlock, view) == 0 && offsetof(FrameBlock, projection) == 64 && offsetof(FrameBlock, ambient) == 128 &&
                  offsetof(FrameBlock, params) == 144 && offsetof(FrameBlock, viewport) == 160 &&
                  offsetof(FrameBlock, lights) == 176 && offsetof(FrameBlock, display) == 176 + kMaxLights * 64 &&
                  offsetof(FrameBlock, shadow_matrices) == 192 + kMaxLights * 64 &&
                  offsetof(FrameBlock, shadow_params) == 192 + kMaxLights * 64 + kMaxShadowedLights * 64 &&
                  offsetof(FrameBlock, point_shadow_params) == 192 + kMaxLights * 64 + kMaxShadowedLights * 80,
              "std140 layout of Frame");
static_assert(sizeof(FrameBlock) == 2 * 64 + 3 * 16 + kMaxLights * 64 + 16 + kMaxShadowedLights * (64 + 16 + 16),
              "std140 size of Frame");
static_assert(offsetof(MapBlock, state) == 0 && offsetof(MapBlock, uv_transform) == 16 && sizeof(MapBlock) == 48,
              "std140 layout of MaterialMap");
static_assert(offsetof(ObjectBlock, model_view) == 0 && offsetof(ObjectBlock, normal_matrix) == 64 &&
                  offsetof(ObjectBlock, base_color_factor) == 128 && offsetof(ObjectBlock, phong) == 144 &&
                  offsetof(ObjectBlock, map_params) == 160 && offsetof(ObjectBlock, mode) == 176 &&
                  offsetof(ObjectBlock, specular) == 192 && offsetof(ObjectBlock, emissive) == 208 &&
                  offsetof(ObjectBlock, maps) == 224 && offsetof(ObjectBlock, deform) == 224 + kMapCount * sizeof(MapBlock),
              "std140 layout of Object");
static_assert(sizeof(ObjectBlock) == 2 * 64 + 6 * 16 + kMapCount * sizeof(MapBlock) + 16, "std140 size of Object");

}  // namespace eclat
