// The floor for BM_SteadyFramePhong: scenes/lab/phong.json drawn by hand with plain GL, no pass
// graph, no ECS, no scene file, the simplest correct program: one pass into an sRGB8 target
// with depth (GL_SRGB8_ALPHA8 + depth24, GL_FRAMEBUFFER_SRGB: the hardware encodes), no float
// target and no tone-map pass, as three.js draws into its canvas. Same phong shaders (built
// with build_program), same std140 blocks refilled every frame, same sphere and texture. Setup
// reuses engine helpers (make_uv_sphere, load_image, build_mip_chain, build_program); only the
// per-frame path is raw GL, and that is what engine / baseline compares. The first run checks
// the image against the engine's (counters bytes_differing_from_engine and
// max_difference_from_engine: the driver's sRGB encode may round a value 1/255 away from the
// engine's exact one; more than 1 means the two draw different frames).
#include <algorithm>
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
#include "render/frame/shader_variant.hpp"

namespace eclat::bench {
namespace {

// Only what phong.vert reads (ATTR_POSITION..ATTR_UV1); the engine's vertex also has a colour.
struct Vertex {
    glm::vec3 position, normal;
    glm::vec4 tangent;
    glm::vec2 uv0, uv1;
};

// phong.json's blocks: camera, ambient, material and light copied from the scene file.
struct PhongBlocks {
    FrameBlock frame{};
    ObjectBlock object{};
};

PhongBlocks phong_blocks() {
    PhongBlocks b;
    FrameBlock& frame = b.frame;
    ObjectBlock& object = b.object;
    frame.view = glm::lookAt(glm::vec3(0, 0, 3.2f), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.projection = glm::perspective(glm::radians(45.0f), 1280.0f / 720.0f, 0.05f, 100.0f);
    frame.ambient = glm::vec4(1.0f);
    frame.params = glm::ivec4(0, 1, 0, 0);  // lit, one light, colour (not data) view
    frame.viewport = glm::vec4(kFrameSize, 8.0f, 0.06f);
    // White, w = 0: scene-file point lights do not fall off.
    frame.lights[0] = {glm::vec4(glm::vec3(frame.view * glm::vec4(2.5f, 2.0f, 3.0f, 1.0f)), 1.0f),
                       glm::vec4(1.0f, 1.0f, 1.0f, 0.0f)};
    object.model_view = frame.view;
    object.normal_matrix = glm::mat4(glm::inverseTranspose(glm::mat3(object.model_view)));
    object.base_color_factor = glm::vec4(1.0f);
    object.phong = {0.08f, 0.9f, 0.4f, 32.0f};
    for (int k = 0; k < kMapCount; ++k) {  // identity UV transforms (no KHR_texture_transform)
        object.maps[k].uv_transform[0] = glm::vec4(1, 0, 0, 0);
        object.maps[k].uv_transform[1] = glm::vec4(0, 1, 0, 0);
    }
    object.maps[0].state = glm::ivec4(1, 0, 0, 0);  // base colour only, UV set 0; displacement off
    return b;
}

struct MinimalGl {
    GlTexture color, depth, base_color;
    GlFramebuffer fbo;
    GlBuffer vertices, indices, frame_ubo, object_ubo;
    GlVertexArray mesh_vao;
    GlProgram phong;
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

        color = texture(GL_SRGB8_ALPHA8, kFrameSize, 1);
        depth = texture(GL_DEPTH_COMPONENT24, kFrameSize, 1);
        glCreateFramebuffers(1, &n);
        fbo = GlFramebuffer(n);
        glNamedFramebufferTexture(n, GL_COLOR_ATTACHMENT0, color.get(), 0);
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
        // phong.frag writes linear colour; the sRGB target clamps it to [0, 1] and encodes it,
        // which is the engine's default display transform (0 stops, tone mapper "none"). The
        // program is the shader variant the engine draws phong.json with (its maps, light and the
        // lit view as constants): the all-features program runs every branch on llvmpipe and
        // would be no floor.
        const PhongBlocks blocks = phong_blocks();
        const VariantParts parts{.object = true, .lights = true, .view = true, .display = false};
        phong = build_program(
            {"phong", "phong.vert", "", "", "", "phong.frag",
             variant_defines(reduce_variant(object_variant(blocks.object) | frame_variant(blocks.frame), parts))});
    }

    // One frame of phong.json, its blocks refilled as the engine refills them each frame.
    void draw() {
        const PhongBlocks blocks = phong_blocks();
        const FrameBlock& frame = blocks.frame;
        const ObjectBlock& object = blocks.object;
        glNamedBufferSubData(frame_ubo.get(), 0, sizeof frame, &frame);
        glNamedBufferSubData(object_ubo.get(), 0, sizeof object, &object);
        glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, frame_ubo.get());
        glBindBufferBase(GL_UNIFORM_BUFFER, kObjectBlockBinding, object_ubo.get());

        glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
        glEnable(GL_FRAMEBUFFER_SRGB);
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
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
};

std::vector<std::uint8_t> read_bottom_up(GLuint framebuffer) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(kFrameSize.x) * kFrameSize.y * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kFrameSize.x, kFrameSize.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

struct Agreement {
    std::size_t bytes_differing = 0;  // 0 = the same frame drawn
    int max_difference = 0;           // in 1/255
};

// The baseline's image against the engine's.
Agreement compare_with_engine(MinimalGl& gl, const OutputTarget& output) {
    EngineScene& s = engine_scene("scenes/lab/phong.json");
    s.renderer->render(s.scene, frame_settings(s.scene));
    std::vector<std::uint8_t> engine = read_bottom_up(output.framebuffer);
    gl.draw();
    std::vector<std::uint8_t> ours = read_bottom_up(gl.fbo.get());
    Agreement a;
    for (std::size_t i = 0; i < ours.size(); ++i) {
        a.bytes_differing += ours[i] != engine[i];
        a.max_difference = std::max(a.max_difference, std::abs(int(ours[i]) - int(engine[i])));
    }
    if (const char* dump = std::getenv("ECLAT_BENCH_DUMP")) {  // both images, bottom row first, to compare by eye
        save_image_rgba8(std::string(dump) + "-engine.png", output.size.x, output.size.y, engine);
        save_image_rgba8(std::string(dump) + "-baseline.png", output.size.x, output.size.y, ours);
    }
    return a;
}

void BM_SteadyFrameMinimalGL(benchmark::State& state) {
    const OutputTarget output = engine_output().output();
    MinimalGl gl;
    static const Agreement agreement = compare_with_engine(gl, output);
    // llvmpipe JIT-compiles shader variants at the first draw of a state; keep that untimed.
    gl.draw();
    glFinish();
    for (auto _ : state) {
        gl.draw();
        glFinish();
    }
    state.counters["bytes_differing_from_engine"] = static_cast<double>(agreement.bytes_differing);
    state.counters["max_difference_from_engine"] = static_cast<double>(agreement.max_difference);
}
BENCHMARK(BM_SteadyFrameMinimalGL)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The ratio itself, measured paired: engine frame and baseline frame alternate, so a neighbour
// stealing CPU (2 cores, shared with llvmpipe's threads) slows both sides alike instead of
// whichever benchmark happened to run at the time. Target: ratio <= 1.05 (the engine's frame
// takes its direct path, graph/direct_path.hpp; the baseline is one pass into sRGB8).
void BM_EngineOverMinimalGL(benchmark::State& state) {
    EngineScene& s = engine_scene("scenes/lab/phong.json");
    const FrameSettings settings = frame_settings(s.scene);
    MinimalGl gl;
    gl.draw();
    glFinish();
    time_paired(
        state, "engine", [&] { s.renderer->render(s.scene, settings); }, "baseline", [&] { gl.draw(); });
}
BENCHMARK(BM_EngineOverMinimalGL)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace eclat::bench
