#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace eclat::cli {

OrbitCamera::OrbitCamera(const CameraSettings& start) : target_(start.target) {
    glm::vec3 offset = start.position - start.target;
    distance_ = glm::length(offset);
    yaw_ = std::atan2(offset.x, offset.z);
    pitch_ = std::asin(std::clamp(offset.y / distance_, -1.0f, 1.0f));
}

void OrbitCamera::update(const InputState& input, glm::ivec2 window_size, CameraSettings& camera) {
    glm::dvec2 delta = dragging_ ? input.cursor - last_cursor_ : glm::dvec2(0.0);
    dragging_ = input.left_button || input.right_button;
    last_cursor_ = input.cursor;
    float scale = 1.0f / static_cast<float>(std::max(1, window_size.y));
    if (input.left_button) {
        yaw_ -= static_cast<float>(delta.x) * scale * 3.0f;
        pitch_ = std::clamp(pitch_ + static_cast<float>(delta.y) * scale * 3.0f, -1.55f, 1.55f);
    }
    glm::vec3 dir{std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_)};
    if (input.right_button) {
        glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), dir));
        glm::vec3 up = glm::cross(dir, right);
        target_ += (-right * static_cast<float>(delta.x) + up * static_cast<float>(delta.y)) * scale * distance_;
    }
    if (input.scroll != 0.0) distance_ *= std::pow(0.9f, static_cast<float>(input.scroll));
    distance_ = std::clamp(distance_, 1e-3f, 1e6f);
    moved_ = moved_ || input.left_button || input.right_button || input.scroll != 0.0;
    if (!moved_) return;
    camera.target = target_;
    camera.position = target_ + dir * distance_;
    camera.up = {0, 1, 0};
}

}  // namespace eclat::cli
