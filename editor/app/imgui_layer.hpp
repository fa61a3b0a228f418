#pragma once
// Dear ImGui (1.86) on the editor's GLFW window: its context, the GLFW and OpenGL 3 backends
// (compiled from Debian's libimgui-dev example sources, see editor/app/CMakeLists.txt), one
// frame at a time. The window must be the current GL context when this is made.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace eclat::editor {

class ImGuiLayer {
public:
    ImGuiLayer();  // throws Error if there is no current GLFW window or a backend fails
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void begin_frame();
    // Draws the frame's panels into the window's default framebuffer (over what is there).
    void end_frame(glm::ivec2 framebuffer_size);
};

// The whole window as RGBA8, top row first: the default framebuffer's back buffer after the
// panels are drawn and before it is shown.
struct WindowPixels {
    glm::ivec2 size{0};
    std::vector<std::uint8_t> rgba;
};
WindowPixels read_window(glm::ivec2 framebuffer_size);

}  // namespace eclat::editor
