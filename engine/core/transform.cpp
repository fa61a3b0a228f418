#include "core/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstring>
#include <utility>

namespace eclat {

glm::mat4 local_matrix(const Transform& t) {
    if (t.matrix) return *t.matrix;
    // T · R · S written out: the rotation's columns scaled, the translation as the last column.
    // The same bits as multiplying the three matrices (every product it skips is by 0 or 1), at
    // a fraction of the cost, which the frame's transform pass pays per entity.
    const glm::mat3 r = glm::mat3_cast(t.rotation);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(r[0] * t.scale.x, 0.0f);
    m[1] = glm::vec4(r[1] * t.scale.y, 0.0f);
    m[2] = glm::vec4(r[2] * t.scale.z, 0.0f);
    m[3] = glm::vec4(t.translation, 1.0f);
    return m;
}

namespace {

void require_valid(const World& world, Entity e, const char* where) {
    if (!world.valid(e)) throw Error(std::string(where) + ": " + to_string(e) + " is stale or null");
}

// Takes e out of its parent's child list; leaves e's own children alone.
void unlink_from_parent(World& world, Entity e) {
    Hierarchy& h = world.get<Hierarchy>(e);
    if (!h.parent) return;
    Hierarchy& p = world.get<Hierarchy>(h.parent);
    if (h.prev_sibling) world.get<Hierarchy>(h.prev_sibling).next_sibling = h.next_sibling;
    else p.first_child = h.next_sibling;
    if (h.next_sibling) world.get<Hierarchy>(h.next_sibling).prev_sibling = h.prev_sibling;
    else p.last_child = h.prev_sibling;
    h.parent = h.prev_sibling = h.next_sibling = Entity::null();
}

Hierarchy& ensure_hierarchy(World& world, Entity e) {
    if (auto* h = world.try_get<Hierarchy>(e)) return *h;
    return world.emplace<Hierarchy>(e);
}

}  // namespace

void Hierarchy::on_remove(World& world, Entity self) {
    unlink_from_parent(world, self);
    Hierarchy& h = world.get<Hierarchy>(self);
    for (Entity c = h.first_child; c;) {
        Hierarchy& ch = world.get<Hierarchy>(c);
        const Entity next = ch.next_sibling;
        ch.parent = ch.prev_sibling = ch.next_sibling = Entity::null();
        c = next;
    }
    h.first_child = h.last_child = Entity::null();
}

void set_parent(World& world, Entity child, Entity parent) {
    require_valid(world, child, "set_parent (child)");
    if (parent) require_valid(world, parent, "set_parent (parent)");
    for (Entity a = parent; a; a = parent_of(world, a))
        if (a == child)
            throw Error("set_parent: making " + to_string(parent) + " the parent of " + to_string(child) +
                        " would create a cycle");
    if (parent_of(world, child) == parent) return;

    // Emplace both before taking references: emplacing may reallocate the Hierarchy array.
    ensure_hierarchy(world, child);
    if (parent) ensure_hierarchy(world, parent);
    world.touch<Hierarchy>();  // the links change: update_world_transforms walks the tree again
    unlink_from_parent(world, child);
    if (!parent) return;

    Hierarchy& c = world.get<Hierarchy>(child);
    Hierarchy& p = world.get<Hierarchy>(parent);
    c.parent = parent;
    c.prev_sibling = p.last_child;
    if (p.last_child) world.get<Hierarchy>(p.last_child).next_sibling = child;
    else p.first_child = child;
    p.last_child = child;
}

Entity parent_of(const World& world, Entity e) {
    require_valid(world, e, "parent_of");
    const auto* h = world.try_get<Hierarchy>(e);
    return h ? h->parent : Entity::null();
}

std::vector<Entity> children_of(const World& world, Entity e) {
    require_valid(world, e, "children_of");
    std::vector<Entity> children;
    if (const auto* h = world.try_get<Hierarchy>(e))
        for (Entity c = h->first_child; c; c = world.get<Hierarchy>(c).next_sibling) children.push_back(c);
    return children;
}

void destroy_subtree(World& world, Entity root) {
    require_valid(world, root, "destroy_subtree");
    std::vector<Entity> doomed{root};
    for (std::size_t i = 0; i < doomed.size(); ++i)  // breadth-first; doomed grows as we go
        for (Entity c : children_of(world, doomed[i])) doomed.push_back(c);
    for (Entity e : doomed) world.destroy(e);
}

namespace {

constexpr std::uint32_t kNoParent = 0xFFFFFFFFu;

// One transformed entity in propagation order (every parent before its children).
struct PropagationNode {
    std::uint32_t transform;  // position in World::packed<Transform>()
    std::uint32_t world;      // position in World::packed<WorldTransform>()
    std::uint32_t parent;     // index of the nearest transformed ancestor's node, kNoParent at a root
};

// update_world_transforms' state, one per World (World::context). The order is rebuilt when an
// entity gains or loses a Transform, WorldTransform or Hierarchy, or set_parent relinks (the
// pools' versions); otherwise each call only compares every local Transform with `seen`.
struct TransformPropagation {
    std::uint64_t transform_version = 0, world_version = 0, hierarchy_version = 0;
    std::vector<PropagationNode> nodes;
    std::vector<Transform> seen;        // the local transform each node's world matrix was made from
    std::vector<std::uint8_t> changed;  // this call recomputed the node's world matrix
};

bool same_bits(const Transform& a, const Transform& b) {
    // Bits, not ==: a NaN that stays NaN is no change, a -0 written over 0 is one (harmlessly).
    if (std::memcmp(&a.translation, &b.translation, sizeof a.translation) != 0 ||
        std::memcmp(&a.rotation, &b.rotation, sizeof a.rotation) != 0 || std::memcmp(&a.scale, &b.scale, sizeof a.scale) != 0)
        return false;
    if (a.matrix.has_value() != b.matrix.has_value()) return false;
    return !a.matrix || std::memcmp(&*a.matrix, &*b.matrix, sizeof(glm::mat4)) == 0;
}

// Walks down from the roots (transformed entities without a parent, and parentless pass-through
// hierarchy nodes), children in insertion order, recording each transformed entity once.
void rebuild_order(World& world, TransformPropagation& p) {
    // Every transformed entity gets its WorldTransform first, so the positions recorded below
    // stay valid (no emplace moves the pool afterwards).
    if (const auto* transformed = world.entities<Transform>()) {
        std::vector<Entity> missing;
        for (Entity e : *transformed)
            if (!world.has<WorldTransform>(e)) missing.push_back(e);
        for (Entity e : missing) world.emplace<WorldTransform>(e);
    }
    p.nodes.clear();
    const auto transforms = world.view<Transform>();
    const auto links = world.view<Hierarchy>();
    std::vector<std::pair<Entity, std::uint32_t>> pending;  // entity, its parent's node
    auto walk = [&](Entity root) {
        pending.emplace_back(root, kNoParent);
        while (!pending.empty()) {
            auto [e, parent_node] = pending.back();
            pending.pop_back();
            std::uint32_t node = parent_node;  // a pass-through node hands its parent's on
            if (transforms.contains(e)) {
                node = static_cast<std::uint32_t>(p.nodes.size());
                p.nodes.push_back({world.position<Transform>(e), world.position<WorldTransform>(e), parent_node});
            }
            if (!links.contains(e)) continue;
            // Pushed last child first, so children pop in insertion order (packed order, mostly).
            const std::size_t first = pending.size();
            for (Entity c = links.get<Hierarchy>(e).first_child; c; c = links.get<Hierarchy>(c).next_sibling)
                pending.emplace_back(c, node);
            std::reverse(pending.begin() + static_cast<std::ptrdiff_t>(first), pending.end());
        }
    };
    // Roots in packed order (the views walk back to front).
    if (const auto* transformed = world.entities<Transform>())
        for (Entity e : *transformed)
            if (!links.contains(e) || !links.get<Hierarchy>(e).parent) walk(e);
    if (const auto* linked = world.entities<Hierarchy>())
        for (Entity e : *linked)
            if (!links.get<Hierarchy>(e).parent && !transforms.contains(e)) walk(e);
    p.seen.resize(p.nodes.size());
    p.changed.assign(p.nodes.size(), 0);
    p.transform_version = world.version<Transform>();
    p.world_version = world.version<WorldTransform>();
    p.hierarchy_version = world.version<Hierarchy>();
}

}  // namespace

std::size_t update_world_transforms(World& world) {
    TransformPropagation& p = world.context<TransformPropagation>();
    const bool rebuilt = p.transform_version != world.version<Transform>() ||
                         p.world_version != world.version<WorldTransform>() || p.hierarchy_version != world.version<Hierarchy>();
    if (rebuilt) rebuild_order(world, p);
    if (p.nodes.empty()) return 0;

    const Transform* locals = world.packed<Transform>();
    WorldTransform* worlds = world.packed<WorldTransform>();
    static const glm::mat4 identity(1.0f);
    std::size_t recomputed = 0;
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
        const PropagationNode& n = p.nodes[i];
        const Transform& local = locals[n.transform];
        const bool parent_changed = n.parent != kNoParent && p.changed[n.parent];
        const bool dirty = rebuilt || parent_changed || !same_bits(local, p.seen[i]);
        p.changed[i] = dirty ? 1 : 0;
        if (!dirty) continue;
        p.seen[i] = local;
        const glm::mat4& parent_world = n.parent == kNoParent ? identity : worlds[p.nodes[n.parent].world].matrix;
        worlds[n.world].matrix = parent_world * local_matrix(local);
        ++recomputed;
    }
    return recomputed;
}

}  // namespace eclat
