#include "render/gpu_mesh.hpp"

#include <cstddef>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace eclat {

namespace {
// Missing optional streams get neutral values, so one vertex layout serves every mesh.
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec4 tangent;
    glm::vec2 uv0;
    glm::vec2 uv1;
    glm::vec4 color;
    glm::vec3 displacement_normal;  // normal averaged over coincident positions (MeshData)
};
struct SkinVertex {
    glm::u16vec4 joints0;
    glm::u16vec4 joints1;
    glm::vec4 weights0;
    glm::vec4 weights1;
};

void upload_deformation(const MeshData& mesh, GpuMesh& gpu) {
    const std::size_t n = mesh.vertex_count();
    const GLuint vao = gpu.vao.get();
    GLuint name = 0;
    if (mesh.skinned()) {
        std::vector<SkinVertex> skin(n);
        gpu.eight_influences = !mesh.joints1.empty();
        for (std::size_t i = 0; i < n; ++i) {
            skin[i].joints0 = mesh.joints0[i];
            skin[i].weights0 = mesh.weights0[i];
            skin[i].joints1 = gpu.eight_influences ? mesh.joints1[i] : glm::u16vec4(0);
            skin[i].weights1 = gpu.eight_influences ? mesh.weights1[i] : glm::vec4(0.0f);
        }
        glCreateBuffers(1, &name);
        gpu.skin = GlBuffer(name);
        glNamedBufferStorage(name, static_cast<GLsizeiptr>(n * sizeof(SkinVertex)), skin.data(), 0);
        glVertexArrayVertexBuffer(vao, attribute::skin_binding, name, 0, sizeof(SkinVertex));
        auto joints = [&](GLuint location, std::size_t offset) {
            glEnableVertexArrayAttrib(vao, location);
            glVertexArrayAttribIFormat(vao, location, 4, GL_UNSIGNED_SHORT, static_cast<GLuint>(offset));
            glVertexArrayAttribBinding(vao, location, attribute::skin_binding);
        };
        auto weights = [&](GLuint location, std::size_t offset) {
            glEnableVertexArrayAttrib(vao, location);
            glVertexArrayAttribFormat(vao, location, 4, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
            glVertexArrayAttribBinding(vao, location, attribute::skin_binding);
        };
        joints(attribute::joints0, offsetof(SkinVertex, joints0));
        joints(attribute::joints1, offsetof(SkinVertex, joints1));
        weights(attribute::weights0, offsetof(SkinVertex, weights0));
        weights(attribute::weights1, offsetof(SkinVertex, weights1));
    }
    if (!mesh.morph_targets.empty() && n > 0) {
        const std::size_t targets = mesh.morph_targets.size();
        GLint max_texels = 0;
        glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
        if (targets * 3 * n > static_cast<std::size_t>(max_texels))
            throw Error("a mesh's " + std::to_string(targets) + " morph targets × " + std::to_string(n) +
                        " vertices exceed the GPU's buffer texture size (" + std::to_string(max_texels) + " texels)");
        std::vector<glm::vec4> deltas(targets * 3 * n, glm::vec4(0.0f));
        for (std::size_t t = 0; t < targets; ++t) {
            const MorphTarget& m = mesh.morph_targets[t];
            const std::vector<glm::vec3>* streams[3] = {&m.positions, &m.normals, &m.tangents};
            for (std::size_t k = 0; k < 3; ++k)
                for (std::size_t v = 0; v < streams[k]->size(); ++v)
                    deltas[(t * 3 + k) * n + v] = glm::vec4((*streams[k])[v], 0.0f);
        }
        glCreateBuffers(1, &name);
        gpu.morph = GlBuffer(name);
        glNamedBufferStorage(name, static_cast<GLsizeiptr>(deltas.size() * sizeof(glm::vec4)), deltas.data(), 0);
        glCreateTextures(GL_TEXTURE_BUFFER, 1, &name);
        gpu.morph_texture = GlTexture(name);
        glTextureBuffer(name, GL_RGBA32F, gpu.morph.get());
        gpu.morph_targets = static_cast<GLsizei>(targets);
    }
}

}  // namespace

GpuMesh upload_mesh(const MeshData& mesh) {
    validate(mesh);
    const std::size_t n = mesh.vertex_count();
    const auto size = static_cast<GLsizeiptr>(n * sizeof(Vertex));
    // Computed here when the loader left them out, so every mesh displaces without cracks.
    std::vector<glm::vec3> computed;
    if (mesh.displacement_normals.empty()) computed = displacement_normals(mesh);
    const std::vector<glm::vec3>& displacement = mesh.displacement_normals.empty() ? computed : mesh.displacement_normals;

    GpuMesh gpu;
    GLuint name = 0;
    glCreateBuffers(1, &name);
    gpu.vertices = GlBuffer(name);
    // Interleaved straight into the buffer's own storage, mapped: no staging array of 72 bytes
    // per vertex to allocate, fault in and have GL copy again.
    glNamedBufferStorage(name, size, nullptr, GL_MAP_WRITE_BIT);
    if (n > 0) {
        auto* out = static_cast<Vertex*>(glMapNamedBufferRange(name, 0, size, GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
        if (!out) throw Error("cannot map a vertex buffer of " + std::to_string(size) + " bytes (out of memory?)");
        for (std::size_t i = 0; i < n; ++i) {
            Vertex v;
            v.position = mesh.positions[i];
            v.normal = mesh.normals.empty() ? glm::vec3(0, 0, 1) : mesh.normals[i];
            v.tangent = mesh.tangents.empty() ? glm::vec4(1, 0, 0, 1) : mesh.tangents[i];
            v.uv0 = mesh.uv0.empty() ? glm::vec2(0) : mesh.uv0[i];
            v.uv1 = mesh.uv1.empty() ? v.uv0 : mesh.uv1[i];
            v.color = mesh.colors.empty() ? glm::vec4(1) : mesh.colors[i];
            v.displacement_normal = displacement.empty() ? v.normal : displacement[i];
            out[i] = v;  // whole vertices only: mapped memory may be write-combined
        }
        if (!glUnmapNamedBuffer(name)) throw Error("a vertex buffer's contents were lost while mapped; try again");
    }
    glCreateBuffers(1, &name);
    gpu.indices = GlBuffer(name);
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(), 0);
    gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
    gpu.vertex_count = static_cast<GLsizei>(n);

    glCreateVertexArrays(1, &name);
    gpu.vao = GlVertexArray(name);
    glVertexArrayVertexBuffer(name, 0, gpu.vertices.get(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(name, gpu.indices.get());
    auto attrib = [&](GLuint location, GLint components, std::size_t offset) {
        glEnableVertexArrayAttrib(name, location);
        glVertexArrayAttribFormat(name, location, components, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
        glVertexArrayAttribBinding(name, location, 0);
    };
    attrib(attribute::position, 3, offsetof(Vertex, position));
    attrib(attribute::normal, 3, offsetof(Vertex, normal));
    attrib(attribute::tangent, 4, offsetof(Vertex, tangent));
    attrib(attribute::uv0, 2, offsetof(Vertex, uv0));
    attrib(attribute::uv1, 2, offsetof(Vertex, uv1));
    attrib(attribute::color, 4, offsetof(Vertex, color));
    attrib(attribute::displacement_normal, 3, offsetof(Vertex, displacement_normal));
    for (GLuint column = 0; column < 4; ++column) {
        GLuint location = attribute::instance0 + column;
        glEnableVertexArrayAttrib(name, location);
        glVertexArrayAttribFormat(name, location, 4, GL_FLOAT, GL_FALSE, column * sizeof(glm::vec4));
        glVertexArrayAttribBinding(name, location, attribute::instance_binding);
    }
    glVertexArrayBindingDivisor(name, attribute::instance_binding, 1);
    upload_deformation(mesh, gpu);
    return gpu;
}

GlBuffer upload_instance_matrices(const std::vector<glm::mat4>& matrices) {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(matrices.size() * sizeof(glm::mat4)), matrices.data(), 0);
    return GlBuffer(name);
}

}  // namespace eclat
