#pragma once
// Resource sizes in pixels. A resource is either absolute ("size"), a multiple of the output
// ("scale"), or a multiple of another resource ("relativeTo" + "scale"); chains are followed
// to the output or to an absolute size.
#include <glm/vec2.hpp>

#include "graph/pass_graph.hpp"

namespace eclat {

// The size of `resource` (an index into desc.resources; desc.resources.size() stands for
// $output and gives output_size) when the output is `output_size`.
//
// Rounding: each relative step is max(1, floor(base × scale + 0.5)) per axis, computed in float
// — round half up, never below 1×1 — applied step by step from the output (or an absolute size)
// outwards. So two 0.5 steps on a 1281-wide output give 641, then 321 (not round(1281 × 0.25) =
// 320). Each step is capped at 2^24 so absurd chains cannot overflow; the renderer refuses
// anything above its texture limit.
//
// Throws Error for an index out of range, an unknown "relativeTo" or a cycle; compile() reports
// the last two first, with the JSON pointer.
glm::ivec2 resolved_size(const PassGraph& desc, int resource, glm::ivec2 output_size);

}  // namespace eclat
