#include "render/frame/draw_list.hpp"

#include <algorithm>
#include <cmath>

#include "core/transform.hpp"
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
    // Conservative: a box touching a plane within rounding stays in.
    bool outside(const CentreExtent& box) const {
        for (const glm::vec4& plane : planes) {
            const glm::vec3 n(plane);
            const float d = glm::dot(n, box.centre) + plane.w;
            const float r = glm::dot(glm::abs(n), box.extent);
            if (d + r < -1e-5f * (std::abs(d) + r + std::abs(plane.w))) return true;
        }
        return false;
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
    out.slots[s] = static_cast<std::uint32_t>(out.pair_keys.size());
    return static_cast<std::uint32_t>(out.pair_keys.size() - 1);
}

// Opaque candidates grouped by pair (counting sort, stable: world order inside a pair), pairs in
// `pair_order`; each pair's batchable entities become one instanced item when `instance`.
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
    out.pair_start.assign(pairs, 0);
    std::uint32_t at = 0;
    for (std::uint32_t p : out.pair_order) {
        out.pair_start[p] = at;
        at += out.pair_counts[p];
    }
    // Indices, not copies: a candidate is ~90 bytes, and this runs per visible entity.
    out.ordered.resize(out.opaque.size());
    for (std::uint32_t i = 0; i < out.opaque.size(); ++i) out.ordered[out.pair_start[out.opaque[i].pair]++] = i;

    std::size_t begin = 0;
    for (std::uint32_t p : out.pair_order) {
        const std::size_t end = begin + out.pair_counts[p];
        const std::size_t batchable = options.instance ? out.pair_batchable[p] : 0;
        if (batchable >= 2) {
            DrawItem batch = out.opaque[out.ordered[begin]].item;
            batch.first_instance = static_cast<std::uint32_t>(out.instances.size());
            batch.instance_count = static_cast<std::uint32_t>(batchable);
            bool first = true;
            for (std::size_t i = begin; i < end; ++i) {
                const DrawList::Candidate& c = out.opaque[out.ordered[i]];
                if (!c.batchable) continue;
                if (first) batch.entity = c.item.entity, batch.renderer = c.item.renderer, batch.model_view = c.item.model_view;
                first = false;
                out.instances.push_back(c.item.model_view);
            }
            out.items.push_back(batch);
        }
        for (std::size_t i = begin; i < end; ++i) {
            const DrawList::Candidate& c = out.opaque[out.ordered[i]];
            if (batchable < 2 || !c.batchable) out.items.push_back(c.item);
        }
        begin = end;
    }
}

}  // namespace

void build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count,
                     const DrawListOptions& options, DrawList& out) {
    out.items.clear();
    out.instances.clear();
    out.opaque.clear();
    out.blended.clear();
    out.pair_keys.clear();
    out.pair_counts.clear();
    out.pair_batchable.clear();
    std::fill(out.slots.begin(), out.slots.end(), 0u);
    out.considered = out.culled = 0;

    const bool grouped = options.sort || options.instance;
    const std::optional<Frustum> frustum = options.projection ? std::optional<Frustum>(*options.projection) : std::nullopt;
    // Views hold the pools once, so the per-entity checks are plain sparse-set lookups.
    const auto skins = scene.world.view<const Skin>();
    const auto morphs = scene.world.view<const MorphWeights>();
    const auto own_instances = scene.world.view<const Instances>();
    scene.world.view<MeshRenderer, WorldTransform>().each([&](Entity e, const MeshRenderer& r, const WorldTransform& world) {
        if (r.mesh >= mesh_count || r.material >= scene.materials.size()) return;
        const Material& material = scene.materials[r.material];
        const AlphaMode alpha = material.alpha_mode;
        if (!draws(filter, alpha)) return;
        ++out.considered;
        const glm::mat4 mv = view * world.matrix;
        const MeshData& m = scene.meshes[r.mesh];
        const bool deformed = skins.contains(e) || morphs.contains(e) || own_instances.contains(e);
        if (frustum) {
            CentreExtent box;
            if (deformed) {
                // The posed box (skin, morph weights, instance matrices) in world space, then to view.
                // A box with nothing in it (a skin whose joints own no vertex) is not culled: there
                // is nothing to prove outside.
                const Bounds b = entity_world_bounds(scene, e, r, world.matrix);
                box = b.empty ? CentreExtent{{}, glm::vec3(1e30f)} : transform_box(b.lo, b.hi, view);
            } else {
                box = transform_box(m.bounds_min, m.bounds_max, mv);
            }
            // phong.vert displaces along the view-space unit normal, so the reach is a view-space length.
            box.extent += glm::vec3(displacement_reach(material) + options.margin);
            if (frustum->outside(box)) {
                ++out.culled;
                return;
            }
        }
        float depth = (mv * glm::vec4(0.5f * (m.bounds_min + m.bounds_max), 1.0f)).z;
        DrawList::Candidate c{{e, &r, mv, depth, 0, 0}, 0, !deformed};
        if (alpha == AlphaMode::blend) {
            out.blended.push_back(c);
            return;
        }
        if (grouped) {
            c.pair = pair_index(out, (static_cast<std::uint64_t>(r.mesh) << 32) | r.material);
            ++out.pair_counts[c.pair];
            out.pair_batchable[c.pair] += c.batchable ? 1 : 0;
        }
        out.opaque.push_back(c);
    });
    if (grouped) {
        emit_grouped(scene, options, out);
    } else {
        for (const DrawList::Candidate& c : out.opaque) out.items.push_back(c.item);
    }
    std::stable_sort(out.blended.begin(), out.blended.end(),
                     [](const DrawList::Candidate& a, const DrawList::Candidate& b) { return a.item.depth < b.item.depth; });
    for (const DrawList::Candidate& c : out.blended) out.items.push_back(c.item);
}

std::vector<DrawItem> build_draw_list(const Scene& scene, DrawFilter filter, const glm::mat4& view, std::size_t mesh_count) {
    DrawList list;
    build_draw_list(scene, filter, view, mesh_count, {}, list);
    return std::move(list.items);
}

}  // namespace eclat
