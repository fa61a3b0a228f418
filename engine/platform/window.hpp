#pragma once
// A window with an OpenGL 4.5 core context (GLFW). Input is exposed as plain state so the app
// layer can drive an orbit camera without knowing GLFW.
#include <functional>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "platform/graphics_context.hpp"

namespace eclat {

struct WindowOptions {
    glm::ivec2 size{1280, 720};
    std::string title = "Éclat";
    bool visible = true;
    bool debug = false;
};

struct InputState {
    glm::dvec2 cursor{0.0};
    bool left_button = false;
    bool right_button = false;
    bool middle_button = false;
    double scroll = 0.0;  // accumulated since the last poll
    int pause_toggles = 0;  // space presses since the last poll
    int frame_steps = 0;    // right arrow presses (and repeats) minus left ones since the last poll
};

class Window : public GraphicsContext {
public:
    virtual bool should_close() const = 0;
    virtual void request_close() = 0;
    virtual void set_title(const std::string& title) = 0;  // UTF-8
    // Processes events; returns the input state after them. Esc requests close.
    virtual InputState poll() = 0;
};

// Throws Error if GLFW cannot initialise (no display) or the context cannot be made.
std::unique_ptr<Window> create_window(const WindowOptions& options);

}  // namespace eclat
