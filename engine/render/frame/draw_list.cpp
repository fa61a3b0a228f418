#include "render/frame/draw_list.hpp"

#include <algorithm>

#include "core/transform.hpp"

namespace eclat {

bool draws(DrawFilter filter, AlphaMode alpha) {
    switch (filter) {
        case DrawFilter::all: return true;
        case DrawFilter::opaque: return alpha == AlphaMode::opaque;
        case DrawFilter::masked: return alpha == AlphaMode::mask;
        case DrawFilter::blended: return alpha == AlphaMode::blend;
        // Blended materials cast no shadow: a shadow map stores one depth, not a coverage.
        case DrawFilter::opaque_and_masked:
        case DrawFilter::shadow_casters: return alpha != AlphaMode::blend;
    }
    return true;
}

std::vector<DrawItem> build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count) {
    std::vector<DrawItem> opaque, blended;
    scene.world.view<MeshRenderer, WorldTransform>().each([&](Entity e, const MeshRenderer& r, const WorldTransform& world) {
        if (r.mesh >= mesh_count || r.material >= scene.materials.size()) return;
        const AlphaMode alpha = scene.materials[r.material].alpha_mode;
        if (!draws(filter, alpha)) return;
        glm::mat4 mv = view * world.matrix;
        const MeshData& m = scene.meshes[r.mesh];
        float depth = (mv * glm::vec4(0.5f * (m.bounds_min + m.bounds_max), 1.0f)).z;
        (alpha == AlphaMode::blend ? blended : opaque).push_back({e, &r, mv, depth});
    });
    std::stable_sort(blended.begin(), blended.end(), [](const DrawItem& a, const DrawItem& b) { return a.depth < b.depth; });
    opaque.insert(opaque.end(), blended.begin(), blended.end());
    return opaque;
}

}  // namespace eclat
