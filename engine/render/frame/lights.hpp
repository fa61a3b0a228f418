#pragma once
// The frame's lights: collected in scene order and packed into the FrameBlock's LightBlocks.
#include <vector>

#include <glm/mat4x4.hpp>

#include "render/frame/shader_interface.hpp"
#include "scene/scene.hpp"

namespace eclat {

struct SceneLight {
    const Light* light = nullptr;
    glm::mat4 world{1.0f};
};

// Every Light with a WorldTransform in scene order (entity creation order), as `light:N` and
// people count them.
std::vector<SceneLight> collect_lights(const Scene& scene);

// `light` seen from the camera `view`: position or direction in view space, colour × intensity,
// range and, for spots, glTF's cone scale and offset. params.z (the shadow layer) is left -1.
LightBlock pack_light(const Light& light, const glm::mat4& world, const glm::mat4& view);

// Whether `light` is drawn into a shadow map: it asks to (sun and spot lights into a layer of the
// 2D map array, point lights into a cube of the cube-map array).
bool casts_shadow_map(const Light& light);

// Index into `lights` of the light "view": "light:N" renders: the Nth light that casts a shadow
// map, counted in scene order among the first `usable` lights; -1 when there are not that many.
int shadow_caster(const std::vector<SceneLight>& lights, int usable, int n);

// Indices into `lights` of every light that casts a shadow map, in scene order, among the first
// `usable` lights: what "view": "lights" renders (the frame builder keeps kMaxShadowedLights).
std::vector<int> shadow_casters(const std::vector<SceneLight>& lights, int usable);

}  // namespace eclat
