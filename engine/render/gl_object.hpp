#pragma once
// Move-only owners of GL object names, so every exit path (errors included) frees them.
#include <utility>

#include <epoxy/gl.h>

namespace eclat {

template <void (*Delete)(GLuint)>
class GlObject {
public:
    GlObject() = default;
    explicit GlObject(GLuint name) : name_(name) {}
    GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            name_ = std::exchange(other.name_, 0);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    ~GlObject() { reset(); }

    GLuint get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_) Delete(name_);
        name_ = 0;
    }

private:
    GLuint name_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void texture(GLuint n) { glDeleteTextures(1, &n); }
inline void framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void vertex_array(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void program(GLuint n) { glDeleteProgram(n); }
inline void shader(GLuint n) { glDeleteShader(n); }
inline void sampler(GLuint n) { glDeleteSamplers(1, &n); }
inline void query(GLuint n) { glDeleteQueries(1, &n); }
}  // namespace gl_delete

using GlBuffer = GlObject<gl_delete::buffer>;
using GlTexture = GlObject<gl_delete::texture>;
using GlFramebuffer = GlObject<gl_delete::framebuffer>;
using GlVertexArray = GlObject<gl_delete::vertex_array>;
using GlProgram = GlObject<gl_delete::program>;
using GlShader = GlObject<gl_delete::shader>;
using GlSampler = GlObject<gl_delete::sampler>;
using GlQuery = GlObject<gl_delete::query>;

}  // namespace eclat
