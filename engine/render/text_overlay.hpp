#pragma once
// A band of pixels (the viewer's error line) copied over the bottom of the output after the
// frame has drawn: a framebuffer blit, so no program, no state to save, nothing in the pass
// graph. Screenshots read the output before the band goes on (see `eclat view` in the README).
#include <glm/vec2.hpp>

#include "assets/image.hpp"
#include "platform/graphics_context.hpp"
#include "render/gl_object.hpp"

namespace eclat {

class TextOverlay {
public:
    // Shows `band` (RGBA8, top row first) from the next draw() on; an empty image hides it.
    void set(const ImageData& band);
    void clear() { set({}); }
    bool visible() const { return size_.x > 0; }
    // Copies the band to the bottom left of `output`, cut to the output's size.
    void draw(const OutputTarget& output) const;

private:
    GlTexture texture_;
    GlFramebuffer framebuffer_;
    glm::ivec2 size_{0};
};

}  // namespace eclat
