#include "platform/gl_info.hpp"

#include <cstdio>

#include <epoxy/gl.h>

namespace eclat {

std::string current_gl_description() {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return str(GL_RENDERER) + " | " + str(GL_VERSION);
}

namespace {
void GLAPIENTRY debug_callback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message, const void* user) {
    bool verbose = user != nullptr;
    if (!verbose && type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH) return;
    std::fprintf(stderr, "eclat: GL: %s\n", message);
}
}  // namespace

void install_gl_debug_log(bool verbose) {
    if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    static int verbose_tag = 1;
    glDebugMessageCallback(debug_callback, verbose ? &verbose_tag : nullptr);
}

}  // namespace eclat
