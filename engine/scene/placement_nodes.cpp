#include "scene/placement_nodes.hpp"

#include "core/transform.hpp"
#include "scene/components.hpp"
#include "scene/node_paths.hpp"

namespace eclat {

namespace {

bool from_file(const World& world, Entity e, const std::string& file) {
    const SourceRef* ref = world.try_get<SourceRef>(e);
    return ref && ref->file == file && !ref->pointer.empty();
}

// Entities the glTF instancer adds without a node of their own: the instance root and each
// mesh primitive after the first (gltf_instance.cpp).
bool pointerless(const World& world, Entity e) {
    const SourceRef* ref = world.try_get<SourceRef>(e);
    return ref && ref->pointer.empty();
}

}  // namespace

Entity override_root(const World& world, Entity placement) {
    for (Entity child : children_of(world, placement))
        if (pointerless(world, child)) return child;
    return placement;
}

std::optional<PlacedNode> placed_node(const World& world, Entity e, const std::string& doc_file) {
    if (!world.valid(e)) return std::nullopt;
    Entity placement;
    for (Entity at = e; at; at = parent_of(world, at)) {
        if (from_file(world, at, doc_file)) {
            placement = at;
            break;
        }
    }
    if (!placement) return std::nullopt;
    const Entity root = override_root(world, placement);
    Entity node = e;
    // A primitive's extra entity is its node's mesh: the node is what a person selects.
    if (node != placement && node != root && pointerless(world, node)) node = parent_of(world, node);
    if (node == placement || node == root) return PlacedNode{placement, placement, ""};
    return PlacedNode{placement, node, entity_path(world, node, root)};
}

}  // namespace eclat
