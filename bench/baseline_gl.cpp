// The floor for BM_SteadyFramePhong: scenes/lab/phong.json drawn by hand with plain GL, no pass
// graph, no ECS, no scene file. Same shaders (built with build_program), same std140 blocks
// refilled every frame, same targets (rgba16f + depth24, then the sRGB-encoding fullscreen pass
// into the context's RGBA8 output), same sphere and texture. Setup reuses engine helpers
// (make_uv_sphere, load_image, build_mip_chain, build_program); only the per-frame path is raw
// GL, and that is what engine / baseline compares. The first run checks the image equals the
// engine's (counter bytes_differing_from_engine, 0 = the same frame).
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "assets/image.hpp"
#include "assets/mipmaps.hpp"
#include "assets/shapes.hpp"
#include "bench_common.hpp"
#include "render/gl_object.hpp"
#include "render/program.hpp"
#include "render/frame/shader_interface.hpp"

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
        auto texture = [](GLenum format, glm::ivec2 size, int levels) {
            GLuint n = 0;
            glCreateTextures(GL_TEXTURE_2D, 1, &n);
            glTextureStorage2D(n, levels, format, size.x, size.y);
            return GlTexture(n);
        };
        auto buffer = [](std::size_t bytes, const void* data, GLbitfield flags) {
            GLuint n = 0;
            glCreateBuffers(1, &n);
            glNamedBufferStorage(n, static_cast<GLsizeiptr>(bytes), data, flags);
            return GlBuffer(n);
        };
        GLuint n = 0;

        hdr = texture(GL_RGBA16F, kFrameSize, 1);
        glTextureParameteri(hdr.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(hdr.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        depth = texture(GL_DEPTH_COMPONENT24, kFrameSize, 1);
        glCreateFramebuffers(1, &n);
        hdr_fbo = GlFramebuffer(n);
        glNamedFramebufferTexture(n, GL_COLOR_ATTACHMENT0, hdr.get(), 0);
        glNamedFramebufferTexture(n, GL_DEPTH_ATTACHMENT, depth.get(), 0);

        MeshData sphere = make_uv_sphere(128, 64);
        std::vector<Vertex> v(sphere.vertex_count());
        for (std::size_t i = 0; i < v.size(); ++i)
            v[i] = {sphere.positions[i], sphere.normals[i], sphere.tangents[i], sphere.uv0[i], sphere.uv0[i]};
        vertices = buffer(v.size() * sizeof(Vertex), v.data(), 0);
        indices = buffer(sphere.indices.size() * sizeof(std::uint32_t), sphere.indices.data(), 0);
        index_count = static_cast<GLsizei>(sphere.indices.size());
        glCreateVertexArrays(1, &n);
        mesh_vao = GlVertexArray(n);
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
        glCreateVertexArrays(1, &n);
        empty_vao = GlVertexArray(n);

        // Mips built on the CPU as the engine does (llvmpipe's glGenerateMipmap is slow and
        // rounds differently, which would make the two images differ).
        // No vertex colour stream: the generic value of attribute 5 stands in, white.
        glVertexAttrib4f(5, 1.0f, 1.0f, 1.0f, 1.0f);
        ImageData image = load_image(source_path("assets/textures/rock/basecolor.png"));
        std::vector<ImageData> mips = build_mip_chain(image, true);
        mips.insert(mips.begin(), std::move(image));
        base_color = texture(GL_SRGB8_ALPHA8, {mips[0].width, mips[0].height}, static_cast<int>(mips.size()));
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (std::size_t i = 0; i < mips.size(); ++i)
            glTextureSubImage2D(base_color.get(), static_cast<GLint>(i), 0, 0, mips[i].width, mips[i].height, GL_RGBA,
                                GL_UNSIGNED_BYTE, mips[i].pixels.data());
        glTextureParameteri(base_color.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTextureParameteri(base_color.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);

        frame_ubo = buffer(sizeof(FrameBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
        object_ubo = buffer(sizeof(ObjectBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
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
        // White, w = 0: scene-file point lights do not fall off.
        frame.lights[0] = {glm::vec4(glm::vec3(frame.view * glm::vec4(2.5f, 2.0f, 3.0f, 1.0f)), 1.0f),
                           glm::vec4(1.0f, 1.0f, 1.0f, 0.0f)};
        ObjectBlock object{};
        object.model_view = frame.view;
        object.normal_matrix = glm::mat4(glm::inverseTranspose(glm::mat3(object.model_view)));
        object.base_color_factor = glm::vec4(1.0f);
        object.phong = {0.08f, 0.9f, 0.4f, 32.0f};
        for (int k = 0; k < kMapCount; ++k) {  // identity UV transforms (no KHR_texture_transform)
            object.maps[k].uv_transform[0] = glm::vec4(1, 0, 0, 0);
            object.maps[k].uv_transform[1] = glm::vec4(0, 1, 0, 0);
        }
        object.maps[0].state = glm::ivec4(1, 0, 0, 0);  // base colour only, UV set 0; displacement off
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
    if (const char* dump = std::getenv("ECLAT_BENCH_DUMP")) {  // both images, bottom row first, to compare by eye
        save_image_rgba8(std::string(dump) + "-engine.png", output.size.x, output.size.y, engine);
        save_image_rgba8(std::string(dump) + "-baseline.png", output.size.x, output.size.y, ours);
    }
    return differ;
}

void BM_SteadyFrameMinimalGL(benchmark::State& state) {
    const OutputTarget output = context().output();
    MinimalGl gl;
    static const std::size_t differ = bytes_differing_from_engine(gl, output);
    // llvmpipe JIT-compiles shader variants at the first draw of a state; keep that untimed.
    gl.draw(output);
    glFinish();
    for (auto _ : state) {
        gl.draw(output);
        glFinish();
    }
    state.counters["bytes_differing_from_engine"] = static_cast<double>(differ);
}
BENCHMARK(BM_SteadyFrameMinimalGL)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The ratio itself, measured paired: engine frame and baseline frame alternate, so a neighbour
// stealing CPU (2 cores, shared with llvmpipe's threads) slows both sides alike instead of
// whichever benchmark happened to run at the time. Target: ratio <= 1.05.
void BM_EngineOverMinimalGL(benchmark::State& state) {
    using Clock = std::chrono::steady_clock;
    const OutputTarget output = context().output();
    EngineScene& s = engine_scene("scenes/lab/phong.json");
    const FrameSettings settings = frame_settings(s.scene);
    MinimalGl gl;
    gl.draw(output);
    glFinish();
    double engine_s = 0, baseline_s = 0;
    for (auto _ : state) {
        auto t0 = Clock::now();
        s.renderer->render(s.scene, settings);
        glFinish();
        auto t1 = Clock::now();
        gl.draw(output);
        glFinish();
        auto t2 = Clock::now();
        engine_s += std::chrono::duration<double>(t1 - t0).count();
        baseline_s += std::chrono::duration<double>(t2 - t1).count();
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["engine_ms"] = engine_s * 1e3 / n;
    state.counters["baseline_ms"] = baseline_s * 1e3 / n;
    state.counters["ratio"] = engine_s / baseline_s;
}
BENCHMARK(BM_EngineOverMinimalGL)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace eclat::bench
