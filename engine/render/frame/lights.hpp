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
// range and, for spots, glTF's cone scale and offset. params.z (shadowed) is left 0.
LightBlock pack_light(const Light& light, const glm::mat4& world, const glm::mat4& view);

// Whether `light` can be drawn into a shadow map: it asks to, and it is not a point light
// (those would need cube maps).
bool casts_shadow_map(const Light& light);

// Index into `lights` of the light "view": "light:N" renders: the Nth light that casts a shadow
// map, counted in scene order among the first `usable` lights; -1 when there are not that many.
int shadow_caster(const std::vector<SceneLight>& lights, int usable, int n);

}  // namespace eclat
