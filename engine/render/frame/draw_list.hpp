#pragma once
// Which meshes a pass draws and in what order: filtered by alpha mode, culled against the view's
// frustum, opaque draws sorted by state and repeated (mesh, material) pairs merged into one
// instanced draw.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "assets/material.hpp"
#include "core/ecs.hpp"
#include "graph/pass_graph.hpp"
#include "scene/scene.hpp"

namespace eclat {

struct DrawItem {
    Entity entity;  // an automatic instanced draw's first entity
    const MeshRenderer* renderer = nullptr;
    glm::mat4 model_view{1.0f};
    float depth = 0.0f;  // view-space z of the mesh's bounds centre (negative in front of the eye)
    // Automatic instancing: instance_count > 0 draws that many entities of one (mesh, material)
    // pair in one call, their model-view matrices at DrawList::instances[first_instance...]
    // (model_view is then the first one's). 0: one entity, drawn with model_view.
    std::uint32_t first_instance = 0;
    std::uint32_t instance_count = 0;
};

struct DrawListOptions {
    // Leaves out entities whose box (in the pose drawn) lies wholly outside this projection's
    // frustum, seen through the view; null = no culling.
    const glm::mat4* projection = nullptr;
    // View-space margin added to every box before the test: for draws that reach past the mesh
    // (the debug pass's TBN lines).
    float margin = 0.0f;
    // Opaque and masked draws of one (mesh, material) pair whose only difference is the transform
    // (no skin, morph weights or EXT_mesh_gpu_instancing matrices of their own) become one
    // instanced draw. Blended draws never do: they keep their back-to-front order.
    bool instance = false;
    // Opaque and masked draws ordered by (material feature set, material, mesh), so consecutive
    // draws share program, textures and vertex array; off: world order.
    bool sort = false;
};

struct DrawList {
    std::vector<DrawItem> items;
    std::vector<glm::mat4> instances;  // model-view matrices of the automatic instanced draws
    std::size_t considered = 0;        // entities the filter passed, before culling
    std::size_t culled = 0;            // of those, left out by the frustum test

    // Scratch kept between builds so a frame allocates nothing once the sizes settle. Per
    // visible opaque entity a small record and, beside it, its model-view matrix: the emit pass
    // streams both once instead of gathering ~100-byte candidates in pair order.
    struct Candidate {
        Entity entity;
        const MeshRenderer* renderer = nullptr;
        float depth = 0.0f;
        std::uint32_t pair = 0;  // index into pair_keys
        bool batchable = false;
    };
    std::vector<Candidate> opaque;
    std::vector<glm::mat4> opaque_model_view;  // beside opaque
    std::vector<DrawItem> blended;
    std::vector<std::uint64_t> pair_keys;  // (mesh << 32) | material, first seen first
    std::vector<std::uint32_t> pair_counts, pair_batchable, pair_order, pair_item, pair_instance, pair_batch;
    std::vector<float> pair_depth;     // the pair's first candidate's depth (its batch's depth)
    std::vector<std::uint32_t> slots;  // open-addressing table: pair index + 1, 0 = empty
    struct MaterialInfo {
        bool drawn = false;  // by this pass's filter
        bool blended = false;
        float reach = 0.0f;  // view-space growth of its boxes: displacement and the margin
    };
    std::vector<MaterialInfo> materials;
};

// Whether a pass with `filter` draws a material with `alpha`.
bool draws(DrawFilter filter, AlphaMode alpha);

// A material's program-relevant features (maps used, alpha mode, double-sidedness, displacement)
// as a number: draws sorted by it run each shader variant's draws together.
std::uint32_t material_feature_key(const Material& material);

// The MeshRenderers a pass with `filter` draws, seen through `view`, into `out` (its vectors are
// reused): opaque and masked meshes first (world order, or sorted and instanced as `options`
// say), blended ones after them, farthest first (stable among equal depths). Entities whose mesh
// index is not below `mesh_count` (not uploaded) or whose material does not exist are left out.
void build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count,
                     const DrawListOptions& options, DrawList& out);

// Every entity, no culling, sorting or instancing: opaque and masked in world order, blended
// farthest first.
std::vector<DrawItem> build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count);

}  // namespace eclat
