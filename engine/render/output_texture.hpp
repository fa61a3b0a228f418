#pragma once
// An offscreen output a Renderer draws into: an immutable GL_RGBA8 texture and its framebuffer,
// which the direct path draws through an sRGB view so that the target, not the shader, encodes
// (render/direct_target.hpp). The EGL context's own output is a renderbuffer, which takes no
// view; OffscreenRenderer draws here instead.
#include <string>

#include <glm/vec2.hpp>

#include "platform/graphics_context.hpp"
#include "render/gl_object.hpp"

namespace eclat {

class OutputTexture final : public GraphicsContext {
public:
    // `owner` is the current context that holds the GL objects; it must outlive this.
    OutputTexture(const GraphicsContext& owner, glm::ivec2 size);
    // Reallocates when the size changed; throws Error outside 1..kMaxOutputDimension.
    void resize(glm::ivec2 size);
    OutputTarget output() const override { return {framebuffer_.get(), size_}; }
    std::string description() const override { return owner_.description(); }

private:
    const GraphicsContext& owner_;
    GlTexture texture_;
    GlFramebuffer framebuffer_;
    glm::ivec2 size_{0};
};

}  // namespace eclat
