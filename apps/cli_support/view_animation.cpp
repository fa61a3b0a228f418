#include "view_animation.hpp"

#include <cstdio>

#include "scene/animation.hpp"

namespace eclat::cli {

ViewAnimation::ViewAnimation(Scene& scene, const AnimationOptions& options, bool scripted) : scene_(scene), scripted_(scripted) {
    apply_animation_options(options, scene);
    // The viewer plays: a placement nothing chose a clip for plays its first.
    scene.world.view<AnimationPlayer>().each([&](Entity, AnimationPlayer& p) {
        if (p.clip < 0 && !p.clips->empty()) p.clip = 0;
        time_ = p.time;
        animated_ = true;
    });
    pose_scene(scene);
}

void ViewAnimation::before_frame(int frame, const InputState& input, double elapsed_seconds) {
    if (!animated_) return;
    double step = 0.0;
    if (scripted_) {
        step = frame == 0 ? 0.0 : kFrameStep;
    } else {
        if (input.pause_toggles % 2 != 0) paused_ = !paused_;
        if (!paused_ && frame > 0) step += elapsed_seconds;
        step += input.frame_steps * kFrameStep;
    }
    if (step == 0.0) return;
    time_ += step;
    advance_animations(scene_.world, static_cast<float>(step));  // each player at its own speed
    pose_scene(scene_);
}

std::string ViewAnimation::title() const {
    if (!animated_) return {};
    char text[64];
    std::snprintf(text, sizeof text, " — t %.3f s%s", time_, paused_ ? " (paused)" : "");
    return text;
}

}  // namespace eclat::cli
