#include "render/raster_state.hpp"

#include <algorithm>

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

void clear_pass_targets(const PassDesc& pass, const PassGraph& graph, bool depth) {
    if (pass.clear_color) {
        glm::vec4 c = *pass.clear_color;
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        const bool any_integer = std::any_of(pass.color.begin(), pass.color.end(), [&](const std::string& name) {
            const ResourceDesc* r = graph.find_resource(name);
            return r && is_integer(r->format);
        });
        if (!any_integer) {
            glClearColor(c.r, c.g, c.b, c.a);
            glClear(GL_COLOR_BUFFER_BIT);
        } else {
            // glClear leaves integer buffers undefined: each attachment by its own kind.
            for (std::size_t i = 0; i < pass.color.size(); ++i) {
                const ResourceDesc* r = graph.find_resource(pass.color[i]);
                const auto buffer = static_cast<GLint>(i);
                if (r && is_integer(r->format)) {
                    const GLuint value[4] = {static_cast<GLuint>(c.r), static_cast<GLuint>(c.g), static_cast<GLuint>(c.b),
                                             static_cast<GLuint>(c.a)};
                    glClearBufferuiv(GL_COLOR, buffer, value);
                } else {
                    glClearBufferfv(GL_COLOR, buffer, &c.r);
                }
            }
        }
    }
    if (depth && pass.clear_depth) {
        glDepthMask(GL_TRUE);
        glClearDepth(*pass.clear_depth);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDepthMask(pass.state.depth_write ? GL_TRUE : GL_FALSE);
    }
}

}  // namespace eclat
