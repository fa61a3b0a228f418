#include "assets/mesh.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/error.hpp"

namespace eclat {

namespace {
struct PositionHash {
    std::size_t operator()(const glm::vec3& p) const {
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof bits);
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t b : bits) h = (h ^ b) * 1099511628211ull;
        return static_cast<std::size_t>(h);
    }
};
struct PositionEqual {
    bool operator()(const glm::vec3& a, const glm::vec3& b) const { return std::memcmp(&a, &b, sizeof a) == 0; }
};
}  // namespace

std::vector<glm::vec3> displacement_normals(const MeshData& mesh) {
    if (mesh.normals.size() != mesh.positions.size() || mesh.normals.empty()) return {};
    const std::size_t n = mesh.positions.size();
    struct Group {
        glm::vec3 sum{0.0f};
        glm::vec3 first{0.0f};
        bool all_equal = true;
    };
    std::unordered_map<glm::vec3, std::uint32_t, PositionHash, PositionEqual> index;
    index.reserve(n);
    std::vector<Group> groups;
    std::vector<std::uint32_t> group_of(n);
    for (std::size_t i = 0; i < n; ++i) {
        auto [it, added] = index.try_emplace(mesh.positions[i], static_cast<std::uint32_t>(groups.size()));
        if (added) groups.push_back({glm::vec3(0.0f), mesh.normals[i], true});
        Group& g = groups[it->second];
        g.sum += glm::length(mesh.normals[i]) > 0.0f ? glm::normalize(mesh.normals[i]) : glm::vec3(0.0f);
        g.all_equal = g.all_equal && PositionEqual{}(g.first, mesh.normals[i]);
        group_of[i] = it->second;
    }
    std::vector<glm::vec3> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Group& g = groups[group_of[i]];
        const float length = glm::length(g.sum);
        if (g.all_equal) out[i] = mesh.normals[i];
        else if (length > 1e-4f) out[i] = g.sum / length;
        else out[i] = mesh.normals[i];
    }
    return out;
}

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
    check_stream(mesh.displacement_normals, "displacement normals", n);
    if (mesh.indices.size() % 3 != 0)
        throw Error("mesh: index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3 (triangle list)");
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            throw Error("mesh: index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) + " but there are only " +
                        std::to_string(n) + " vertices");
}

}  // namespace eclat
