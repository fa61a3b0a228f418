#include "x11_input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

// GLFW's X11 native access, declared as glfw3native.h declares it: that header also includes
// Xrandr.h, a development package nothing else needs.
extern "C" {
Display* glfwGetX11Display(void);
::Window glfwGetX11Window(GLFWwindow* window);
}

#include "core/error.hpp"
#include "editor/core/script.hpp"

namespace eclat::editor {

struct X11Input::State {
    Display* display = nullptr;
    ::Window window = 0;
};

X11Input::X11Input() : state_(std::make_unique<State>()) {
    GLFWwindow* window = glfwGetCurrentContext();
    if (!window) throw Error("input events: no current GLFW window");
    state_->display = glfwGetX11Display();
    state_->window = glfwGetX11Window(window);
    int event = 0, error = 0, major = 0, minor = 0;
    if (!state_->display) throw Error("input events need an X11 display (run under Xvfb or X11)");
    if (!XTestQueryExtension(state_->display, &event, &error, &major, &minor))
        throw Error("input events need the X server's XTEST extension (Xvfb has it)");
}

X11Input::~X11Input() = default;

void X11Input::move(glm::ivec2 p) {
    // XTEST moves the pointer in root coordinates: the window's origin on the root comes first.
    int root_x = 0, root_y = 0;
    ::Window child = 0;
    const ::Window root = DefaultRootWindow(state_->display);
    XTranslateCoordinates(state_->display, state_->window, root, p.x, p.y, &root_x, &root_y, &child);
    XTestFakeMotionEvent(state_->display, -1, root_x, root_y, CurrentTime);
    XSync(state_->display, False);
}

void X11Input::button(MouseButton b, bool down) {
    const unsigned int number = b == MouseButton::left ? 1 : b == MouseButton::middle ? 2 : 3;
    XTestFakeButtonEvent(state_->display, number, down ? True : False, CurrentTime);
    XSync(state_->display, False);
}

void X11Input::key(const std::string& name, bool down) {
    KeySym sym = NoSymbol;
    if (name == "ctrl") sym = XK_Control_L;
    else if (name == "shift") sym = XK_Shift_L;
    else if (name == "alt") sym = XK_Alt_L;
    else sym = XStringToKeysym(name.c_str());
    const KeyCode code = sym == NoSymbol ? 0 : XKeysymToKeycode(state_->display, sym);
    if (code == 0) throw Error("key '" + name + "' has no key code on this X display");
    XTestFakeKeyEvent(state_->display, code, down ? True : False, CurrentTime);
    XSync(state_->display, False);
}

}  // namespace eclat::editor
