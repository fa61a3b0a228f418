#include "render/frame/shadow_fit.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/frame/lights.hpp"

namespace eclat {

std::optional<LightView> fit_light_view(const Light& light, const glm::mat4& world, const Bounds& bounds, glm::ivec2 map_size) {
    if (!casts_shadow_map(light) || bounds.empty) return std::nullopt;
    glm::vec3 centre = bounds.centre();
    float radius = std::max(bounds.radius(), 1e-3f);
    glm::vec3 dir = glm::normalize(glm::mat3(world) * light.direction);
    glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    LightView v;
    float edge = static_cast<float>(std::max(map_size.x, map_size.y));
    if (light.type == LightType::directional) {
        // An orthographic box around the scene's bounding sphere, seen from outside it.
        glm::vec3 eye = centre - dir * (2.0f * radius);
        v.view = glm::lookAt(eye, centre, up);
        v.projection = glm::ortho(-radius, radius, -radius, radius, 0.5f * radius, 3.5f * radius);
        v.texel_world = 2.0f * radius / edge;
    } else {
        glm::vec3 eye = glm::vec3(world[3]);
        float distance = glm::length(centre - eye);
        float far_plane = distance + radius;
        float near_plane = std::max(distance - radius, far_plane * 1e-3f);
        float fov = std::min(2.0f * light.outer_cone, glm::radians(170.0f));
        v.view = glm::lookAt(eye, eye + dir, up);
        v.projection = glm::perspective(fov, 1.0f, near_plane, far_plane);
        v.texel_world = 2.0f * std::tan(0.5f * fov) * std::max(distance, near_plane) / edge;
    }
    return v;
}

}  // namespace eclat
