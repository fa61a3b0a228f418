#include "scene/bounds.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/transform.hpp"
#include "scene/animation.hpp"

namespace eclat {

float Bounds::radius() const { return empty ? 0.0f : 0.5f * glm::length(hi - lo); }

namespace {

void add_corners(Bounds& b, const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& matrix) {
    for (int c = 0; c < 8; ++c) {
        glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
        glm::vec3 p = glm::vec3(matrix * glm::vec4(corner, 1.0f));
        b.lo = b.empty ? p : glm::min(b.lo, p);
        b.hi = b.empty ? p : glm::max(b.hi, p);
        b.empty = false;
    }
}

// Adds e's boxes to `b` (so world_bounds() takes the union without a Bounds per entity).
void add_entity(Bounds& b, const Scene& scene, Entity e, const MeshRenderer& r, const glm::mat4& world) {
    if (r.mesh >= scene.meshes.size()) return;
    const MeshData& m = scene.meshes[r.mesh];
    // The pose drawn: morph targets move a vertex by at most Σ |weight| × the target's largest
    // delta per axis; a skinned vertex lies in the box of its joints' boxes moved by their
    // joint matrices (it is a convex combination of those points).
    glm::vec3 grow(0.0f);
    if (const MorphWeights* morph = scene.world.try_get<MorphWeights>(e))
        for (std::size_t k = 0; k < morph->weights.size() && k < morph->extent.size(); ++k)
            grow += std::abs(morph->weights[k]) * morph->extent[k];
    const Skin* skin = scene.world.try_get<Skin>(e);
    auto add_box = [&](const glm::mat4& matrix) {
        if (!skin) {
            add_corners(b, m.bounds_min - grow, m.bounds_max + grow, matrix);
            return;
        }
        for (std::size_t j = 0; j < skin->joint_matrices.size(); ++j)
            if (skin->joint_lo[j].x <= skin->joint_hi[j].x)
                add_corners(b, skin->joint_lo[j] - grow, skin->joint_hi[j] + grow, matrix * skin->joint_matrices[j]);
    };
    if (const Instances* inst = scene.world.try_get<Instances>(e)) {
        for (const glm::mat4& i : inst->matrices) add_box(world * i);
    } else {
        add_box(world);
    }
}

}  // namespace

Bounds entity_world_bounds(const Scene& scene, Entity e, const MeshRenderer& r, const glm::mat4& world) {
    Bounds b;
    add_entity(b, scene, e, r, world);
    return b;
}

CentreExtent transform_box(const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& matrix) {
    const glm::vec3 c = 0.5f * (lo + hi), e = 0.5f * (hi - lo);
    CentreExtent out;
    out.centre = glm::vec3(matrix * glm::vec4(c, 1.0f));
    for (int col = 0; col < 3; ++col) out.extent += glm::abs(glm::vec3(matrix[col])) * e[col];
    return out;
}

Bounds world_bounds(const Scene& scene) {
    Bounds b;
    scene.world.view<MeshRenderer, WorldTransform>().each(
        [&](Entity e, const MeshRenderer& r, const WorldTransform& w) { add_entity(b, scene, e, r, w.matrix); });
    return b;
}

}  // namespace eclat
