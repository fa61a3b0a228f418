// "blit": copies the pass's one colour read into its one colour target, scaled (linear) when
// the sizes differ.
#include "render/passes/pass_executors.hpp"

namespace eclat {

void execute_blit_pass(PassContext& context) {
    const PassRuntime& pass = context.pass;
    const glm::ivec2 from = context.targets.at(pass.desc->read[0]).size;
    const glm::ivec2 to = context.size;
    glBlitNamedFramebuffer(pass.blit_source.get(), context.framebuffer, 0, 0, from.x, from.y, 0, 0, to.x, to.y,
                           GL_COLOR_BUFFER_BIT, from == to ? GL_NEAREST : GL_LINEAR);
}

}  // namespace eclat
