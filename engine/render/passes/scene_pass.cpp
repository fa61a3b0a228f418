// "scene": the scene's meshes with the pass's program, from the camera or (a shadow map) from
// a light; mesh_draw.cpp holds the drawing it shares with debug passes.
#include "render/passes/light_view_pass.hpp"
#include "render/passes/pass_executors.hpp"

namespace eclat {

void execute_scene_pass(PassContext& context) { draw_meshes_from_pass_view(context); }

}  // namespace eclat
