#pragma once
// Real input events for scripted runs: the X server's XTEST extension makes the server itself
// move the pointer, press buttons and keys, exactly as a device would. GLFW then reads those
// events from its X connection in glfwPollEvents() and calls the same callbacks (Dear ImGui's
// GLFW backend, the engine window's) and answers the same glfwGetCursorPos/glfwGetMouseButton
// queries as for a person's mouse and keyboard; nothing in the editor takes a shortcut.
#include <memory>
#include <string>

#include <glm/vec2.hpp>

namespace eclat::editor {

enum class MouseButton;

class X11Input {
public:
    // For the current context's GLFW window. Throws Error when it is not on an X11 display or
    // the server has no XTEST.
    X11Input();
    ~X11Input();
    X11Input(const X11Input&) = delete;
    X11Input& operator=(const X11Input&) = delete;

    // Each call returns once the X server has processed the event (XSync): the next
    // glfwPollEvents() sees it.
    void move(glm::ivec2 window_pixel);
    void button(MouseButton button, bool down);
    // `name`: a key of input_key_names() or a modifier (ctrl, shift, alt).
    void key(const std::string& name, bool down);

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace eclat::editor
