// The floor for BM_SteadyFramePhong: scenes/lab/phong.json drawn by hand with plain GL, no pass
// graph, no ECS, no scene file. Same shaders (built with build_program), same std140 blocks
// refilled every frame, same targets (rgba16f + depth24, then the sRGB-encoding fullscreen pass
// into the context's RGBA8 output), same sphere and texture. Setup reuses engine helpers
// (make_uv_sphere, load_image, build_program); only the per-frame path is raw GL, and that is
// what engine / baseline compares. The first run checks the image equals the engine's.
#include <cmath>
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "assets/image.hpp"
#include "assets/shapes.hpp"
#include "bench_common.hpp"
#include "render/gl_object.hpp"
#include "render/program.hpp"
#include "render/shader_interface.hpp"

namespace eclat::bench {
namespace {

// Only what phong.vert reads (ATTR_POSITION..ATTR_UV1); the engine's vertex also has a colour.
struct Vertex {
    glm::vec3 position, normal;
    glm::vec4 tangent;
    glm::vec2 uv0, uv1;
};

struct MinimalGl {
    GlTexture hdr, depth, base_color;
    GlFramebuffer hdr_fbo;
    GlBuffer vertices, indices, frame_ubo, object_ubo;
    GlVertexArray mesh_vao, empty_vao;
    GlProgram phong, tonemap;
    GLsizei index_count = 0;

    MinimalGl() {
        const glm::ivec2 size = kFrameSize;
        GLuint n = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &n), hdr = GlTexture(n);
        glTextureStorage2D(n, 1, GL_RGBA16F, size.x, size.y);
        glTextureParameteri(n, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(n, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glCreateTextures(GL_TEXTURE_2D, 1, &n), depth = GlTexture(n);
        glTextureStorage2D(n, 1, GL_DEPTH_COMPONENT24, size.x, size.y);
        glCreateFramebuffers(1, &n), hdr_fbo = GlFramebuffer(n);
        glNamedFramebufferTexture(n, GL_COLOR_ATTACHMENT0, hdr.get(), 0);
        glNamedFramebufferTexture(n, GL_DEPTH_ATTACHMENT, depth.get(), 0);

        MeshData sphere = make_uv_sphere(128, 64);
        std::vector<Vertex> v(sphere.vertex_count());
        for (std::size_t i = 0; i < v.size(); ++i)
            v[i] = {sphere.positions[i], sphere.normals[i], sphere.tangents[i], sphere.uv0[i], sphere.uv0[i]};
        glCreateBuffers(1, &n), vertices = GlBuffer(n);
        glNamedBufferStorage(n, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), 0);
        glCreateBuffers(1, &n), indices = GlBuffer(n);
        glNamedBufferStorage(n, static_cast<GLsizeiptr>(sphere.indices.size() * 4), sphere.indices.data(), 0);
        index_count = static_cast<GLsizei>(sphere.indices.size());
        glCreateVertexArrays(1, &n), mesh_vao = GlVertexArray(n);
        glVertexArrayVertexBuffer(n, 0, vertices.get(), 0, sizeof(Vertex));
        glVertexArrayElementBuffer(n, indices.get());
        const GLint components[] = {3, 3, 4, 2, 2};
        const GLuint offsets[] = {offsetof(Vertex, position), offsetof(Vertex, normal), offsetof(Vertex, tangent),
                                  offsetof(Vertex, uv0), offsetof(Vertex, uv1)};
        for (GLuint a = 0; a < 5; ++a) {
            glEnableVertexArrayAttrib(n, a);
            glVertexArrayAttribFormat(n, a, components[a], GL_FLOAT, GL_FALSE, offsets[a]);
            glVertexArrayAttribBinding(n, a, 0);
        }
        glCreateVertexArrays(1, &n), empty_vao = GlVertexArray(n);

        ImageData image = load_image(source_path("assets/textures/rock/basecolor.png"));
        const int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(image.width, image.height))));
        glCreateTextures(GL_TEXTURE_2D, 1, &n), base_color = GlTexture(n);
        glTextureStorage2D(n, levels, GL_SRGB8_ALPHA8, image.width, image.height);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage2D(n, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
        glGenerateTextureMipmap(n);
        glTextureParameteri(n, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTextureParameteri(n, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

        for (GlBuffer* b : {&frame_ubo, &object_ubo}) {
            glCreateBuffers(1, &n), *b = GlBuffer(n);
            glNamedBufferStorage(n, b == &frame_ubo ? sizeof(FrameBlock) : sizeof(ObjectBlock), nullptr,
                                 GL_DYNAMIC_STORAGE_BIT);
        }
        phong = build_program({"phong", "phong.vert", "", "", "", "phong.frag", {}});
        tonemap = build_program({"tonemap", "fullscreen.vert", "", "", "", "tonemap.frag", {}});
    }

    // One frame of phong.json: camera, ambient, material and light copied from the scene file.
    void draw(const OutputTarget& output) {
        FrameBlock frame{};
        frame.view = glm::lookAt(glm::vec3(0, 0, 3.2f), glm::vec3(0), glm::vec3(0, 1, 0));
        frame.projection = glm::perspective(glm::radians(45.0f), 1280.0f / 720.0f, 0.05f, 100.0f);
        frame.ambient = glm::vec4(1.0f);
        frame.params = glm::ivec4(0, 1, 0, 0);  // lit, one light, colour (not data) view
        frame.viewport = glm::vec4(kFrameSize, 8.0f, 0.06f);
        frame.lights[0] = {glm::vec4(glm::vec3(frame.view * glm::vec4(2.5f, 2.0f, 3.0f, 1.0f)), 1.0f), glm::vec4(1.0f)};
        ObjectBlock object{};
        object.model_view = frame.view;
        object.normal_matrix = glm::mat4(glm::inverseTranspose(glm::mat3(object.model_view)));
        object.base_color_factor = glm::vec4(1.0f);
        object.phong = {0.08f, 0.9f, 0.4f, 32.0f};
        object.maps = glm::ivec4(1, 0, 0, 0);  // base colour only; uv sets 0, displacement off
        glNamedBufferSubData(frame_ubo.get(), 0, sizeof frame, &frame);
        glNamedBufferSubData(object_ubo.get(), 0, sizeof object, &object);
        glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, frame_ubo.get());
        glBindBufferBase(GL_UNIFORM_BUFFER, kObjectBlockBinding, object_ubo.get());

        glBindFramebuffer(GL_FRAMEBUFFER, hdr_fbo.get());
        glViewport(0, 0, kFrameSize.x, kFrameSize.y);
        glEnable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glClearColor(0, 0, 0, 1);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(phong.get());
        glBindTextureUnit(kUnitBaseColor, base_color.get());
        glBindVertexArray(mesh_vao.get());
        glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);

        glBindFramebuffer(GL_FRAMEBUFFER, output.framebuffer);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glUseProgram(tonemap.get());
        glBindTextureUnit(kUnitPassInput0, hdr.get());
        glBindVertexArray(empty_vao.get());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
};

std::vector<std::uint8_t> read_output_bottom_up(const OutputTarget& output) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(output.size.x) * output.size.y * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, output.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, output.size.x, output.size.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

// Bytes that differ between the baseline's image and the engine's (0 = the same frame drawn).
std::size_t bytes_differing_from_engine(MinimalGl& gl, const OutputTarget& output) {
    EngineScene& s = engine_scene("scenes/lab/phong.json");
    s.renderer->render(s.scene, frame_settings(s.scene));
    std::vector<std::uint8_t> engine = read_output_bottom_up(output);
    gl.draw(output);
    std::vector<std::uint8_t> ours = read_output_bottom_up(output);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) differ += ours[i] != engine[i];
    return differ;
}

void BM_SteadyFrameMinimalGL(benchmark::State& state) {
    HeadlessContext& ctx = context();
    const OutputTarget output = ctx.output();
    MinimalGl gl;
    static const std::size_t differ = bytes_differing_from_engine(gl, output);
    // llvmpipe JIT-compiles shader variants at the first draw of a state; keep that untimed.
    gl.draw(output);
    glFinish();
    for (auto _ : state) {
        gl.draw(output);
        glFinish();
    }
    state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["bytes_differing_from_engine"] = static_cast<double>(differ);
}
BENCHMARK(BM_SteadyFrameMinimalGL)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5)->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace eclat::bench
