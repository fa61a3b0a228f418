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
// Skinned meshes only (glTF JOINTS_n as uvec4, WEIGHTS_n normalised), from a buffer of their own
// at binding 2: meshes without a skin carry no bytes for them.
inline constexpr GLuint joints0 = 11, weights0 = 12, joints1 = 13, weights1 = 14;
inline constexpr GLuint skin_binding = 2;
inline constexpr GLuint displacement_normal = 10;  // ATTR_DISPLACEMENT_NORMAL
}  // namespace attribute

struct GpuMesh {
    GlVertexArray vao;
    GlBuffer vertices;
    GlBuffer indices;
    GLsizei index_count = 0;
    GLsizei vertex_count = 0;
    GlBuffer skin;               // joints and weights (skinned meshes)
    bool eight_influences = false;  // JOINTS_1/WEIGHTS_1 present
    // Morph deltas as an RGBA32F buffer texture: texel (target × 3 + k) × vertex_count + vertex,
    // k = 0 position, 1 normal, 2 tangent (include/deform.glsl).
    GlBuffer morph;
    GlTexture morph_texture;
    GLsizei morph_targets = 0;
};

GpuMesh upload_mesh(const MeshData& mesh);

// A buffer of per-instance model matrices for binding attribute::instance_binding.
GlBuffer upload_instance_matrices(const std::vector<glm::mat4>& matrices);

}  // namespace eclat
