#include "viewport_target.hpp"

#include <algorithm>

#include <epoxy/gl.h>

#include "core/error.hpp"

namespace eclat::editor {

ViewportTarget::ViewportTarget(GraphicsContext& window) : window_(window) { resize({1, 1}); }

ViewportTarget::~ViewportTarget() { release(); }

void ViewportTarget::release() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (texture_) glDeleteTextures(1, &texture_);
    framebuffer_ = texture_ = 0;
}

void ViewportTarget::resize(glm::ivec2 size) {
    size = {std::max(size.x, 1), std::max(size.y, 1)};
    if (size == size_ && framebuffer_) return;
    check_output_size(size);
    release();
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_RGBA8, size.x, size.y);
    glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCreateFramebuffers(1, &framebuffer_);
    glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, texture_, 0);
    if (glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        release();
        throw Error("viewport: cannot make an RGBA8 framebuffer of " + std::to_string(size.x) + "x" + std::to_string(size.y));
    }
    size_ = size;
}

std::string ViewportTarget::description() const { return "editor viewport | " + window_.description(); }

}  // namespace eclat::editor
