#include "core/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <utility>

namespace eclat {

glm::mat4 local_matrix(const Transform& t) {
    if (t.matrix) return *t.matrix;
    const glm::mat4 translate = glm::translate(glm::mat4(1.0f), t.translation);
    const glm::mat4 scale = glm::scale(glm::mat4(1.0f), t.scale);
    return translate * glm::mat4_cast(t.rotation) * scale;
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
    // Roots: transformed entities without a parent, and parentless pass-through hierarchy nodes.
    std::vector<std::pair<Entity, glm::mat4>> pending;  // entity, its parent's world matrix
    for (Entity e : world.view<Transform>())
        if (!parent_of(world, e)) pending.emplace_back(e, glm::mat4(1.0f));
    for (Entity e : world.view<Hierarchy>())
        if (!world.get<Hierarchy>(e).parent && !world.has<Transform>(e)) pending.emplace_back(e, glm::mat4(1.0f));

    while (!pending.empty()) {
        auto [e, parent_world] = pending.back();
        pending.pop_back();
        glm::mat4 world_matrix = parent_world;
        if (const auto* t = world.try_get<Transform>(e)) {
            world_matrix = parent_world * local_matrix(*t);
            world.emplace_or_replace<WorldTransform>(e, world_matrix);
        }
        if (const auto* h = world.try_get<Hierarchy>(e))
            for (Entity c = h->first_child; c; c = world.get<Hierarchy>(c).next_sibling) pending.emplace_back(c, world_matrix);
    }
}

}  // namespace eclat
