// "fullscreen": one triangle over the target; the vertex shader places it from gl_VertexID and
// the fragment shader samples the pass's reads.
#include "render/frame/shader_variant.hpp"
#include "render/passes/pass_executors.hpp"

namespace eclat {

void execute_fullscreen_pass(PassContext& context) {
    // Deferred lighting's program in the variant of the frame's light set (the executor bound the
    // all-features one); a program that reads no light set stays as it is.
    if (context.settings.shader_variants && !context.pass.program.empty()) {
        const GLuint program = context.programs.get_variant(context.pass.program, frame_variant(context.frame.camera));
        if (program != context.programs.get(context.pass.program, false)) glUseProgram(program);
    }
    glBindVertexArray(context.objects.empty_vao.get());
    glDisable(GL_CULL_FACE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace eclat
