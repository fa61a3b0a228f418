#pragma once
// The direct path's framebuffer (graph/direct_path.hpp): the output's own colour buffer with the
// direct scene pass's depth texture. Where the colour buffer is an immutable GL_RGBA8 2D texture
// (render/output_texture.hpp, the editor's viewport) it is attached through a GL_SRGB8_ALPHA8
// view of the same storage (glTextureView, GL 4.3 core), so the pass can leave the sRGB encode
// to the target (GL_FRAMEBUFFER_SRGB) as the minimal-GL floor does; the bytes are the output's,
// read back through its own RGBA8 format unconverted. A renderbuffer (the EGL context's own
// output) cannot be viewed: the pass then encodes in its shader.
#include <glm/vec2.hpp>

#include "platform/graphics_context.hpp"
#include "render/gl_object.hpp"

namespace eclat {

struct DirectTarget {
    GlFramebuffer framebuffer;  // the output's colour buffer (or its sRGB view) + the depth texture
    GlTexture srgb_view;        // the sRGB view, when the colour buffer takes one
    GLuint output = 0;          // for this output framebuffer,
    GLuint color = 0;           // its colour attachment
    glm::ivec2 size{0};
    bool srgb = false;  // drawn through srgb_view: GL_FRAMEBUFFER_SRGB encodes
};

// The output framebuffer's colour attachment: its name, and whether it is a texture.
struct OutputColor {
    GLuint name = 0;
    bool texture = false;
};
OutputColor output_color(GLuint framebuffer);

// Whether `output`'s colour buffer can be drawn through an sRGB view.
bool output_takes_srgb_view(const OutputTarget& output);

// The framebuffer for `output` and `depth` (attached at `depth_attachment`); an sRGB view when
// the colour buffer takes one and `want_srgb`. Incomplete framebuffers are the caller's to report
// (glCheckNamedFramebufferStatus).
DirectTarget make_direct_target(const OutputTarget& output, GLuint depth, GLenum depth_attachment, bool want_srgb);

}  // namespace eclat
