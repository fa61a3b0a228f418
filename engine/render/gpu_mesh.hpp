#pragma once
// A mesh in GPU memory: one interleaved vertex buffer (fixed attribute locations shared with
// shaders/include/interface.glsl) and a 32-bit index buffer.
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "assets/mesh.hpp"
#include "render/gl_object.hpp"

namespace eclat {

namespace attribute {
inline constexpr GLuint position = 0, normal = 1, tangent = 2, uv0 = 3, uv1 = 4, color = 5;
// Per-instance model matrix, four vec4 columns at 6..9, fed from vertex-buffer binding 1 with
// divisor 1 (EXT_mesh_gpu_instancing); uninstanced draws bind a one-matrix identity buffer.
inline constexpr GLuint instance0 = 6;
inline constexpr GLuint instance_binding = 1;
inline constexpr GLuint displacement_normal = 10;  // ATTR_DISPLACEMENT_NORMAL
}  // namespace attribute

struct GpuMesh {
    GlVertexArray vao;
    GlBuffer vertices;
    GlBuffer indices;
    GLsizei index_count = 0;
    GLsizei vertex_count = 0;
};

GpuMesh upload_mesh(const MeshData& mesh);

// A buffer of per-instance model matrices for binding attribute::instance_binding.
GlBuffer upload_instance_matrices(const std::vector<glm::mat4>& matrices);

}  // namespace eclat
