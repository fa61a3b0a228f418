// "fullscreen": one triangle over the target; the vertex shader places it from gl_VertexID and
// the fragment shader samples the pass's reads.
#include "render/passes/pass_executors.hpp"

namespace eclat {

void execute_fullscreen_pass(PassContext& context) {
    glBindVertexArray(context.objects.empty_vao.get());
    glDisable(GL_CULL_FACE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace eclat
