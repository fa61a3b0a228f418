#include "render/frame/lights.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

#include "core/transform.hpp"

namespace eclat {

std::vector<SceneLight> collect_lights(const Scene& scene) {
    std::vector<std::tuple<std::uint32_t, const Light*, glm::mat4>> found;
    scene.world.view<Light, WorldTransform>().each(
        [&](Entity e, const Light& light, const WorldTransform& world) { found.emplace_back(e.index(), &light, world.matrix); });
    // Views iterate their smallest set back to front; people count lights in file order.
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    std::vector<SceneLight> lights;
    for (const auto& [index, light, matrix] : found) lights.push_back({light, matrix});
    return lights;
}

LightBlock pack_light(const Light& light, const glm::mat4& world, const glm::mat4& view) {
    LightBlock block{};  // params.z = -1: no shadow until the frame builder gives it a layer
    block.color = glm::vec4(light.color * light.intensity, light.inverse_square ? 1.0f : 0.0f);
    glm::vec3 dir = glm::normalize(glm::mat3(view) * (glm::mat3(world) * light.direction));
    if (light.type == LightType::directional) {
        block.position = glm::vec4(-dir, 0.0f);
    } else {
        block.position = glm::vec4(glm::vec3(view * world[3]), 1.0f);
        block.params.y = light.range;
    }
    if (light.type == LightType::spot) {
        // glTF's angular attenuation: clamp(cosθ·scale + offset, 0, 1)², linear in cosθ
        // from the outer cone (0) to the inner (1).
        float cos_outer = std::cos(light.outer_cone), cos_inner = std::cos(light.inner_cone);
        float scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
        block.spot = glm::vec4(dir, scale);
        block.params.x = -cos_outer * scale;
    }
    return block;
}

bool casts_shadow_map(const Light& light) { return light.cast_shadows; }

int shadow_caster(const std::vector<SceneLight>& lights, int usable, int n) {
    // "light:N" counts the lights that cast shadows (castShadows, any kind), in scene order: light:0 is the first such light wherever it sits among the others.
    const int count = std::min(usable, static_cast<int>(lights.size()));
    for (int i = 0; i < count; ++i)
        if (casts_shadow_map(*lights[static_cast<std::size_t>(i)].light) && n-- == 0) return i;
    return -1;
}

std::vector<int> shadow_casters(const std::vector<SceneLight>& lights, int usable) {
    std::vector<int> casters;
    const int count = std::min(usable, static_cast<int>(lights.size()));
    for (int i = 0; i < count; ++i)
        if (casts_shadow_map(*lights[static_cast<std::size_t>(i)].light)) casters.push_back(i);
    return casters;
}

}  // namespace eclat
