#include "render/raster_state.hpp"

#include <epoxy/gl.h>

namespace eclat {

void apply_raster_state(const RasterState& st) {
    if (st.depth_test) glEnable(GL_DEPTH_TEST);
    else glDisable(GL_DEPTH_TEST);
    glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
    if (st.cull == Cull::none) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(st.cull == Cull::back ? GL_BACK : GL_FRONT);
    }
    if (st.blend == Blend::none) {
        glDisable(GL_BLEND);
    } else {
        glEnable(GL_BLEND);
        if (st.blend == Blend::alpha) glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        else glBlendFunc(GL_ONE, GL_ONE);
    }
}

void clear_pass_targets(const PassDesc& pass) {
    if (pass.clear_color) {
        glm::vec4 c = *pass.clear_color;
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glClearColor(c.r, c.g, c.b, c.a);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    if (pass.clear_depth) {
        glDepthMask(GL_TRUE);
        glClearDepth(*pass.clear_depth);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDepthMask(pass.state.depth_write ? GL_TRUE : GL_FALSE);
    }
}

}  // namespace eclat
