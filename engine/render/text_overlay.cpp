#include "render/text_overlay.hpp"

#include <algorithm>

#include <epoxy/gl.h>

namespace eclat {

void TextOverlay::set(const ImageData& band) {
    texture_.reset();
    framebuffer_.reset();
    size_ = {0, 0};
    if (band.width <= 0 || band.height <= 0 || band.type != PixelType::u8) return;
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    texture_ = GlTexture(texture);
    glTextureStorage2D(texture, 1, GL_RGBA8, band.width, band.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, band.width, band.height, GL_RGBA, GL_UNSIGNED_BYTE, band.pixels.data());
    GLuint framebuffer = 0;
    glCreateFramebuffers(1, &framebuffer);
    framebuffer_ = GlFramebuffer(framebuffer);
    glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
    size_ = {band.width, band.height};
}

void TextOverlay::draw(const OutputTarget& output) const {
    if (!visible()) return;
    const int w = std::min(size_.x, output.size.x);
    const int h = std::min(size_.y, output.size.y);
    // The band's rows are top first and GL's bottom first: the flipped source rectangle turns it
    // upright. Only its top `h` rows are kept when the output is lower than the band.
    glNamedFramebufferReadBuffer(framebuffer_.get(), GL_COLOR_ATTACHMENT0);
    glDisable(GL_SCISSOR_TEST);
    glBlitNamedFramebuffer(framebuffer_.get(), output.framebuffer, 0, h, w, 0, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

}  // namespace eclat
