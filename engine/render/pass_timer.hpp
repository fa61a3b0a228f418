#pragma once
// GPU time per pass from GL_TIME_ELAPSED queries, without stalling: a frame's queries go into
// one slot of a small ring and are read at a later frame once the GPU reports them available
// (normally the next one). Only when every slot is still in flight does a frame wait for the
// oldest, which costs a frame of latency, never a pipeline drain per frame.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "render/gl_object.hpp"
#include "render/pass_timing.hpp"

namespace eclat {

class PassTimer {
public:
    // One entry per pass that may run, in execution order (`as_declared`: false for a disabled
    // pass running as a copy of its input), then the passes that never run (culled, disabled).
    void set_passes(std::vector<std::string> run_order, std::vector<bool> as_declared, std::vector<std::string> never_run);

    // Publishes every finished frame, oldest first, without waiting. Call once per frame.
    void collect();
    // Starts measuring a frame (waits only if every slot of the ring is still in flight).
    void begin_frame();
    void begin_pass(std::size_t pass);  // index into run_order
    void end_pass(std::size_t pass);
    void end_frame();

    // The last frame read: run_order then never_run; empty until one has been read.
    const std::vector<PassTiming>& timings() const { return timings_; }

private:
    static constexpr std::size_t kSlots = 3;
    struct Slot {
        std::vector<GlQuery> queries;  // one per pass of run_order
        std::vector<char> ran;
        bool pending = false;
        unsigned long long frame = 0;
    };
    bool available(const Slot& slot) const;
    void publish(Slot& slot);  // reads its results (waiting if they are not ready)

    std::vector<std::string> run_order_, never_run_;
    std::vector<bool> as_declared_;
    std::array<Slot, kSlots> slots_;
    Slot* current_ = nullptr;
    unsigned long long frames_ = 0;
    std::vector<PassTiming> timings_;
    GlTexture scratch_texture_;
    GlFramebuffer scratch_;
};

}  // namespace eclat
