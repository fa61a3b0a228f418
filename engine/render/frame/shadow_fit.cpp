#include "render/frame/shadow_fit.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/frame/lights.hpp"

namespace eclat {

namespace {

// The nearest a perspective shadow frustum's near plane may come, as a fraction of its far
// plane: depth32f keeps enough precision there for lit surfaces to stay lit.
constexpr float kMinNearFraction = 1e-3f;

}  // namespace

std::optional<LightView> fit_light_view(const Light& light, const glm::mat4& world, const Bounds& bounds, glm::ivec2 map_size) {
    if (!casts_shadow_map(light) || light.type == LightType::point || bounds.empty) return std::nullopt;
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
        float near_plane = std::max(distance - radius, far_plane * kMinNearFraction);
        float fov = std::min(2.0f * light.outer_cone, glm::radians(170.0f));
        v.view = glm::lookAt(eye, eye + dir, up);
        v.projection = glm::perspective(fov, 1.0f, near_plane, far_plane);
        v.texel_world = 2.0f * std::tan(0.5f * fov) / edge;
        v.perspective = true;
    }
    return v;
}

std::optional<CubeLightView> fit_cube_view(const Light& light, const glm::mat4& world, const Bounds& bounds,
                                           const glm::mat4& camera_view) {
    if (!casts_shadow_map(light) || light.type != LightType::point || bounds.empty) return std::nullopt;
    const glm::vec3 eye = glm::vec3(world[3]);
    const float radius = std::max(bounds.radius(), 1e-3f);
    const float distance = glm::length(bounds.centre() - eye);
    CubeLightView v;
    v.far_plane = distance + radius;
    v.near_plane = std::max(distance - radius, v.far_plane * kMinNearFraction);
    v.projection = glm::perspective(glm::radians(90.0f), 1.0f, v.near_plane, v.far_plane);
    // GL picks a cube face by the lookup vector's largest component and reads it with these
    // orientations (the OpenGL spec's cube-map table): +x, −x, +y, −y, +z, −z.
    static const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    const glm::vec3 eye_view = glm::vec3(camera_view * glm::vec4(eye, 1.0f));
    for (int f = 0; f < 6; ++f)
        v.face_views[static_cast<std::size_t>(f)] = glm::lookAt(glm::vec3(0.0f), forward[f], up[f]) *
                                                    glm::translate(glm::mat4(1.0f), -eye_view) * camera_view;
    return v;
}

}  // namespace eclat
