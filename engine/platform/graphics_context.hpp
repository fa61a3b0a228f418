#pragma once
// An OpenGL 4.5 core context and the framebuffer that is the final image. Everything above the
// platform layer draws to output().framebuffer and never asks whether it is a window or not.
#include <memory>
#include <string>

#include <glm/vec2.hpp>

namespace eclat {

struct OutputTarget {
    unsigned framebuffer = 0;  // GL framebuffer name (0 = a window's back buffer)
    glm::ivec2 size{0};
};

class GraphicsContext {
public:
    virtual ~GraphicsContext() = default;
    virtual OutputTarget output() const = 0;
    // e.g. "EGL surfaceless | llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Core Profile) Mesa 22.3.6"
    virtual std::string description() const = 0;
    // Shows the finished frame (windows swap; headless does nothing).
    virtual void present() {}
};

struct HeadlessOptions {
    glm::ivec2 size{1280, 720};
    bool debug = false;  // a KHR_debug context that logs driver messages
};

// An offscreen context: its output is an RGBA8 framebuffer it owns, resizable between frames.
class HeadlessContext : public GraphicsContext {
public:
    virtual void resize(glm::ivec2 size) = 0;
};

// Throws Error with every EGL attempt's reason if no 4.5 core context can be made.
std::unique_ptr<HeadlessContext> create_headless_context(const HeadlessOptions& options);

// The largest output edge we accept, checked before any allocation.
inline constexpr int kMaxOutputDimension = 16384;
void check_output_size(glm::ivec2 size);

}  // namespace eclat
