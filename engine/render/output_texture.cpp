#include "render/output_texture.hpp"

#include <string>

#include "core/error.hpp"

namespace eclat {

OutputTexture::OutputTexture(const GraphicsContext& owner, glm::ivec2 size) : owner_(owner) { resize(size); }

void OutputTexture::resize(glm::ivec2 size) {
    if (size == size_) return;
    check_output_size(size);
    framebuffer_.reset();
    texture_.reset();
    size_ = glm::ivec2(0);
    GLuint texture = 0, fbo = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    texture_ = GlTexture(texture);
    glTextureStorage2D(texture, 1, GL_RGBA8, size.x, size.y);
    glCreateFramebuffers(1, &fbo);
    framebuffer_ = GlFramebuffer(fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, texture, 0);
    if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error("offscreen output framebuffer of " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                    " is incomplete (out of memory?)");
    size_ = size;
}

}  // namespace eclat
