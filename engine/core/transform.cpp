#include "core/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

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

void update_world_transforms(World& world) {
    // Every transformed entity gets its WorldTransform first, so the references taken below
    // stay valid (no emplace reallocates the pool while the walk holds them).
    for (Entity e : world.view<Transform>())
        if (!world.has<WorldTransform>(e)) world.emplace<WorldTransform>(e);
    const auto transforms = world.view<Transform>();
    const auto worlds = world.view<WorldTransform>();
    const auto links = world.view<Hierarchy>();

    // Depth first from the roots: transformed entities without a parent, and parentless
    // pass-through hierarchy nodes. Each pending entry points at its parent's world matrix.
    static const glm::mat4 identity(1.0f);
    std::vector<std::pair<Entity, const glm::mat4*>> pending;
    pending.reserve(64);
    auto walk = [&](Entity root) {
        pending.emplace_back(root, &identity);
        while (!pending.empty()) {
            auto [e, parent_world] = pending.back();
            pending.pop_back();
            const glm::mat4* world_matrix = parent_world;
            if (transforms.contains(e)) {
                glm::mat4& out = worlds.get<WorldTransform>(e).matrix;
                out = *parent_world * local_matrix(transforms.get<Transform>(e));
                world_matrix = &out;
            }
            if (links.contains(e))
                for (Entity c = links.get<Hierarchy>(e).first_child; c; c = links.get<Hierarchy>(c).next_sibling)
                    pending.emplace_back(c, world_matrix);
        }
    };
    for (Entity e : transforms)
        if (!links.contains(e) || !links.get<Hierarchy>(e).parent) walk(e);
    for (Entity e : links)
        if (!links.get<Hierarchy>(e).parent && !transforms.contains(e)) walk(e);
}

}  // namespace eclat
