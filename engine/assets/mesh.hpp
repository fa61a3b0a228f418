#pragma once
// CPU-side triangle mesh as the asset loaders and procedural shapes produce it. Conventions
// follow glTF 2.0: UV (0,0) is the image's top-left and v grows downward; tangent.xyz points
// along +u and the bitangent is cross(normal, tangent.xyz) * tangent.w, pointing toward the
// image's up (-v); triangles are counter-clockwise seen from the front.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/gtc/type_precision.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace eclat {

// One glTF morph target: per-vertex deltas added with its weight (empty stream = no deltas).
struct MorphTarget {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec3> tangents;
};

struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec4> tangents;  // xyz + w handedness (+1 or -1)
    std::vector<glm::vec2> uv0;
    std::vector<glm::vec2> uv1;
    std::vector<glm::vec4> colors;
    std::vector<std::uint32_t> indices;  // triangle list, CCW front faces
    glm::vec3 bounds_min{0.0f};
    glm::vec3 bounds_max{0.0f};
    // Height maps displace along these: each vertex's normal averaged over every vertex at the same
    // position, so split (hard-edged) normals move together and the surface stays closed. Empty =
    // displacement_normals() computes them when the mesh is uploaded.
    std::vector<glm::vec3> displacement_normals;

    // Skinning (glTF JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1): up to eight influences per
    // vertex, joint indices into the node's skin, the eight weights normalised to sum 1. Empty
    // when the mesh is not skinned; joints1/weights1 empty when it has four influences.
    std::vector<glm::u16vec4> joints0, joints1;
    std::vector<glm::vec4> weights0, weights1;
    std::vector<MorphTarget> morph_targets;

    bool skinned() const { return !joints0.empty(); }
    std::size_t vertex_count() const { return positions.size(); }
    std::size_t triangle_count() const { return indices.size() / 3; }
};

// The normals averaged over coincident positions (bitwise-equal), normalised: where every vertex
// at a position has the same normal it is copied exactly (smooth meshes displace as before); where
// they cancel (a two-sided sheet) each vertex keeps its own. Empty when the mesh has no normals.
std::vector<glm::vec3> displacement_normals(const MeshData& mesh);

// Sets bounds_min/bounds_max from the positions (both zero for an empty mesh).
void compute_bounds(MeshData& mesh);

// Throws eclat::Error naming the problem if a vertex stream's size differs from the position
// count (empty optional streams are allowed), the index count is not a multiple of three, or
// an index is out of range.
void validate(const MeshData& mesh);

}  // namespace eclat
