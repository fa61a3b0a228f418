// Headless OpenGL 4.5 core through EGL, with no X server. Tried in order: Mesa's surfaceless
// platform, an EGL device (EGL_EXT_platform_device, what NVIDIA offers headless), then the
// default display with a pbuffer. The image is drawn into an FBO that this context owns.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "platform/gl_info.hpp"
#include "platform/graphics_context.hpp"

namespace eclat {

void check_output_size(glm::ivec2 size) {
    if (size.x < 1 || size.y < 1 || size.x > kMaxOutputDimension || size.y > kMaxOutputDimension)
        throw Error("output size " + std::to_string(size.x) + "x" + std::to_string(size.y) + " is outside 1.." +
                    std::to_string(kMaxOutputDimension));
}

namespace {

std::string egl_error_name(EGLint e) {
    switch (e) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        default: return "EGL error " + std::to_string(e);
    }
}

bool has_extension(EGLDisplay display, const char* name) {
    const char* list = eglQueryString(display, EGL_EXTENSIONS);
    if (!list) return false;
    std::string all = std::string(" ") + list + " ";
    return all.find(std::string(" ") + name + " ") != std::string::npos;
}

class EglContext final : public HeadlessContext {
public:
    EglContext(const HeadlessOptions& options) {
        check_output_size(options.size);
        std::vector<std::string> attempts;
        if (!try_platform(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "EGL surfaceless", options, attempts) &&
            !try_devices(options, attempts) &&
            !try_display(eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display", options, attempts)) {
            std::string why;
            for (const auto& a : attempts) why += "\n  " + a;
            throw Error("cannot create a headless OpenGL 4.5 core context:" + why);
        }
        try {
            if (options.debug) install_gl_debug_log(true);
            create_output(options.size);
        } catch (...) {
            release();
            throw;
        }
    }

    ~EglContext() override { release(); }

    OutputTarget output() const override { return {fbo_, size_}; }
    std::string description() const override { return kind_ + " | " + current_gl_description(); }

    void resize(glm::ivec2 size) override {
        if (size == size_) return;
        check_output_size(size);
        glDeleteFramebuffers(1, &fbo_);
        glDeleteRenderbuffers(1, &color_);
        create_output(size);
    }

private:
    void release() {
        if (display_ == EGL_NO_DISPLAY) return;
        if (context_ != EGL_NO_CONTEXT) {
            glDeleteFramebuffers(1, &fbo_);
            glDeleteRenderbuffers(1, &color_);
        }
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        eglTerminate(display_);
        display_ = EGL_NO_DISPLAY;
    }

    bool try_platform(EGLenum platform, void* native, const std::string& kind, const HeadlessOptions& options,
                      std::vector<std::string>& attempts) {
        if (!has_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base")) {
            attempts.push_back(kind + ": EGL_EXT_platform_base missing");
            return false;
        }
        EGLDisplay d = eglGetPlatformDisplayEXT(platform, native, nullptr);
        return try_display(d, kind, options, attempts);
    }

    bool try_devices(const HeadlessOptions& options, std::vector<std::string>& attempts) {
        if (!has_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration")) {
            attempts.push_back("EGL device: EGL_EXT_device_enumeration missing");
            return false;
        }
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (!eglQueryDevicesEXT(16, devices, &count) || count == 0) {
            attempts.push_back("EGL device: no devices");
            return false;
        }
        for (EGLint i = 0; i < count; ++i) {
            if (try_platform(EGL_PLATFORM_DEVICE_EXT, devices[i], "EGL device " + std::to_string(i), options, attempts))
                return true;
        }
        return false;
    }

    bool try_display(EGLDisplay d, const std::string& kind, const HeadlessOptions& options, std::vector<std::string>& attempts) {
        if (d == EGL_NO_DISPLAY) {
            attempts.push_back(kind + ": no display (" + egl_error_name(eglGetError()) + ")");
            return false;
        }
        EGLint major = 0, minor = 0;
        if (!eglInitialize(d, &major, &minor)) {
            attempts.push_back(kind + ": eglInitialize failed (" + egl_error_name(eglGetError()) + ")");
            return false;
        }
        auto fail = [&](const std::string& what) {
            attempts.push_back(kind + ": " + what + " (" + egl_error_name(eglGetError()) + ")");
            eglTerminate(d);
            return false;
        };
        if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(OpenGL) failed");

        EGLConfig config = EGL_NO_CONFIG_KHR;
        bool need_pbuffer = !has_extension(d, "EGL_KHR_surfaceless_context");
        if (need_pbuffer || !has_extension(d, "EGL_KHR_no_config_context")) {
            const EGLint want[] = {EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_NONE};
            EGLint n = 0;
            if (!eglChooseConfig(d, want, &config, 1, &n) || n == 0) return fail("no OpenGL-capable EGL config");
        }
        const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                          4,
                                          EGL_CONTEXT_MINOR_VERSION,
                                          5,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                          EGL_CONTEXT_OPENGL_DEBUG,
                                          options.debug ? EGL_TRUE : EGL_FALSE,
                                          EGL_NONE};
        EGLContext ctx = eglCreateContext(d, config, EGL_NO_CONTEXT, context_attribs);
        if (ctx == EGL_NO_CONTEXT) return fail("no OpenGL 4.5 core context");
        EGLSurface surface = EGL_NO_SURFACE;
        if (need_pbuffer) {
            const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            surface = eglCreatePbufferSurface(d, config, pb);
            if (surface == EGL_NO_SURFACE) {
                eglDestroyContext(d, ctx);
                return fail("cannot create a pbuffer");
            }
        }
        if (!eglMakeCurrent(d, surface, surface, ctx)) {
            if (surface != EGL_NO_SURFACE) eglDestroySurface(d, surface);
            eglDestroyContext(d, ctx);
            return fail("eglMakeCurrent failed");
        }
        display_ = d;
        context_ = ctx;
        surface_ = surface;
        kind_ = kind;
        return true;
    }

    void create_output(glm::ivec2 size) {
        size_ = size;
        glCreateRenderbuffers(1, &color_);
        glNamedRenderbufferStorage(color_, GL_RGBA8, size.x, size.y);
        glCreateFramebuffers(1, &fbo_);
        glNamedFramebufferRenderbuffer(fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
        if (glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error("headless output framebuffer of " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                        " is incomplete (out of memory?)");
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    EGLSurface surface_ = EGL_NO_SURFACE;
    std::string kind_;
    GLuint fbo_ = 0;
    GLuint color_ = 0;
    glm::ivec2 size_{0};
};

}  // namespace

std::unique_ptr<HeadlessContext> create_headless_context(const HeadlessOptions& options) {
    return std::make_unique<EglContext>(options);
}

}  // namespace eclat
