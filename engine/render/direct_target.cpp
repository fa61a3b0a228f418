#include "render/direct_target.hpp"

namespace eclat {

OutputColor output_color(GLuint framebuffer) {
    GLint type = GL_NONE, name = 0;
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
    return {static_cast<GLuint>(name), type == GL_TEXTURE};
}

namespace {

// A view needs immutable storage of a format in the view's class (RGBA8 and SRGB8_ALPHA8 share
// theirs), and level 0 of a 2D texture attached, which is what the view shows.
bool takes_srgb_view(GLuint framebuffer, const OutputColor& color) {
    if (framebuffer == 0 || !color.texture || color.name == 0) return false;
    GLint immutable = GL_FALSE, target = GL_NONE, format = GL_NONE, level = -1;
    glGetTextureParameteriv(color.name, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    glGetTextureParameteriv(color.name, GL_TEXTURE_TARGET, &target);
    glGetTextureLevelParameteriv(color.name, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL,
                                               &level);
    return immutable == GL_TRUE && target == GL_TEXTURE_2D && format == GL_RGBA8 && level == 0;
}

}  // namespace

bool output_takes_srgb_view(const OutputTarget& output) {
    return output.framebuffer != 0 && takes_srgb_view(output.framebuffer, output_color(output.framebuffer));
}

DirectTarget make_direct_target(const OutputTarget& output, GLuint depth, GLenum depth_attachment, bool want_srgb) {
    DirectTarget t;
    const OutputColor color = output_color(output.framebuffer);
    t.output = output.framebuffer;
    t.color = color.name;
    t.size = output.size;
    GLuint fbo = 0;
    glCreateFramebuffers(1, &fbo);
    t.framebuffer = GlFramebuffer(fbo);
    if (want_srgb && takes_srgb_view(output.framebuffer, color)) {
        GLuint view = 0;
        glGenTextures(1, &view);  // glTextureView wants a name never bound (so not glCreateTextures)
        glTextureView(view, GL_TEXTURE_2D, color.name, GL_SRGB8_ALPHA8, 0, 1, 0, 1);
        t.srgb_view = GlTexture(view);
        t.srgb = true;
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, view, 0);
    } else if (color.texture) {
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color.name, 0);
    } else {
        glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.name);
    }
    glNamedFramebufferTexture(fbo, depth_attachment, depth, 0);
    glNamedFramebufferDrawBuffer(fbo, GL_COLOR_ATTACHMENT0);
    return t;
}

}  // namespace eclat
