#include "view_animation.hpp"

#include <cstdio>

#include "scene/animation.hpp"

namespace eclat::cli {

ViewAnimation::ViewAnimation(Scene& scene, const AnimationOptions& options, bool scripted, ViewClock clock)
    : scene_(scene), scripted_(scripted), clock_(clock) {
    apply_animation_options(options, scene);
    // The viewer plays: a placement nothing chose a clip for plays its first.
    scene.world.view<AnimationPlayer>().each([&](Entity e, AnimationPlayer& p) {
        if (p.clip < 0 && !p.clips->empty()) p.clip = 0;
        starts_.emplace_back(e, p.time);
        title_start_ = p.time;
        animated_ = true;
    });
    pose_at_clock();
}

void ViewAnimation::pose_at_clock() {
    for (const auto& [e, start] : starts_) {
        AnimationPlayer& p = scene_.world.get<AnimationPlayer>(e);
        // In double, then rounded once: start + 0 is start, and start + k/60 is what
        // `eclat render --time` of that sum gives.
        if (p.playing) p.time = static_cast<float>(static_cast<double>(start) + clock_.played * static_cast<double>(p.speed));
    }
    pose_scene(scene_);
}

void ViewAnimation::before_frame(int frame, const InputState& input, double elapsed_seconds) {
    if (!animated_) return;
    double step = 0.0;
    if (scripted_) {
        step = frame == 0 ? 0.0 : kFrameStep;
    } else {
        if (input.pause_toggles % 2 != 0) clock_.paused = !clock_.paused;
        if (!clock_.paused && frame > 0) step += elapsed_seconds;
        step += input.frame_steps * kFrameStep;
    }
    if (step == 0.0) return;
    clock_.played += step;
    pose_at_clock();
}

std::string ViewAnimation::title() const {
    if (!animated_) return {};
    char text[64];
    std::snprintf(text, sizeof text, " — t %.3f s%s", title_start_ + clock_.played, clock_.paused ? " (paused)" : "");
    return text;
}

}  // namespace eclat::cli
