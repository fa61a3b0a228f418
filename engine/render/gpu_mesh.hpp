#pragma once
// A mesh in GPU memory: one interleaved vertex buffer (fixed attribute locations shared with
// shaders/include/interface.glsl) and a 32-bit index buffer.
#include <cstdint>

#include "assets/mesh.hpp"
#include "render/gl_object.hpp"

namespace eclat {

namespace attribute {
inline constexpr GLuint position = 0, normal = 1, tangent = 2, uv0 = 3, uv1 = 4, color = 5;
}

struct GpuMesh {
    GlVertexArray vao;
    GlBuffer vertices;
    GlBuffer indices;
    GLsizei index_count = 0;
    GLsizei vertex_count = 0;
};

GpuMesh upload_mesh(const MeshData& mesh);

}  // namespace eclat
