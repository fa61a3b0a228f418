#pragma once
// One pass's measured GPU time (Renderer::pass_timings()).
#include <string>

namespace eclat {

struct PassTiming {
    std::string name;
    double gpu_ms = 0.0;   // GL_TIME_ELAPSED of its commands; 0 when it did not run
    bool enabled = false;  // it ran, as declared, in the measured frame
};

}  // namespace eclat
