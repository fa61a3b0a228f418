#pragma once
// Mesh drawing shared by the pass kinds that submit the scene's meshes (scene, debug).
#include <glm/mat4x4.hpp>

#include "render/passes/pass_context.hpp"

namespace eclat {

// Draws the pass's draw list (its filter, seen through its view): the camera's, or for a
// light-view pass the fitted shadow view, with its FrameBlock bound and polygon offset on.
void draw_meshes_from_pass_view(PassContext& context);

// Draws the pass's draw list seen through `view` with whatever FrameBlock is bound: per draw,
// its ObjectBlock, material textures and samplers, per-material cull and blend state, its
// instance buffer, and the plain or tessellated program variant.
void draw_meshes(PassContext& context, const glm::mat4& view);

}  // namespace eclat
