#pragma once
// Fits a shadow map's view to the scene: the view and projection a light-view pass renders with.
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "scene/bounds.hpp"
#include "scene/components.hpp"

namespace eclat {

// Depth-buffer texels of a shadow map are compared, not read: see shadow_visibility() in
// shaders/include/lighting.glsl. These keep acne off lit surfaces at the cost of a little
// light leaking into contact shadows.
inline constexpr float kShadowDepthBias = 0.0005f;
inline constexpr float kShadowNormalOffsetTexels = 1.5f;
inline constexpr int kShadowPcfRadius = 1;  // 3×3 taps of the 2×2 compare filter

struct LightView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    float texel_world = 0.0f;  // world-space size of one shadow-map texel near the scene's centre
};

// The view and projection a shadow pass renders `light` (at `world`) with, fitted to `bounds`
// (the scene's, world_bounds()): directional lights get an orthographic box around the bounding
// sphere, spots a perspective frustum with their cone. nullopt for lights that cast no shadow
// map (casts_shadow_map) and for empty bounds.
std::optional<LightView> fit_light_view(const Light& light, const glm::mat4& world, const Bounds& bounds, glm::ivec2 map_size);

}  // namespace eclat
