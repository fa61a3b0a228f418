#pragma once
// Animation playback in `eclat view`: plays in real time from --time (space pauses, the arrow
// keys step 1/60 s), or advances exactly 1/60 s per frame when the run is scripted (--frames,
// --screenshot), and says the time for the window title.
#include <string>

#include "cli_common.hpp"
#include "platform/window.hpp"
#include "scene/scene.hpp"

namespace eclat::cli {

class ViewAnimation {
public:
    // Poses `scene` as `options` say; with no --animation, every placement plays its first clip.
    ViewAnimation(Scene& scene, const AnimationOptions& options, bool scripted);

    // Before frame `frame` (0 = the first): moves the clock and poses the scene.
    void before_frame(int frame, const InputState& input, double elapsed_seconds);
    // " — t 1.250 s" (and " paused"); empty for a scene without animations.
    std::string title() const;

    static constexpr double kFrameStep = 1.0 / 60.0;

private:
    Scene& scene_;
    bool scripted_;
    bool animated_ = false;
    bool paused_ = false;
    double time_ = 0.0;
};

}  // namespace eclat::cli
