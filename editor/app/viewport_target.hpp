#pragma once
// The viewport's image: an RGBA8 texture the engine's Renderer draws into (through the
// GraphicsContext interface, as it draws into a window or a headless context) and Dear ImGui
// shows as an image inside the viewport panel. Rendering offscreen keeps the scene's pixels
// independent of the panels around it: the ID pass, the outline and the readback all see an
// output of exactly the viewport's size, with (0,0) at its corner.
#include <string>

#include <glm/vec2.hpp>

#include "platform/graphics_context.hpp"

namespace eclat::editor {

class ViewportTarget final : public GraphicsContext {
public:
    // `window` is the context that owns the GL objects (the editor's window).
    explicit ViewportTarget(GraphicsContext& window);
    ~ViewportTarget() override;
    ViewportTarget(const ViewportTarget&) = delete;
    ViewportTarget& operator=(const ViewportTarget&) = delete;

    // Reallocates the texture when the panel's size changed (sizes below 1 become 1).
    void resize(glm::ivec2 size);
    OutputTarget output() const override { return {framebuffer_, size_}; }
    std::string description() const override;
    unsigned texture() const { return texture_; }

private:
    void release();

    GraphicsContext& window_;
    unsigned framebuffer_ = 0;
    unsigned texture_ = 0;
    glm::ivec2 size_{0};
};

}  // namespace eclat::editor
