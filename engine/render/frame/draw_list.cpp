#include "render/frame/draw_list.hpp"

#include <algorithm>
#include <cmath>

#include "core/transform.hpp"
#include "render/frame/box_math.hpp"
#include "scene/animation.hpp"
#include "scene/bounds.hpp"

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

std::uint32_t material_feature_key(const Material& material) {
    std::uint32_t key = 0;
    for (int k = 0; k < kMapCount; ++k)
        if (material.uses(static_cast<MapKind>(k))) key |= 1u << k;
    key |= static_cast<std::uint32_t>(material.alpha_mode) << kMapCount;
    key |= static_cast<std::uint32_t>(material.displacement) << (kMapCount + 2);
    key |= (material.double_sided ? 1u : 0u) << (kMapCount + 4);
    return key;
}

namespace {

// The six planes of `projection`'s clip volume in view space (Gribb and Hartmann): a point p is
// inside where dot(plane.xyz, p) + plane.w >= 0 for all six.
struct Frustum {
    glm::vec4 planes[6];
    explicit Frustum(const glm::mat4& p) {
        auto row = [&](int i) { return glm::vec4(p[0][i], p[1][i], p[2][i], p[3][i]); };
        for (int axis = 0; axis < 3; ++axis) {
            planes[2 * axis] = row(3) + row(axis);
            planes[2 * axis + 1] = row(3) - row(axis);
        }
    }
};

// How far a height map moves a vertex along its view-space unit normal: |(h - offset) × scale| for h in
// [0, 1]. Counted for any material with a height map, whatever the frame's displacement mode.
float displacement_reach(const Material& material) {
    if (!material.uses(MapKind::height)) return 0.0f;
    return std::abs(material.height_scale) * std::max(std::abs(material.height_offset), std::abs(1.0f - material.height_offset));
}

// Index of the (mesh, material) pair, added when new; `slots` is an open-addressing table
// sized a power of two at least twice the pairs.
std::uint32_t pair_index(DrawList& out, std::uint64_t key) {
    if (out.slots.size() < 2 * (out.pair_keys.size() + 1)) {
        std::size_t size = std::max<std::size_t>(64, out.slots.size() * 2);
        while (size < 2 * (out.pair_keys.size() + 1)) size *= 2;
        out.slots.assign(size, 0);
        for (std::uint32_t i = 0; i < out.pair_keys.size(); ++i) {
            std::size_t s = (out.pair_keys[i] * 0x9E3779B97F4A7C15ull) >> 32 & (size - 1);
            while (out.slots[s]) s = (s + 1) & (size - 1);
            out.slots[s] = i + 1;
        }
    }
    const std::size_t mask = out.slots.size() - 1;
    std::size_t s = (key * 0x9E3779B97F4A7C15ull) >> 32 & mask;
    while (std::uint32_t slot = out.slots[s]) {
        if (out.pair_keys[slot - 1] == key) return slot - 1;
        s = (s + 1) & mask;
    }
    out.pair_keys.push_back(key);
    out.pair_counts.push_back(0);
    out.pair_batchable.push_back(0);
    out.pair_depth.push_back(0.0f);
    out.slots[s] = static_cast<std::uint32_t>(out.pair_keys.size());
    return static_cast<std::uint32_t>(out.pair_keys.size() - 1);
}

// The opaque items, grouped by pair (pairs in `pair_order`, world order inside a pair); each
// pair's batchable entities become one instanced item when `instance`. Every item's and every
// instance's slot is known from the counts, so one pass in world order writes them all.
void emit_grouped(const Scene& scene, const DrawListOptions& options, DrawList& out) {
    const std::size_t pairs = out.pair_keys.size();
    out.pair_order.resize(pairs);
    for (std::uint32_t i = 0; i < pairs; ++i) out.pair_order[i] = i;
    if (options.sort) {
        auto key = [&](std::uint32_t p) {
            const auto material = static_cast<std::uint32_t>(out.pair_keys[p] & 0xFFFFFFFFu);
            const auto mesh = static_cast<std::uint32_t>(out.pair_keys[p] >> 32);
            return std::make_tuple(material_feature_key(scene.materials[material]), material, mesh);
        };
        std::sort(out.pair_order.begin(), out.pair_order.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    }
    auto batched = [&](std::uint32_t p) { return options.instance && out.pair_batchable[p] >= 2; };
    out.pair_item.resize(pairs);
    out.pair_instance.resize(pairs);
    out.pair_batch.resize(pairs);
    std::uint32_t items = 0, instances = 0;
    for (std::uint32_t p : out.pair_order) {
        out.pair_item[p] = items;
        out.pair_instance[p] = instances;
        if (batched(p)) {
            items += 1 + out.pair_counts[p] - out.pair_batchable[p];
            instances += out.pair_batchable[p];
        } else {
            items += out.pair_counts[p];
        }
    }
    out.items.resize(items);
    out.instances.resize(instances);
    for (std::uint32_t p : out.pair_order) {
        if (!batched(p)) continue;
        out.pair_batch[p] = out.pair_item[p]++;
        DrawItem& batch = out.items[out.pair_batch[p]];
        batch.depth = out.pair_depth[p];
        batch.first_instance = out.pair_instance[p];
        batch.instance_count = out.pair_batchable[p];
    }
    // pair_item / pair_instance are now each pair's write cursors.
    for (std::size_t i = 0; i < out.opaque.size(); ++i) {
        const DrawList::Candidate& c = out.opaque[i];
        const glm::mat4& mv = out.opaque_model_view[i];
        const std::uint32_t p = c.pair;
        if (c.batchable && batched(p)) {
            std::uint32_t& at = out.pair_instance[p];
            DrawItem& batch = out.items[out.pair_batch[p]];
            if (at == batch.first_instance) batch.entity = c.entity, batch.renderer = c.renderer, batch.model_view = mv;
            out.instances[at++] = mv;
        } else {
            out.items[out.pair_item[p]++] = DrawItem{c.entity, c.renderer, mv, c.depth, 0, 0};
        }
    }
}

}  // namespace

void build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count,
                     const DrawListOptions& options, DrawList& out) {
    out.opaque.clear();
    out.opaque_model_view.clear();
    out.blended.clear();
    out.pair_keys.clear();
    out.pair_counts.clear();
    out.pair_batchable.clear();
    out.pair_depth.clear();
    std::fill(out.slots.begin(), out.slots.end(), 0u);
    out.considered = out.culled = 0;

    // What the loop asks of each material, once per material instead of once per entity.
    out.materials.resize(scene.materials.size());
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        out.materials[i] = {draws(filter, m.alpha_mode), m.alpha_mode == AlphaMode::blend,
                            displacement_reach(m) + options.margin};
    }

    const bool grouped = options.sort || options.instance;
    const bool cull = options.projection != nullptr;
    const box_math::FrustumPlanes frustum(Frustum(cull ? *options.projection : glm::mat4(1.0f)).planes);
    // Views hold the pools once, so the per-entity checks are plain sparse-set lookups.
    const auto skins = scene.world.view<const Skin>();
    const auto morphs = scene.world.view<const MorphWeights>();
    const auto own_instances = scene.world.view<const Instances>();
    const bool any_deformed = skins.size_hint() + morphs.size_hint() + own_instances.size_hint() > 0;
    std::uint64_t last_key = ~0ull;
    std::uint32_t last_pair = 0;
    scene.world.view<MeshRenderer, WorldTransform>().each([&](Entity e, const MeshRenderer& r, const WorldTransform& world) {
        if (r.mesh >= mesh_count || r.material >= scene.materials.size()) return;
        const DrawList::MaterialInfo& material = out.materials[r.material];
        if (!material.drawn) return;
        ++out.considered;
        const glm::mat4 mv = box_math::multiply(view, world.matrix);
        const MeshData& m = scene.meshes[r.mesh];
        const bool deformed = any_deformed && (skins.contains(e) || morphs.contains(e) || own_instances.contains(e));
        // The mesh's box in view space: its centre's z is the depth; undeformed, it is the box culled.
        const glm::vec3 half = 0.5f * (m.bounds_max - m.bounds_min);
        const box_math::Box4 mesh_box = box_math::transform_box4(mv, 0.5f * (m.bounds_min + m.bounds_max), half, material.reach);
        const float depth = mesh_box.depth();
        if (cull) {
            bool outside;
            if (deformed) {
                // The posed box (skin, morph weights, instance matrices) in world space, then to view.
                // A box with nothing in it (a skin whose joints own no vertex) is not culled: there
                // is nothing to prove outside.
                const Bounds b = entity_world_bounds(scene, e, r, world.matrix);
                CentreExtent box = b.empty ? CentreExtent{{}, glm::vec3(1e30f)} : transform_box(b.lo, b.hi, view);
                // phong.vert displaces along the view-space unit normal, so the reach is a view-space length.
                box.extent += glm::vec3(material.reach);
                outside = frustum.outside(box_math::to_box4(box.centre, box.extent));
            } else {
                outside = frustum.outside(mesh_box);
            }
            if (outside) {
                ++out.culled;
                return;
            }
        }
        if (material.blended) {
            out.blended.push_back(DrawItem{e, &r, mv, depth, 0, 0});
            return;
        }
        std::uint32_t pair = 0;
        if (grouped) {
            const std::uint64_t key = (static_cast<std::uint64_t>(r.mesh) << 32) | r.material;
            if (key != last_key) last_key = key, last_pair = pair_index(out, key);
            pair = last_pair;
            if (out.pair_counts[pair]++ == 0) out.pair_depth[pair] = depth;
            out.pair_batchable[pair] += deformed ? 0 : 1;
        }
        // Field by field into the vector: a candidate built on the stack and copied stalls on
        // store-to-load forwarding, per entity.
        DrawList::Candidate& c = out.opaque.emplace_back();
        c.entity = e;
        c.renderer = &r;
        c.depth = depth;
        c.pair = pair;
        c.batchable = !deformed;
        out.opaque_model_view.push_back(mv);
    });
    if (grouped) {
        emit_grouped(scene, options, out);
    } else {
        out.items.resize(out.opaque.size());
        for (std::size_t i = 0; i < out.opaque.size(); ++i) {
            const DrawList::Candidate& c = out.opaque[i];
            out.items[i] = DrawItem{c.entity, c.renderer, out.opaque_model_view[i], c.depth, 0, 0};
        }
    }
    std::stable_sort(out.blended.begin(), out.blended.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.depth < b.depth; });
    out.items.insert(out.items.end(), out.blended.begin(), out.blended.end());
}

std::vector<DrawItem> build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count) {
    DrawList list;
    build_draw_list(scene, filter, view, mesh_count, {}, list);
    return std::move(list.items);
}

}  // namespace eclat
