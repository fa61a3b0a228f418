#pragma once
// Mouse orbit around the scene camera's target: left drag turns, right drag pans, wheel zooms.
#include <glm/glm.hpp>

#include "platform/window.hpp"
#include "scene/scene.hpp"

namespace eclat::cli {

class OrbitCamera {
public:
    explicit OrbitCamera(const CameraSettings& start);
    // Applies one frame of input and, once the user has turned, panned or zoomed, writes the
    // resulting eye and target into `camera`. Until then the camera stays exactly as the scene
    // says (its own up vector included), so a scene reloaded before any input shows its camera.
    void update(const InputState& input, glm::ivec2 window_size, CameraSettings& camera);
    // Whether the user has moved the camera (then a reload keeps the orbit, not the file's camera).
    bool moved() const { return moved_; }

private:
    glm::vec3 target_;
    float distance_;
    float yaw_;    // radians around +Y
    float pitch_;  // radians above the horizon
    glm::dvec2 last_cursor_{0.0};
    bool dragging_ = false;
    bool moved_ = false;
};

}  // namespace eclat::cli
