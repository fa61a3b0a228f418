#pragma once
// Which meshes a pass draws and in what order.
#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>

#include "assets/material.hpp"
#include "core/ecs.hpp"
#include "graph/pass_graph.hpp"
#include "scene/scene.hpp"

namespace eclat {

struct DrawItem {
    Entity entity;
    const MeshRenderer* renderer = nullptr;
    glm::mat4 model_view{1.0f};
    float depth = 0.0f;  // view-space z of the mesh's bounds centre (negative in front of the eye)
};

// Whether a pass with `filter` draws a material with `alpha`.
bool draws(DrawFilter filter, AlphaMode alpha);

// The MeshRenderers a pass with `filter` draws, seen through `view`: opaque and masked meshes
// first, in world order; blended ones after them, farthest first (stable among equal depths).
// Entities whose mesh index is not below `mesh_count` (not uploaded) or whose material does not
// exist are left out.
std::vector<DrawItem> build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count);

}  // namespace eclat
