#pragma once
// World-space bounds of what a scene draws: the automatic camera frames them, shadow maps
// fit their light's view to them.
#include <glm/vec3.hpp>

#include "scene/scene.hpp"

namespace eclat {

struct Bounds {
    glm::vec3 lo{0.0f}, hi{0.0f};
    bool empty = true;

    glm::vec3 centre() const { return 0.5f * (lo + hi); }
    float radius() const;  // of the bounding sphere around the box
};

// Every MeshRenderer's box corners through its world transform (and each instance matrix), in
// the pose drawn: grown by its morph weights, through its joint matrices when skinned.
Bounds world_bounds(const Scene& scene);

}  // namespace eclat
