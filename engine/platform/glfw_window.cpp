#include <epoxy/gl.h>
// epoxy must come before GLFW so GLFW does not pull in a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "core/error.hpp"
#include "platform/gl_info.hpp"
#include "platform/window.hpp"

namespace eclat {

namespace {

std::string last_glfw_error() {
    const char* text = nullptr;
    int code = glfwGetError(&text);
    return code == GLFW_NO_ERROR ? "unknown error" : std::string(text ? text : "?");
}

class GlfwWindow final : public Window {
public:
    explicit GlfwWindow(const WindowOptions& options) {
        check_output_size(options.size);
        if (!glfwInit()) throw Error("cannot open a window: " + last_glfw_error());
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
        glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
        glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
        glfwWindowHint(GLFW_SAMPLES, 0);
        glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);  // we encode sRGB ourselves, once
        window_ = glfwCreateWindow(options.size.x, options.size.y, options.title.c_str(), nullptr, nullptr);
        if (!window_) {
            std::string why = last_glfw_error();
            glfwTerminate();
            throw Error("cannot create an OpenGL 4.5 core window: " + why);
        }
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(1);
        glfwSetWindowUserPointer(window_, this);
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
            static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w))->scroll_ += dy;
        });
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
            if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
            static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w))->animation_key(key, action);
        });
        if (options.debug) install_gl_debug_log(true);
    }

    ~GlfwWindow() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }

    OutputTarget output() const override {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window_, &w, &h);
        return {0, {w, h}};
    }
    std::string description() const override { return "GLFW window | " + current_gl_description(); }
    void present() override { glfwSwapBuffers(window_); }
    bool should_close() const override { return glfwWindowShouldClose(window_); }
    void request_close() override { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
    void set_title(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }

    // Animation playback keys (eclat view): space pauses, arrows step a frame (repeats too).
    void animation_key(int key, int action) {
        if (key == GLFW_KEY_SPACE && action == GLFW_PRESS) ++pause_toggles_;
        if ((key == GLFW_KEY_RIGHT || key == GLFW_KEY_LEFT) && (action == GLFW_PRESS || action == GLFW_REPEAT))
            frame_steps_ += key == GLFW_KEY_RIGHT ? 1 : -1;
    }

    InputState poll() override {
        scroll_ = 0.0;
        pause_toggles_ = frame_steps_ = 0;
        glfwPollEvents();
        InputState s;
        glfwGetCursorPos(window_, &s.cursor.x, &s.cursor.y);
        s.left_button = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        s.right_button = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        s.middle_button = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        s.scroll = scroll_;
        s.pause_toggles = pause_toggles_;
        s.frame_steps = frame_steps_;
        return s;
    }

private:
    GLFWwindow* window_ = nullptr;
    double scroll_ = 0.0;
    int pause_toggles_ = 0, frame_steps_ = 0;
};

}  // namespace

std::unique_ptr<Window> create_window(const WindowOptions& options) { return std::make_unique<GlfwWindow>(options); }

}  // namespace eclat
