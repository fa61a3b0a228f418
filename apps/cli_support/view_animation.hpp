#pragma once
// Animation playback in `eclat view`: plays in real time from --time (space pauses, the arrow
// keys step 1/60 s), or advances exactly 1/60 s per frame when the run is scripted (--frames,
// --screenshot), and says the time for the window title. A live reload keeps the clock: the
// reloaded scene goes on from the time played so far, not from --time again.
#include <string>
#include <utility>
#include <vector>

#include "cli_common.hpp"
#include "platform/window.hpp"
#include "scene/scene.hpp"

namespace eclat::cli {

// How far the viewer has played, what survives a reload of the scene.
struct ViewClock {
    double played = 0.0;  // seconds played since the start (--time, or the file's animation time)
    bool paused = false;
};

class ViewAnimation {
public:
    // Poses `scene` as `options` say, then `clock.played` seconds on (each player at its own
    // speed from its own start); with no --animation, every placement plays its first clip.
    ViewAnimation(Scene& scene, const AnimationOptions& options, bool scripted, ViewClock clock = {});

    // Before frame `frame` (0 = the first): moves the clock and poses the scene.
    void before_frame(int frame, const InputState& input, double elapsed_seconds);
    // " — t 1.250 s" (and " paused"); empty for a scene without animations.
    std::string title() const;
    // To hand to the ViewAnimation of a reloaded scene.
    ViewClock clock() const { return clock_; }

    static constexpr double kFrameStep = 1.0 / 60.0;

private:
    void pose_at_clock();

    Scene& scene_;
    bool scripted_;
    bool animated_ = false;
    ViewClock clock_;
    // Each player's entity and its time when the clock read 0. Times are set from the clock
    // (start + played × speed), not added to frame by frame, so a reloaded scene poses exactly
    // as the same frame of a run without the reload, and --frames N ends exactly at
    // `eclat render --time` of its last frame's time.
    std::vector<std::pair<Entity, float>> starts_;
    double title_start_ = 0.0;  // the time the title adds `played` to
};

}  // namespace eclat::cli
