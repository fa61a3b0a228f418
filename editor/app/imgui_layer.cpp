#include "imgui_layer.hpp"

#include <epoxy/gl.h>
// epoxy before GLFW, so GLFW does not pull in a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>

#include "core/error.hpp"

namespace eclat::editor {

ImGuiLayer::ImGuiLayer() {
    // The engine's Window made its context current; the GLFW backend needs the GLFWwindow itself.
    GLFWwindow* window = glfwGetCurrentContext();
    if (!window) throw Error("editor: no current GLFW window for Dear ImGui");
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed (layout.hpp); no imgui.ini next to the user's files
    io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
    ImGui::StyleColorsDark();
    // install_callbacks: the backend chains the engine window's own scroll and key callbacks.
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) throw Error("editor: Dear ImGui's GLFW backend failed to start");
    if (!ImGui_ImplOpenGL3_Init("#version 450")) {
        ImGui_ImplGlfw_Shutdown();
        throw Error("editor: Dear ImGui's OpenGL 3 backend failed to start");
    }
}

ImGuiLayer::~ImGuiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::begin_frame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ImGuiLayer::end_frame(glm::ivec2 framebuffer_size) {
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, framebuffer_size.x, framebuffer_size.y);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

WindowPixels read_window(glm::ivec2 size) {
    WindowPixels out;
    out.size = size;
    out.rgba.resize(static_cast<std::size_t>(size.x) * size.y * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    // GL's rows run bottom-up; images run top-down.
    const std::size_t row = static_cast<std::size_t>(size.x) * 4;
    std::vector<std::uint8_t> line(row);
    for (int y = 0; y < size.y / 2; ++y) {
        std::uint8_t* a = out.rgba.data() + row * y;
        std::uint8_t* b = out.rgba.data() + row * (size.y - 1 - y);
        std::copy(a, a + row, line.data());
        std::copy(b, b + row, a);
        std::copy(line.data(), line.data() + row, b);
    }
    for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;  // the window is opaque
    return out;
}

}  // namespace eclat::editor
