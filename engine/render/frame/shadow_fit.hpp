#pragma once
// Fits shadow maps' views to the scene: the views and projections a light-view pass renders with.
#include <array>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "scene/bounds.hpp"
#include "scene/components.hpp"

namespace eclat {

// Depth-buffer texels of a shadow map are compared, not read: see the shadow lookups in
// shaders/include/lighting.glsl. A map is rendered with slope-scaled polygon offset
// (kShadowPolygonOffset*) and looked up from a point moved along the geometric normal by
// kShadowNormalOffsetTexels texels; a small constant depth bias comes on top for the 2D maps.
// These keep acne off lit surfaces facing the light at any angle while a contact shadow starts
// within about a texel of the contact.
inline constexpr float kShadowDepthBias = 0.0005f;
inline constexpr float kShadowNormalOffsetTexels = 1.5f;
inline constexpr float kShadowPolygonOffsetFactor = 1.5f, kShadowPolygonOffsetUnits = 2.0f;
inline constexpr int kShadowPcfRadius = 1;  // 3×3 taps of the 2×2 compare filter

struct LightView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    // World-space size of one shadow-map texel: everywhere for an orthographic (sun) map, at unit
    // distance from the light for a perspective (spot) one, whose texels grow with distance.
    float texel_world = 0.0f;
    bool perspective = false;
};

// The view and projection a shadow pass renders `light` (at `world`) with, fitted to `bounds`
// (the scene's, world_bounds()): directional lights get an orthographic box around the bounding
// sphere, spots a perspective frustum with their cone. nullopt for point lights (fit_cube_view),
// lights that cast no shadow map (casts_shadow_map) and empty bounds.
std::optional<LightView> fit_light_view(const Light& light, const glm::mat4& world, const Bounds& bounds, glm::ivec2 map_size);

// A point light's six cube faces: 90° perspectives from the light along the +x, −x, +y, −y, +z,
// −z axes of `camera_view`'s space, in GL's cube-face order and orientation, so a shader looks
// the map up with the view-space vector from the light to the point.
struct CubeLightView {
    std::array<glm::mat4, 6> face_views{};  // world → face eye space
    glm::mat4 projection{1.0f};
    float near_plane = 0.0f, far_plane = 0.0f;
};

// The cube view of the point `light` at `world`, with its far plane just beyond `bounds` (the
// scene's) and its near plane as close as the scene's nearest point allows. nullopt for lights
// that are not shadow-casting point lights and for empty bounds.
std::optional<CubeLightView> fit_cube_view(const Light& light, const glm::mat4& world, const Bounds& bounds,
                                           const glm::mat4& camera_view);

}  // namespace eclat
