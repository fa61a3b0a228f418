// "debug": the scene's meshes as points (or lines, triangles) that the pass's geometry shader
// expands into normals, TBN frames or gizmos over the image; drawn like a scene pass, with the
// debug type's default state (depth tested, not written, no culling).
#include "render/passes/light_view_pass.hpp"
#include "render/passes/pass_executors.hpp"

namespace eclat {

void execute_debug_pass(PassContext& context) { draw_meshes_from_pass_view(context); }

}  // namespace eclat
