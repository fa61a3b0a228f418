#pragma once
// World-space bounds of what a scene draws: the automatic camera frames them, shadow maps
// fit their light's view to them.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace eclat {

struct Bounds {
    glm::vec3 lo{0.0f}, hi{0.0f};
    bool empty = true;

    glm::vec3 centre() const { return 0.5f * (lo + hi); }
    float radius() const;  // of the bounding sphere around the box
};

// One entity's box in world space, in the pose drawn: its mesh's local box through `world` (and
// each instance matrix), grown by its morph weights, through its joint matrices when skinned.
// Empty when the mesh does not exist or a skin has no joint with vertices.
Bounds entity_world_bounds(const Scene& scene, Entity e, const MeshRenderer& r, const glm::mat4& world);

// The axis-aligned box around `lo`..`hi` moved by the affine `matrix` (Arvo's method: the
// centre through the matrix, the half extents through its absolute 3×3), as centre and half
// extents. Equal to the box of the eight moved corners, up to rounding.
struct CentreExtent {
    glm::vec3 centre{0.0f}, extent{0.0f};
};
CentreExtent transform_box(const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& matrix);

// Every MeshRenderer's box corners through its world transform (and each instance matrix), in
// the pose drawn: grown by its morph weights, through its joint matrices when skinned.
Bounds world_bounds(const Scene& scene);

}  // namespace eclat
