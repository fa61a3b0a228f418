#pragma once
// Mesh drawing shared by the pass kinds that submit the scene's meshes (scene, debug) and the
// light-view pass (light_view_pass.hpp).
#include <cstdint>

#include <glm/mat4x4.hpp>

#include "render/passes/pass_context.hpp"

namespace eclat {

// Draws the pass's draw list seen through `view` with whatever FrameBlock is bound: per draw,
// its ObjectBlock, material textures and samplers, per-material cull and blend state, its
// instance buffer, and the plain or tessellated program variant. Entities outside `projection`'s
// frustum are culled, repeated (mesh, material) pairs drawn instanced and opaque draws sorted,
// as `context.settings` allows (draw_list.hpp).
void draw_meshes(PassContext& context, const glm::mat4& view, const glm::mat4& projection);

// GL draw calls draw_meshes() has issued in this process: tests and benchmarks read the
// difference around a frame.
std::uint64_t mesh_draw_calls();

}  // namespace eclat
