// Multi-draw indirect on llvmpipe (issue 15 item 4: "multi-draw indirect where it helps"): N
// distinct small meshes in one shared vertex and index buffer, one program, drawn three ways:
//
//   BM_Draws/loop_ubo    N glDrawElementsBaseVertex, each after writing its 80-byte object block
//                        into a uniform buffer (glNamedBufferSubData), as the engine's forward
//                        pass does per draw today;
//   BM_Draws/loop_index  N glDrawElementsBaseVertex, each after one glUniform1ui naming its row
//                        of a shader storage buffer that holds every object's block;
//   BM_Draws/mdi         one glMultiDrawElementsIndirect over N commands; each draw finds its
//                        row through its base instance (an instanced attribute with divisor 1,
//                        which needs no GL 4.6 gl_DrawID).
//
// At 1280×720 and at 8×8 (where rasterising costs next to nothing, so what is left is the CPU
// cost of submitting). Each iteration is one frame finished with glFinish; wall time is the
// figure, process CPU (llvmpipe's threads included) beside it. The first iteration of every run
// reads the image back and compares it with the loop_ubo image of the same N and size
// (counter bytes_differing: 0 means all three draw the same frame).
//
// BM_SceneDrawCalls/FILE: how many GL draw calls one default frame of a real scene issues
// (mesh_draw_calls(), every pass: shadow maps, the scene pass), after culling and automatic
// instancing: which scenes have enough distinct draws for multi-draw indirect to matter. Files:
// scenes/showcase.json and the glTF samples under ../shared/gltf-samples (skipped when absent).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "graph/pass_graph_parse.hpp"
#include "platform/graphics_context.hpp"
#include "render/gl_object.hpp"
#include "render/passes/mesh_draw.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::bench {
namespace {

enum class Way { loop_ubo = 0, loop_index = 1, mdi = 2 };

// One object's data, the same bytes in the uniform block and in the storage buffer (std140 and
// std430 agree for a mat4 followed by a vec4).
struct ObjectData {
    glm::mat4 model;
    glm::vec4 color;
};
static_assert(sizeof(ObjectData) == 80);

struct DrawCommand {  // glMultiDrawElementsIndirect's layout
    GLuint count, instance_count, first_index;
    GLint base_vertex;
    GLuint base_instance;
};

struct Vertex {
    glm::vec3 position, normal;
};

constexpr const char* kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uint a_row;  // instanced, divisor 1: the base instance in the mdi way
struct ObjectData { mat4 model; vec4 color; };
layout(std140, binding = 0) uniform Object { ObjectData u_object; };
layout(std430, binding = 0) readonly buffer Objects { ObjectData objects[]; };
layout(std140, binding = 1) uniform Frame { mat4 u_view_projection; };
uniform int u_way;  // 0 loop_ubo, 1 loop_index, 2 mdi
uniform uint u_row;
out vec3 v_normal;
out vec4 v_color;
void main() {
    ObjectData o;
    if (u_way == 0) o = u_object;
    else o = objects[u_way == 1 ? u_row : a_row];
    gl_Position = u_view_projection * (o.model * vec4(a_position, 1.0));
    v_normal = mat3(o.model) * a_normal;
    v_color = o.color;
}
)";

constexpr const char* kFragmentShader = R"(#version 450 core
in vec3 v_normal;
in vec4 v_color;
out vec4 o_color;
void main() {
    float lambert = max(dot(normalize(v_normal), normalize(vec3(0.3, 0.8, 0.5))), 0.0);
    o_color = vec4(v_color.rgb * (0.2 + 0.8 * lambert), 1.0);
}
)";

GLuint compile(GLenum stage, const char* source) {
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::array<char, 4096> log{};
        glGetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
        throw std::runtime_error(std::string("mdi_bench shader: ") + log.data());
    }
    return s;
}

GlProgram link_program() {
    GLuint p = glCreateProgram();
    GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("mdi_bench: the program does not link");
    return GlProgram(p);
}

GlBuffer buffer(std::size_t bytes, const void* data, GLbitfield flags) {
    GLuint n = 0;
    glCreateBuffers(1, &n);
    glNamedBufferStorage(n, static_cast<GLsizeiptr>(bytes), data, flags);
    return GlBuffer(n);
}

// Mesh k: a box whose proportions and corner bevel depend on k (distinct vertex data, 24 to 48
// vertices), so no two draws could be one instanced draw.
void append_mesh(std::size_t k, std::vector<Vertex>& vertices, std::vector<std::uint32_t>& indices, DrawCommand& cmd) {
    const glm::vec3 half(0.3f + 0.2f * static_cast<float>(k % 7) / 7.0f, 0.3f + 0.2f * static_cast<float>(k % 5) / 5.0f,
                         0.3f + 0.2f * static_cast<float>(k % 3) / 3.0f);
    const std::size_t first_vertex = vertices.size();
    cmd.first_index = static_cast<GLuint>(indices.size());
    cmd.base_vertex = static_cast<GLint>(first_vertex);
    const int faces = 6 + static_cast<int>(k % 2) * 6;  // odd meshes draw each face twice, split
    for (int f = 0; f < faces; ++f) {
        const int axis = (f % 6) / 2;
        const float sign = f % 2 ? -1.0f : 1.0f;
        glm::vec3 n(0.0f);
        n[axis] = sign;
        const glm::vec3 u = axis == 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 v = glm::cross(n, u);
        const float shrink = f >= 6 ? 0.5f : 1.0f;  // the second copy is a smaller inset quad
        const auto base = static_cast<std::uint32_t>(vertices.size() - first_vertex);
        for (int c = 0; c < 4; ++c) {
            const float su = (c == 1 || c == 2) ? 1.0f : -1.0f, sv = c >= 2 ? 1.0f : -1.0f;
            const glm::vec3 p = (n * (f >= 6 ? 1.001f : 1.0f) + shrink * (su * u + sv * v)) * half;
            vertices.push_back({p, n});
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + i);
    }
    cmd.count = static_cast<GLuint>(indices.size()) - cmd.first_index;
    cmd.instance_count = 1;
}

struct Setup {
    std::size_t n;
    GlBuffer vertices, indices, rows, objects, object_ubo, frame_ubo, commands;
    GlVertexArray vao;
    std::vector<DrawCommand> draws;
    std::vector<ObjectData> data;

    explicit Setup(std::size_t count) : n(count) {
        std::vector<Vertex> v;
        std::vector<std::uint32_t> idx;
        draws.resize(n);
        data.resize(n);
        // A square grid filling the view; each object its own colour.
        const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
        for (std::size_t k = 0; k < n; ++k) {
            append_mesh(k, v, idx, draws[k]);
            draws[k].base_instance = static_cast<GLuint>(k);
            const float x = (static_cast<float>(k % side) + 0.5f) / static_cast<float>(side) * 2.0f - 1.0f;
            const float y = (static_cast<float>(k / side) + 0.5f) / static_cast<float>(side) * 2.0f - 1.0f;
            const float s = 1.6f / static_cast<float>(side);
            data[k].model = glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(x * 1.7f, y, 0.0f)),
                                                   0.5f + 0.1f * static_cast<float>(k % 11), glm::vec3(0.3f, 1.0f, 0.2f)),
                                       glm::vec3(s));
            data[k].color = glm::vec4(0.2f + 0.8f * static_cast<float>(k % 13) / 13.0f,
                                      0.2f + 0.8f * static_cast<float>(k % 17) / 17.0f,
                                      0.2f + 0.8f * static_cast<float>(k % 19) / 19.0f, 1.0f);
        }
        std::vector<GLuint> row(n);
        for (std::size_t k = 0; k < n; ++k) row[k] = static_cast<GLuint>(k);
        vertices = buffer(v.size() * sizeof(Vertex), v.data(), 0);
        indices = buffer(idx.size() * sizeof(std::uint32_t), idx.data(), 0);
        rows = buffer(row.size() * sizeof(GLuint), row.data(), 0);
        objects = buffer(data.size() * sizeof(ObjectData), data.data(), 0);
        object_ubo = buffer(sizeof(ObjectData), nullptr, GL_DYNAMIC_STORAGE_BIT);
        const glm::mat4 view_projection = glm::perspective(glm::radians(45.0f), 16.0f / 9.0f, 0.1f, 10.0f) *
                                          glm::lookAt(glm::vec3(0, 0, 2.6f), glm::vec3(0), glm::vec3(0, 1, 0));
        frame_ubo = buffer(sizeof(glm::mat4), &view_projection, 0);
        commands = buffer(draws.size() * sizeof(DrawCommand), draws.data(), 0);
        GLuint a = 0;
        glCreateVertexArrays(1, &a);
        vao = GlVertexArray(a);
        glVertexArrayVertexBuffer(a, 0, vertices.get(), 0, sizeof(Vertex));
        glVertexArrayVertexBuffer(a, 1, rows.get(), 0, sizeof(GLuint));
        glVertexArrayBindingDivisor(a, 1, 1);
        glVertexArrayElementBuffer(a, indices.get());
        glEnableVertexArrayAttrib(a, 0);
        glVertexArrayAttribFormat(a, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
        glVertexArrayAttribBinding(a, 0, 0);
        glEnableVertexArrayAttrib(a, 1);
        glVertexArrayAttribFormat(a, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
        glVertexArrayAttribBinding(a, 1, 0);
        glEnableVertexArrayAttrib(a, 2);
        glVertexArrayAttribIFormat(a, 2, 1, GL_UNSIGNED_INT, 0);
        glVertexArrayAttribBinding(a, 2, 1);
    }
};

struct Target {
    glm::ivec2 size;
    GlTexture color, depth;
    GlFramebuffer fbo;

    explicit Target(glm::ivec2 s) : size(s) {
        GLuint n = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &n);
        color = GlTexture(n);
        glTextureStorage2D(n, 1, GL_RGBA8, s.x, s.y);
        glCreateTextures(GL_TEXTURE_2D, 1, &n);
        depth = GlTexture(n);
        glTextureStorage2D(n, 1, GL_DEPTH_COMPONENT24, s.x, s.y);
        glCreateFramebuffers(1, &n);
        fbo = GlFramebuffer(n);
        glNamedFramebufferTexture(n, GL_COLOR_ATTACHMENT0, color.get(), 0);
        glNamedFramebufferTexture(n, GL_DEPTH_ATTACHMENT, depth.get(), 0);
    }

    std::vector<std::uint8_t> read() const {
        std::vector<std::uint8_t> rgba(static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y) * 4);
        glGetTextureImage(color.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgba.size()), rgba.data());
        return rgba;
    }
};

struct Gl {
    std::unique_ptr<HeadlessContext> context = create_headless_context({{64, 64}, false});
    GlProgram program = link_program();
    std::map<std::size_t, std::unique_ptr<Setup>> setups;
    std::map<int, std::unique_ptr<Target>> targets;  // by width
    std::map<std::pair<std::size_t, int>, std::vector<std::uint8_t>> reference;  // loop_ubo's image
};
Gl* g_gl = nullptr;

void draw_frame(Setup& s, const Target& t, Way way, GLint way_location, GLint row_location) {
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
    glViewport(0, 0, t.size.x, t.size.y);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(g_gl->program.get());
    glBindVertexArray(s.vao.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, 1, s.frame_ubo.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, s.object_ubo.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, s.objects.get());
    glUniform1i(way_location, static_cast<GLint>(way));
    auto offset = [](GLuint first_index) {
        return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first_index) * sizeof(std::uint32_t));
    };
    switch (way) {
        case Way::loop_ubo:
            for (std::size_t k = 0; k < s.n; ++k) {
                glNamedBufferSubData(s.object_ubo.get(), 0, sizeof(ObjectData), &s.data[k]);
                const DrawCommand& d = s.draws[k];
                glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(d.count), GL_UNSIGNED_INT, offset(d.first_index),
                                         d.base_vertex);
            }
            break;
        case Way::loop_index:
            for (std::size_t k = 0; k < s.n; ++k) {
                glUniform1ui(row_location, static_cast<GLuint>(k));
                const DrawCommand& d = s.draws[k];
                glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(d.count), GL_UNSIGNED_INT, offset(d.first_index),
                                         d.base_vertex);
            }
            break;
        case Way::mdi:
            glBindBuffer(GL_DRAW_INDIRECT_BUFFER, s.commands.get());
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr, static_cast<GLsizei>(s.n), 0);
            glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
            break;
    }
}

// state.range(0): N; range(1): output width (height = width × 9/16, at least 8); range(2): Way.
void BM_Draws(benchmark::State& state) {
    if (!g_gl) g_gl = new Gl();
    const auto n = static_cast<std::size_t>(state.range(0));
    const int width = static_cast<int>(state.range(1));
    const auto way = static_cast<Way>(state.range(2));
    auto& setup = g_gl->setups[n];
    if (!setup) setup = std::make_unique<Setup>(n);
    auto& target = g_gl->targets[width];
    if (!target) target = std::make_unique<Target>(glm::ivec2(width, std::max(8, width * 9 / 16)));
    const GLint way_location = glGetUniformLocation(g_gl->program.get(), "u_way");
    const GLint row_location = glGetUniformLocation(g_gl->program.get(), "u_row");

    // The reference image: loop_ubo, the engine's way, drawn once per (N, size).
    auto& reference = g_gl->reference[{n, width}];
    if (reference.empty()) {
        draw_frame(*setup, *target, Way::loop_ubo, way_location, row_location);
        reference = target->read();
    }
    draw_frame(*setup, *target, way, way_location, row_location);
    const std::vector<std::uint8_t> image = target->read();
    std::size_t differing = 0;
    for (std::size_t i = 0; i < image.size(); ++i) differing += image[i] != reference[i];

    for (auto _ : state) {
        draw_frame(*setup, *target, way, way_location, row_location);
        glFinish();
    }
    state.counters["draws"] = static_cast<double>(n);
    state.counters["bytes_differing"] = static_cast<double>(differing);
    state.SetLabel(way == Way::loop_ubo ? "loop_ubo" : way == Way::loop_index ? "loop_index" : "mdi");
}

void draws_args(benchmark::internal::Benchmark* b) {
    for (int width : {1280, 8})
        for (int n : {100, 1000, 10000})
            for (int way : {0, 1, 2}) b->Args({n, width, way});
    b->ArgNames({"n", "width", "way"});
}
BENCHMARK(BM_Draws)->Apply(draws_args)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_SceneDrawCalls(benchmark::State& state, const std::filesystem::path& file) {
    if (!std::filesystem::exists(file)) {
        state.SkipWithError(("missing " + file.string()).c_str());
        return;
    }
    if (!g_gl) g_gl = new Gl();
    g_gl->context->resize({1280, 720});
    Scene scene;
    try {
        scene = load_any_scene(file);
    } catch (const Error& e) {
        state.SkipWithError(e.what());
        return;
    }
    Renderer renderer(*g_gl->context, load_pass_graph(scene.pipeline));
    renderer.upload(scene);
    FrameSettings settings;
    settings.view = scene.view;
    renderer.render(scene, settings);  // programs and targets built outside the timing
    glFinish();
    std::uint64_t calls = 0;
    for (auto _ : state) {
        const std::uint64_t before = mesh_draw_calls();
        renderer.render(scene, settings);
        glFinish();
        calls = mesh_draw_calls() - before;
    }
    std::size_t drawn = 0;
    scene.world.view<MeshRenderer>().each([&](Entity, const MeshRenderer&) { ++drawn; });
    state.counters["draw_calls"] = static_cast<double>(calls);
    state.counters["mesh_entities"] = static_cast<double>(drawn);
    state.counters["meshes"] = static_cast<double>(scene.meshes.size());
}

void register_scene_draw_calls() {
    const std::filesystem::path source(ECLAT_SOURCE_DIR);
    const std::filesystem::path samples = source / "../shared/gltf-samples";
    const std::vector<std::pair<std::string, std::filesystem::path>> files = {
        {"showcase", source / "scenes/showcase.json"},
        {"DamagedHelmet", samples / "DamagedHelmet/glTF-Binary/DamagedHelmet.glb"},
        {"FlightHelmet", samples / "FlightHelmet/glTF/FlightHelmet.gltf"},
        {"2CylinderEngine", samples / "2CylinderEngine/glTF-Draco/2CylinderEngine.gltf"},
        {"CornellBox", samples / "CornellBox/glTF-Binary/CornellBox.glb"},
        {"Cubes", samples / "Cubes/glTF-Binary/Cubes.glb"},
        {"SimpleInstancing", samples / "SimpleInstancing/glTF-Binary/SimpleInstancing.glb"},
    };
    for (const auto& [name, file] : files)
        benchmark::RegisterBenchmark(("BM_SceneDrawCalls/" + name).c_str(), BM_SceneDrawCalls, file)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MeasureProcessCPUTime()
            ->Iterations(3);
}

}  // namespace
}  // namespace eclat::bench

int main(int argc, char** argv) {
    // Results must not depend on the machine's GPU; overwrite = 0 so a caller can still choose.
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    eclat::bench::register_scene_draw_calls();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    delete eclat::bench::g_gl;  // GL objects go while the context is still current
    eclat::bench::g_gl = nullptr;
    return 0;
}
