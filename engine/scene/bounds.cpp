#include "scene/bounds.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "core/transform.hpp"

namespace eclat {

float Bounds::radius() const { return empty ? 0.0f : 0.5f * glm::length(hi - lo); }

Bounds world_bounds(const Scene& scene) {
    Bounds b;
    auto add_box = [&](const MeshData& m, const glm::mat4& matrix) {
        for (int c = 0; c < 8; ++c) {
            glm::vec3 corner((c & 1) ? m.bounds_max.x : m.bounds_min.x, (c & 2) ? m.bounds_max.y : m.bounds_min.y,
                             (c & 4) ? m.bounds_max.z : m.bounds_min.z);
            glm::vec3 p = glm::vec3(matrix * glm::vec4(corner, 1.0f));
            b.lo = b.empty ? p : glm::min(b.lo, p);
            b.hi = b.empty ? p : glm::max(b.hi, p);
            b.empty = false;
        }
    };
    scene.world.view<MeshRenderer, WorldTransform>().each([&](Entity e, const MeshRenderer& r, const WorldTransform& w) {
        if (r.mesh >= scene.meshes.size()) return;
        const MeshData& m = scene.meshes[r.mesh];
        if (const Instances* inst = scene.world.try_get<Instances>(e)) {
            for (const glm::mat4& i : inst->matrices) add_box(m, w.matrix * i);
        } else {
            add_box(m, w.matrix);
        }
    });
    return b;
}

}  // namespace eclat
