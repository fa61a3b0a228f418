#include "assets/mesh.hpp"

#include <string>

#include <glm/common.hpp>

#include "core/error.hpp"

namespace eclat {

void compute_bounds(MeshData& mesh) {
    if (mesh.positions.empty()) {
        mesh.bounds_min = mesh.bounds_max = glm::vec3(0.0f);
        return;
    }
    mesh.bounds_min = mesh.bounds_max = mesh.positions.front();
    for (const glm::vec3& p : mesh.positions) {
        mesh.bounds_min = glm::min(mesh.bounds_min, p);
        mesh.bounds_max = glm::max(mesh.bounds_max, p);
    }
}

namespace {
template <typename T>
void check_stream(const std::vector<T>& stream, const char* name, std::size_t vertex_count) {
    if (!stream.empty() && stream.size() != vertex_count)
        throw Error("mesh: " + std::string(name) + " has " + std::to_string(stream.size()) + " entries but there are " +
                    std::to_string(vertex_count) + " positions");
}
}  // namespace

void validate(const MeshData& mesh) {
    const std::size_t n = mesh.vertex_count();
    check_stream(mesh.normals, "normals", n);
    check_stream(mesh.tangents, "tangents", n);
    check_stream(mesh.uv0, "uv0", n);
    check_stream(mesh.uv1, "uv1", n);
    check_stream(mesh.colors, "colors", n);
    check_stream(mesh.joints0, "joints0", n);
    check_stream(mesh.weights0, "weights0", n);
    check_stream(mesh.joints1, "joints1", n);
    check_stream(mesh.weights1, "weights1", n);
    if (mesh.joints0.size() != mesh.weights0.size() || mesh.joints1.size() != mesh.weights1.size())
        throw Error("mesh: joints and weights streams differ in size");
    for (const MorphTarget& t : mesh.morph_targets) {
        check_stream(t.positions, "morph target positions", n);
        check_stream(t.normals, "morph target normals", n);
        check_stream(t.tangents, "morph target tangents", n);
    }
    if (mesh.indices.size() % 3 != 0)
        throw Error("mesh: index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3 (triangle list)");
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            throw Error("mesh: index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) + " but there are only " +
                        std::to_string(n) + " vertices");
}

}  // namespace eclat
