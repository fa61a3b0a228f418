#pragma once
// Spatial components and the system that turns local transforms into world matrices.
//
// The hierarchy is an intrusive doubly linked list of children stored in a Hierarchy component,
// so re-parenting is O(1) and no per-entity vector is allocated. Edit it only through set_parent
// (or remove/destroy); writing the links by hand can break the lists.
//
// Destroying a parent (World::destroy or remove<Hierarchy>) orphans its children: they stay
// alive as roots, keeping their local Transform (so their world matrix becomes that local one at
// the next update). That keeps World::destroy a local, unsurprising operation; use
// destroy_subtree to take the descendants with it.
#include "core/ecs.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <vector>

namespace eclat {

struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // (w, x, y, z): identity
    glm::vec3 scale{1.0f};
    // A local matrix given directly (glTF node "matrix"); when set it overrides T, R and S.
    std::optional<glm::mat4> matrix;
};

// T * R * S, or the override matrix.
glm::mat4 local_matrix(const Transform& t);

// Written by update_world_transforms for every entity that has a Transform. It is not removed
// when the Transform is, so it can go stale on an entity that lost its Transform.
struct WorldTransform {
    glm::mat4 matrix{1.0f};
};

struct Hierarchy {
    Entity parent;
    Entity first_child;
    Entity last_child;  // so appending a child is O(1) and children keep insertion order
    Entity next_sibling;
    Entity prev_sibling;

    // Hook run by World before this component leaves `self`: unlinks self from its parent and
    // orphans its children, so no link ever names a dead entity.
    static void on_remove(World& world, Entity self);
};

// Makes `child` the last child of `parent`; a null parent detaches it (makes it a root).
// Throws eclat::Error for stale handles and for a parent that is child itself or one of its
// descendants (a cycle). Re-parenting to the current parent changes nothing.
void set_parent(World& world, Entity child, Entity parent);

// Null for a root. Throws eclat::Error for a stale handle.
Entity parent_of(const World& world, Entity e);

// In insertion order. Throws eclat::Error for a stale handle.
std::vector<Entity> children_of(const World& world, Entity e);

// Destroys root and all its descendants.
void destroy_subtree(World& world, Entity root);

// WorldTransform = parent's world matrix * local_matrix, parents before children, walking down
// from the roots (so creation order and re-parenting don't matter). A hierarchy node without a
// Transform counts as identity: its children get its parent's world matrix.
//
// Incremental: only entities whose local Transform changed since the last call, or whose
// ancestor's did, get a new world matrix; a settled scene recomputes nothing. A change is found
// by comparing each Transform with the one last propagated (bit for bit), so whoever writes a
// Transform (animation, the editor, a script, a test) needs to mark nothing. Adding or removing
// a Transform, WorldTransform or Hierarchy, and set_parent, re-walk the hierarchy and recompute
// everything once. The result is always the same bits as a full recomputation. Returns how many
// world matrices it recomputed.
std::size_t update_world_transforms(World& world);

}  // namespace eclat
