#pragma once
// Copies rendered images back to the CPU, top row first (GL's rows run bottom up).
#include <cstdint>
#include <vector>

#include "platform/graphics_context.hpp"
#include "render/render_targets.hpp"

namespace eclat {

// The output as RGBA8. Waits for the GPU.
std::vector<std::uint8_t> read_output_rgba8(const OutputTarget& output);
// Level 0 of `target` as RGBA float.
std::vector<float> read_target_rgba32f(const RenderTarget& target);

}  // namespace eclat
