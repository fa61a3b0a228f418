#pragma once
// phong.vert (the vertex stage of the forward, deferred and shadow programs) run over one
// entity's mesh with transform feedback capturing its view-space position and normal per vertex,
// model-view = identity, so what comes back is the deformed (and, with its material bound,
// displaced) mesh in the entity's own space; and the CPU reference of the deformation: the glTF
// formulas applied to the mesh data here, morph (v + Σ w_k Δ_k), then skin (Σ weight_i ×
// joint_matrix_i), normals through the inverse transpose. Shared by deform_test.cpp (skinning and
// morph targets) and animated_paths_test.cpp (displacement on a posed mesh).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "render/frame/object_block.hpp"
#include "render/frame/shader_interface.hpp"
#include "render/gpu_scene.hpp"
#include "render/shader_source.hpp"
#include "render_fixture.hpp"
#include "scene/animation.hpp"

namespace eclat::test {

struct Captured {
    std::vector<glm::vec3> positions, normals;
};

// phong.vert alone, linked with transform feedback of v_position and v_normal.
inline GlProgram capture_program() {
    ShaderSource source = assemble_shader(shader_directory() / "phong.vert", {});
    GlShader shader(glCreateShader(GL_VERTEX_SHADER));
    const char* text = source.text.c_str();
    glShaderSource(shader.get(), 1, &text, nullptr);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    EXPECT_EQ(ok, GL_TRUE);
    GlProgram program(glCreateProgram());
    glAttachShader(program.get(), shader.get());
    const char* varyings[] = {"v_position", "v_normal"};
    glTransformFeedbackVaryings(program.get(), 2, varyings, GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(program.get());
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    EXPECT_EQ(ok, GL_TRUE);
    return program;
}

// Runs phong.vert over every vertex of `entity`'s mesh as the renderer would bind it. With
// `with_material` the Object block is the entity's material packed as mesh_draw packs it (maps,
// height scale and offset, displacement mode) and its maps are bound, so a height map displaces;
// without it the block holds the identity transforms and the deformation only.
inline Captured run_on_gpu(const Scene& scene, Entity entity, bool with_material = false) {
    shared_renderer();  // the headless context
    static GlProgram program = capture_program();
    GpuScene gpu;
    gpu.upload(scene, nullptr, {});
    const MeshRenderer& r = scene.world.get<MeshRenderer>(entity);
    const GpuMesh& mesh = gpu.mesh(r.mesh);
    const std::size_t n = static_cast<std::size_t>(mesh.vertex_count);

    FrameBlock frame{};
    frame.view = frame.projection = glm::mat4(1.0f);
    ObjectBlock object{};
    object.model_view = object.normal_matrix = glm::mat4(1.0f);
    if (with_material) {
        const Material& material = scene.materials[r.material];
        const ObjectDraw draw = pack_object_block(material, glm::mat4(1.0f), frame_map_switches(scene.maps, MapToggles{}),
                                                  scene.displacement, false);
        object = draw.block;
        for (int k = 0; k < kMapCount; ++k) {
            if (!draw.bound[static_cast<std::size_t>(k)]) continue;
            const TextureSlot& slot = material.maps[k];
            const GLuint unit = kUnitBaseColor + static_cast<GLuint>(k);
            glBindTextureUnit(unit, gpu.texture(scene, slot, is_color_map(static_cast<MapKind>(k))));
            glBindSampler(unit, gpu.sampler(slot));
        }
    }
    object.deform = gpu.bind_deformation(scene, entity, r.mesh);
    GLuint ubo[2];
    glCreateBuffers(2, ubo);
    glNamedBufferData(ubo[0], sizeof(frame), &frame, GL_STATIC_DRAW);
    glNamedBufferData(ubo[1], sizeof(object), &object, GL_STATIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, ubo[0]);
    glBindBufferBase(GL_UNIFORM_BUFFER, kObjectBlockBinding, ubo[1]);
    GLuint out = 0;
    glCreateBuffers(1, &out);
    glNamedBufferData(out, static_cast<GLsizeiptr>(n * 6 * sizeof(float)), nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out);

    // Drawing needs a complete framebuffer even with rasterisation discarded (a surfaceless
    // context's default one is not).
    GLuint fbo = 0, colour = 0;
    glCreateRenderbuffers(1, &colour);
    glNamedRenderbufferStorage(colour, GL_RGBA8, 1, 1);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glUseProgram(program.get());
    glBindVertexArray(mesh.vao.get());
    glVertexArrayVertexBuffer(mesh.vao.get(), attribute::instance_binding, gpu.identity_instance(), 0, sizeof(glm::mat4));
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    std::vector<float> data(n * 6);
    glGetNamedBufferSubData(out, 0, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &colour);
    glDeleteBuffers(1, &out);
    glDeleteBuffers(2, ubo);
    for (int k = 0; k < kMapCount; ++k) {
        glBindTextureUnit(kUnitBaseColor + static_cast<GLuint>(k), 0);
        glBindSampler(kUnitBaseColor + static_cast<GLuint>(k), 0);
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    Captured c;
    for (std::size_t i = 0; i < n; ++i) {
        c.positions.emplace_back(data[i * 6], data[i * 6 + 1], data[i * 6 + 2]);
        c.normals.emplace_back(data[i * 6 + 3], data[i * 6 + 4], data[i * 6 + 5]);
    }
    return c;
}

// The entity's skin matrix at vertex v (Σ weight × joint matrix over its eight influences).
inline glm::mat4 skin_matrix(const MeshData& m, const Skin& skin, std::size_t v) {
    glm::mat4 s(0.0f);
    for (int k = 0; k < 4; ++k) {
        s += m.weights0[v][k] * skin.joint_matrices[m.joints0[v][k]];
        if (!m.joints1.empty()) s += m.weights1[v][k] * skin.joint_matrices[m.joints1[v][k]];
    }
    return s;
}

inline Captured run_on_cpu(const Scene& scene, Entity entity) {
    const MeshData& m = scene.meshes[scene.world.get<MeshRenderer>(entity).mesh];
    const Skin* skin = scene.world.try_get<Skin>(entity);
    const MorphWeights* morph = scene.world.try_get<MorphWeights>(entity);
    Captured c;
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        glm::vec3 p = m.positions[v], n = m.normals[v];
        if (morph)
            for (std::size_t t = 0; t < m.morph_targets.size(); ++t) {
                const MorphTarget& target = m.morph_targets[t];
                if (!target.positions.empty()) p += morph->weights[t] * target.positions[v];
                if (!target.normals.empty()) n += morph->weights[t] * target.normals[v];
            }
        if (skin) {
            const glm::mat4 s = skin_matrix(m, *skin, v);
            p = glm::vec3(s * glm::vec4(p, 1.0f));
            n = glm::transpose(glm::inverse(glm::mat3(s))) * n;
        }
        c.positions.push_back(p);
        c.normals.push_back(glm::normalize(n));
    }
    return c;
}

// Largest distance GPU − CPU over all vertices, as a fraction of the mesh's size; and the
// largest normal difference.
inline void expect_same(const Captured& gpu, const Captured& cpu, float size, const std::string& what) {
    ASSERT_EQ(gpu.positions.size(), cpu.positions.size()) << what;
    float worst_p = 0.0f, worst_n = 0.0f;
    for (std::size_t i = 0; i < gpu.positions.size(); ++i) {
        worst_p = std::max(worst_p, glm::length(gpu.positions[i] - cpu.positions[i]));
        worst_n = std::max(worst_n, glm::length(gpu.normals[i] - cpu.normals[i]));
    }
    EXPECT_LT(worst_p, 1e-4f * size) << what << ": positions differ by up to " << worst_p << " (mesh size " << size << ")";
    EXPECT_LT(worst_n, 1e-3f) << what << ": normals differ by up to " << worst_n;
}

}  // namespace eclat::test
