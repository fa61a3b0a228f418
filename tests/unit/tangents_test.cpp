// Generated normals and tangents: agreement with the reference MikkTSpace (npm `mikktspace`,
// tests/data/tangents/make_reference.mjs) on real glTF meshes, the analytic frames of the
// procedural shapes (mirrored UVs included), degenerate input and missing streams.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "assets/mesh.hpp"
#include "assets/shapes.hpp"
#include "assets/tangents.hpp"
#include "core/error.hpp"

namespace eclat {
namespace {

namespace fs = std::filesystem;
const fs::path kDataDir = fs::path(ECLAT_SOURCE_DIR) / "tests/data/tangents";

float angle_degrees(glm::vec3 a, glm::vec3 b) {
    const float c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
    return std::acos(std::clamp(c, -1.0f, 1.0f)) * 180.0f / std::numbers::pi_v<float>;
}

// Unit, orthogonal to N, finite, w exactly +-1 for every vertex; returns the first problem.
std::string frame_problem(const MeshData& mesh) {
    if (mesh.tangents.size() != mesh.vertex_count()) return "tangent count differs from vertex count";
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        const glm::vec4 t = mesh.tangents[v];
        const std::string at = " at vertex " + std::to_string(v);
        if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z)) return "not finite" + at;
        if (std::abs(glm::length(glm::vec3(t)) - 1.0f) > 1e-5f) return "not unit" + at;
        if (std::abs(glm::dot(glm::vec3(t), mesh.normals[v])) > 1e-5f) return "not orthogonal to N" + at;
        if (t.w != 1.0f && t.w != -1.0f) return "|w| != 1" + at;
    }
    return {};
}

// ---- Reference meshes -------------------------------------------------------------------

struct Reference {
    MeshData mesh;                       // positions, normals, uv0, indices as in the glTF
    std::vector<glm::vec4> per_corner;  // MikkTSpace's tangent for each index, glTF convention
};

template <typename T>
void read_array(std::ifstream& in, std::vector<T>& out, std::size_t count) {
    out.resize(count);
    in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(count * sizeof(T)));
}

// Layout in meshes.json's "layout" (little-endian, as is every machine we build on).
Reference read_reference(const nlohmann::json& entry) {
    const fs::path path = kDataDir / entry.at("file").get<std::string>();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open " + path.string());
    const std::size_t vertices = entry.at("vertices"), triangles = entry.at("triangles");
    const std::size_t exceptions = entry.at("exceptions");
    Reference ref;
    read_array(in, ref.mesh.positions, vertices);
    read_array(in, ref.mesh.normals, vertices);
    read_array(in, ref.mesh.uv0, vertices);
    read_array(in, ref.mesh.indices, 3 * triangles);
    std::vector<glm::vec4> per_vertex;
    read_array(in, per_vertex, vertices);
    for (std::uint32_t v : ref.mesh.indices) ref.per_corner.push_back(per_vertex[v]);
    for (std::size_t i = 0; i < exceptions; ++i) {
        std::uint32_t corner = 0;
        glm::vec4 tangent;
        in.read(reinterpret_cast<char*>(&corner), sizeof corner);
        in.read(reinterpret_cast<char*>(&tangent), sizeof tangent);
        ref.per_corner.at(corner) = tangent;
    }
    if (!in || in.peek() != std::char_traits<char>::eof()) throw Error(path.string() + ": size does not match meshes.json");
    return ref;
}

class TangentsReference : public testing::TestWithParam<const char*> {};

TEST_P(TangentsReference, MatchesMikkTSpace) {
    const fs::path index_path = kDataDir / "meshes.json";
    if (!fs::exists(index_path)) GTEST_SKIP() << index_path << " is absent (see tests/data/tangents/README.md)";
    const nlohmann::json index = nlohmann::json::parse(std::ifstream(index_path));
    const auto& meshes = index.at("meshes");
    const auto entry = std::find_if(meshes.begin(), meshes.end(),
                                    [](const nlohmann::json& m) { return m.at("name") == GetParam(); });
    if (entry == meshes.end())
        GTEST_SKIP() << GetParam() << " is not in " << index_path
                     << " (DamagedHelmet is CC BY-NC: make_reference.mjs --include-nc adds it)";
    if (!fs::exists(kDataDir / entry->at("file").get<std::string>())) GTEST_SKIP() << entry->at("file") << " is absent";

    const Reference ref = read_reference(*entry);
    MeshData mesh = ref.mesh;
    generate_tangents(mesh);
    ASSERT_EQ(frame_problem(mesh), "");
    ASSERT_EQ(mesh.indices.size(), ref.mesh.indices.size());

    // Where MikkTSpace finds no UV area at all it writes (1, 0, 0), which is not orthogonal to
    // N; ours is, so such corners can miss by design. Misses there are counted, not excused.
    std::size_t angle_ok = 0, w_ok = 0, default_misses = 0;
    const std::size_t corners = mesh.indices.size();
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t v = mesh.indices[c];
        // Splitting a vertex must keep what the corner saw.
        ASSERT_EQ(mesh.positions[v], ref.mesh.positions[ref.mesh.indices[c]]) << "corner " << c;
        ASSERT_EQ(mesh.uv0[v], ref.mesh.uv0[ref.mesh.indices[c]]) << "corner " << c;
        const float angle = angle_degrees(glm::vec3(mesh.tangents[v]), glm::vec3(ref.per_corner[c]));
        angle_ok += angle < 1.0f ? 1 : 0;
        default_misses += angle >= 1.0f && ref.per_corner[c] == glm::vec4(1, 0, 0, 1) ? 1 : 0;
        w_ok += mesh.tangents[v].w == ref.per_corner[c].w ? 1 : 0;
    }
    const double angle_pct = 100.0 * static_cast<double>(angle_ok) / static_cast<double>(corners);
    const double w_pct = 100.0 * static_cast<double>(w_ok) / static_cast<double>(corners);
    RecordProperty("angle_within_1deg_pct", std::to_string(angle_pct));
    RecordProperty("w_equal_pct", std::to_string(w_pct));
    RecordProperty("angle_misses", std::to_string(corners - angle_ok));
    RecordProperty("angle_misses_at_mikktspace_default", std::to_string(default_misses));
    RecordProperty("vertices_added", std::to_string(mesh.vertex_count() - ref.mesh.vertex_count()));
    std::printf(
        "[ %s ] %zu corners: angle < 1 deg %.2f %% (%zu misses, %zu at MikkTSpace's default), w equal %.2f %%, "
        "%zu vertices split off\n",
        GetParam(), corners, angle_pct, corners - angle_ok, default_misses, w_pct, mesh.vertex_count() - ref.mesh.vertex_count());
    EXPECT_GE(angle_pct, 99.0);
    EXPECT_GE(w_pct, 99.0);
}

INSTANTIATE_TEST_SUITE_P(Tangents, TangentsReference,
                         testing::Values("DamagedHelmet", "NormalTangentMirrorTest", "NormalTangentTest", "Avocado",
                                         "WaterBottle", "FlightHelmetGlassPlastic", "FlightHelmetLeatherParts"),
                         [](const testing::TestParamInfo<const char*>& param) { return std::string(param.param); });

// ---- Procedural shapes against their analytic frames ------------------------------------

// Regenerates the tangents of a shape and compares every corner with the analytic tangent of
// the vertex it came from. Returns the angle in degrees per corner; w must match exactly.
std::vector<float> regenerate_and_compare(const MeshData& shape) {
    MeshData mesh = shape;
    mesh.tangents.clear();
    generate_tangents(mesh);
    EXPECT_EQ(frame_problem(mesh), "");
    std::vector<float> angles;
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
        const glm::vec4 ours = mesh.tangents[mesh.indices[c]], analytic = shape.tangents[shape.indices[c]];
        angles.push_back(angle_degrees(glm::vec3(ours), glm::vec3(analytic)));
        EXPECT_EQ(ours.w, analytic.w) << "corner " << c;
    }
    return angles;
}

float worst(const std::vector<float>& angles) { return *std::max_element(angles.begin(), angles.end()); }

TEST(TangentsShapes, MirroredPlaneMatchesAnalytic) {
    const MeshData plane = make_mirrored_uv_plane(2.0f, 1.0f, 4);
    EXPECT_LT(worst(regenerate_and_compare(plane)), 1e-3f);
    MeshData mesh = plane;
    generate_tangents(mesh);
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        if (mesh.positions[v].x != 0.0f) {
            const glm::vec4 expected = mesh.positions[v].x < 0.0f ? glm::vec4(-1, 0, 0, -1) : glm::vec4(1, 0, 0, 1);
            EXPECT_EQ(mesh.tangents[v], expected) << "vertex " << v;
        }
    }
}

// With the centre column shared by both halves, the shared vertices must be split: each
// half keeps its own handedness.
TEST(TangentsShapes, SharedMirrorSeamIsSplit) {
    MeshData mesh = make_mirrored_uv_plane(2.0f, 1.0f, 4);
    const std::size_t half = mesh.vertex_count() / 2;  // left grid first, then the right grid
    std::size_t merged = 0;
    for (std::uint32_t& index : mesh.indices) {
        if (index < half || mesh.positions[index].x != 0.0f) continue;
        const auto twin = std::find(mesh.positions.begin(), mesh.positions.begin() + static_cast<std::ptrdiff_t>(half),
                                    mesh.positions[index]);
        ASSERT_NE(twin, mesh.positions.begin() + static_cast<std::ptrdiff_t>(half));
        index = static_cast<std::uint32_t>(twin - mesh.positions.begin());
        ++merged;
    }
    ASSERT_GT(merged, 0u);
    const MeshData before = mesh;
    generate_tangents(mesh);
    EXPECT_EQ(frame_problem(mesh), "");
    EXPECT_EQ(mesh.vertex_count(), before.vertex_count() + 5);  // the 5 centre vertices (4 rows + 1)
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        float x_sum = 0.0f;
        for (int i = 0; i < 3; ++i) x_sum += mesh.positions[mesh.indices[3 * t + i]].x;
        const glm::vec4 expected = x_sum < 0.0f ? glm::vec4(-1, 0, 0, -1) : glm::vec4(1, 0, 0, 1);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(mesh.tangents[mesh.indices[3 * t + i]], expected) << "triangle " << t;
    }
}

// Each triangle's dP/du is its column's chord, half a column off the vertex's own direction;
// inside the sphere the two sides cancel, but the seam columns (u = 0, 1) only see one side,
// so MikkTSpace itself is up to half a column off there.
TEST(TangentsShapes, SphereMatchesAnalytic) {
    for (const int segments : {32, 5}) {
        const MeshData sphere = make_uv_sphere(segments, segments / 2 + 1, 2.0f);
        const std::vector<float> angles = regenerate_and_compare(sphere);
        float inside = 0.0f, seam = 0.0f;
        for (std::size_t c = 0; c < angles.size(); ++c) {
            const float u = sphere.uv0[sphere.indices[c]].x;
            (u == 0.0f || u == 1.0f ? seam : inside) = std::max(u == 0.0f || u == 1.0f ? seam : inside, angles[c]);
        }
        std::printf("[ sphere %d ] worst angle inside %.4f deg, on the seam %.4f deg\n", segments, inside, seam);
        EXPECT_LT(inside, 0.05f) << segments << " segments";
        EXPECT_LT(seam, 180.0f / static_cast<float>(segments)) << segments << " segments";
    }
}

TEST(TangentsShapes, CubeAndPlaneMatchAnalytic) {
    EXPECT_LT(worst(regenerate_and_compare(make_cube())), 1e-3f);
    EXPECT_LT(worst(regenerate_and_compare(make_plane(3.0f, 1.0f, 3))), 1e-3f);
}

// ---- Degenerate input and missing streams ------------------------------------------------

TEST(TangentsDegenerate, GiveFiniteUnitTangents) {
    MeshData mesh;
    const glm::vec3 n = glm::normalize(glm::vec3(1, 0.2f, 0.1f));  // near +X: the fallback must avoid X
    mesh.positions = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 0}, {0, 2, 0}, {0, 3, 0}, {0, 1, 1}};
    mesh.normals.assign(mesh.positions.size(), n);
    mesh.uv0 = {{0, 0}, {0, 0}, {0, 0}, {1, 1}, {0.5f, 0.5f}, {0.2f, 0.1f}, {0.3f, 0.3f}};
    mesh.indices = {0, 1, 2,   // positions fine, zero UV area
                    0, 1, 3,   // two equal positions (vertices 1 and 3)
                    1, 4, 5,   // collinear positions
                    1, 1, 6};  // repeated index
    generate_tangents(mesh);
    EXPECT_EQ(frame_problem(mesh), "");
}

TEST(TangentsDegenerate, AllZeroUvsGiveFiniteUnitTangents) {
    MeshData mesh = make_uv_sphere(8, 4);
    std::fill(mesh.uv0.begin(), mesh.uv0.end(), glm::vec2(0.25f));
    generate_tangents(mesh);
    EXPECT_EQ(frame_problem(mesh), "");
}

TEST(TangentsErrors, MissingStreamsAreNamed) {
    MeshData mesh = make_plane(1.0f, 1.0f);
    mesh.normals.clear();
    try {
        generate_tangents(mesh);
        FAIL() << "no normals accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no normals"), std::string::npos) << e.what();
    }
    mesh = make_plane(1.0f, 1.0f);
    try {
        generate_tangents(mesh, 1);
        FAIL() << "missing uv1 accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no uv1 (TEXCOORD_1)"), std::string::npos) << e.what();
    }
    mesh.uv0.clear();
    EXPECT_THROW(generate_tangents(mesh, 0), Error);
    EXPECT_THROW(generate_tangents(mesh, 2), Error);
    mesh = make_plane(1.0f, 1.0f);
    mesh.normals.pop_back();
    EXPECT_THROW(generate_tangents(mesh), Error);  // stream sizes are validated
}

TEST(TangentsErrors, Uv1IsUsedWhenAsked) {
    MeshData mesh = make_plane(1.0f, 1.0f, 2);
    mesh.uv1 = mesh.uv0;
    for (glm::vec2& uv : mesh.uv0) uv = glm::vec2(uv.y, uv.x);  // uv0 transposed: a different frame
    generate_tangents(mesh, 1);
    for (const glm::vec4& t : mesh.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
}

// ---- Flat normals -----------------------------------------------------------------------

TEST(TangentsFlatNormals, PerFaceNormalsFollowWinding) {
    const MeshData sphere = make_uv_sphere(12, 6);
    MeshData mesh = sphere;
    mesh.normals.clear();
    generate_flat_normals(mesh);
    EXPECT_NO_THROW(validate(mesh));
    EXPECT_TRUE(mesh.tangents.empty());
    EXPECT_GT(mesh.vertex_count(), sphere.vertex_count());
    ASSERT_EQ(mesh.indices.size(), sphere.indices.size());
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t* c = &mesh.indices[3 * t];
        const glm::vec3 p0 = mesh.positions[c[0]], p1 = mesh.positions[c[1]], p2 = mesh.positions[c[2]];
        const glm::vec3 expected = glm::normalize(glm::cross(p1 - p0, p2 - p0));
        EXPECT_GT(glm::dot(expected, p0 + p1 + p2), 0.0f) << "CCW from outside: faces outward";
        for (int i = 0; i < 3; ++i) {
            EXPECT_LT(glm::length(mesh.normals[c[i]] - expected), 1e-5f) << "triangle " << t;
            EXPECT_EQ(mesh.positions[c[i]], sphere.positions[sphere.indices[3 * t + i]]);
            EXPECT_EQ(mesh.uv0[c[i]], sphere.uv0[sphere.indices[3 * t + i]]);
        }
    }
    generate_tangents(mesh);  // flat normals then tangents: the glTF fallback chain
    EXPECT_EQ(frame_problem(mesh), "");
}

TEST(TangentsFlatNormals, CoplanarVerticesStayShared) {
    MeshData mesh = make_plane(2.0f, 2.0f, 3);
    const std::size_t vertices = mesh.vertex_count();
    mesh.normals.clear();
    generate_flat_normals(mesh);
    EXPECT_EQ(mesh.vertex_count(), vertices);
    for (const glm::vec3& n : mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
    MeshData cube = make_cube();
    generate_flat_normals(cube);
    EXPECT_EQ(cube.vertex_count(), 24u);
    EXPECT_EQ(cube.normals, make_cube().normals);
}

TEST(TangentsFlatNormals, DegenerateTriangleGetsFiniteNormal) {
    MeshData mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    mesh.indices = {0, 1, 2};
    generate_flat_normals(mesh);
    ASSERT_EQ(mesh.normals.size(), 3u);
    for (const glm::vec3& n : mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

}  // namespace
}  // namespace eclat
