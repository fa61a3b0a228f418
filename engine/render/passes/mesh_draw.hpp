#pragma once
// Mesh drawing shared by the pass kinds that submit the scene's meshes (scene, debug) and the
// light-view pass (light_view_pass.hpp).
#include <glm/mat4x4.hpp>

#include "render/passes/pass_context.hpp"

namespace eclat {

// Draws the pass's draw list seen through `view` with whatever FrameBlock is bound: per draw,
// its ObjectBlock, material textures and samplers, per-material cull and blend state, its
// instance buffer, and the plain or tessellated program variant.
void draw_meshes(PassContext& context, const glm::mat4& view);

}  // namespace eclat
