#pragma once
// The fallback of a disabled pass. A disabled pass that draws on top of its targets (a debug
// overlay) simply leaves them as they are: the compiler drops it and readers see the version
// before it. A disabled post effect (one input → one other output, such as FXAA reading `ldr`
// and writing $output) would leave its output unwritten, so it becomes a copy of its input
// instead: the image passes through unchanged.
#include <string>
#include <vector>

#include "graph/pass_graph.hpp"

namespace eclat {

// Turns each disabled fullscreen or blit pass with exactly one read, one colour attachment
// (another resource) and no depth into an enabled "blit" with pass_through set; a pass reading
// an integer format (r32ui IDs) is an overlay, not a filter, and is dropped like one. Returns the
// names of the passes changed, in declaration order. Call before compile().
std::vector<std::string> apply_pass_throughs(PassGraph& desc);

}  // namespace eclat
