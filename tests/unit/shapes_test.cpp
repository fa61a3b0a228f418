// Procedural shapes: counts, tangent frames against the UVs' numeric derivatives, winding,
// watertightness and parameter checks. The checkers are tested on corrupted meshes too, so a
// passing shape test means something.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "assets/mesh.hpp"
#include "assets/shapes.hpp"
#include "core/error.hpp"

namespace eclat {
namespace {

constexpr float kTolerance = 1e-5f;

std::string describe(glm::vec3 v) {
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

// Per-vertex frame sanity: unit N and T, T orthogonal to N, w exactly ±1.
std::vector<std::string> frame_problems(const MeshData& mesh) {
    std::vector<std::string> problems;
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        const glm::vec3 n = mesh.normals[i];
        const glm::vec3 t = glm::vec3(mesh.tangents[i]);
        const float w = mesh.tangents[i].w;
        const std::string where = " at vertex " + std::to_string(i);
        if (std::abs(glm::length(n) - 1.0f) > kTolerance) problems.push_back("normal not unit" + where);
        if (std::abs(glm::length(t) - 1.0f) > kTolerance) problems.push_back("tangent not unit" + where);
        if (std::abs(glm::dot(n, t)) > kTolerance) problems.push_back("tangent not orthogonal" + where);
        if (w != 1.0f && w != -1.0f) problems.push_back("|w| != 1" + where);
    }
    return problems;
}

struct DerivativeReport {
    int degenerate = 0;  // triangles whose UVs or positions give no derivative
    std::vector<std::string> failures;
    float worst_tangent_cosine = 1.0f;    // min over corners of cos(T, dP/du)
    float worst_bitangent_cosine = 1.0f;  // min over corners of cos(B, -dP/dv)
};

// For every triangle, dP/du and dP/dv from its positions and UVs; each corner's tangent must
// point along +u and its bitangent cross(N, T) * w along -v (the image's up).
DerivativeReport check_uv_derivatives(const MeshData& mesh) {
    DerivativeReport report;
    for (std::size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
        const std::uint32_t* corner = &mesh.indices[3 * tri];
        const glm::vec3 e1 = mesh.positions[corner[1]] - mesh.positions[corner[0]];
        const glm::vec3 e2 = mesh.positions[corner[2]] - mesh.positions[corner[0]];
        const glm::vec2 d1 = mesh.uv0[corner[1]] - mesh.uv0[corner[0]];
        const glm::vec2 d2 = mesh.uv0[corner[2]] - mesh.uv0[corner[0]];
        const float det = d1.x * d2.y - d2.x * d1.y;
        const glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det;
        const glm::vec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
        if (std::abs(det) < 1e-12f || glm::length(dpdu) < 1e-12f || glm::length(dpdv) < 1e-12f) {
            ++report.degenerate;
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 tangent = mesh.tangents[corner[k]];
            const glm::vec3 t = glm::vec3(tangent);
            const glm::vec3 b = glm::cross(mesh.normals[corner[k]], t) * tangent.w;
            const float cos_t = glm::dot(t, glm::normalize(dpdu)) / glm::length(t);
            const float cos_b = glm::dot(b, -glm::normalize(dpdv)) / glm::length(b);
            report.worst_tangent_cosine = std::min(report.worst_tangent_cosine, cos_t);
            report.worst_bitangent_cosine = std::min(report.worst_bitangent_cosine, cos_b);
            if (!(cos_t > 0.0f))
                report.failures.push_back("triangle " + std::to_string(tri) + " corner " + std::to_string(k) + ": tangent " +
                                          describe(t) + " against dP/du " + describe(dpdu));
            if (!(cos_b > 0.0f))
                report.failures.push_back("triangle " + std::to_string(tri) + " corner " + std::to_string(k) + ": bitangent " +
                                          describe(b) + " against -dP/dv " + describe(-dpdv));
        }
    }
    return report;
}

// Every triangle non-degenerate and its geometric normal (CCW) on the side of its vertex normals.
std::vector<std::string> winding_problems(const MeshData& mesh) {
    std::vector<std::string> problems;
    for (std::size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
        const std::uint32_t* corner = &mesh.indices[3 * tri];
        const glm::vec3 p0 = mesh.positions[corner[0]];
        const glm::vec3 geometric = glm::cross(mesh.positions[corner[1]] - p0, mesh.positions[corner[2]] - p0);
        if (glm::length(geometric) < 1e-12f) {
            problems.push_back("triangle " + std::to_string(tri) + " has zero area");
            continue;
        }
        for (int k = 0; k < 3; ++k)
            if (!(glm::dot(geometric, mesh.normals[corner[k]]) > 0.0f))
                problems.push_back("triangle " + std::to_string(tri) + " faces away from vertex " + std::to_string(corner[k]) +
                                   "'s normal");
    }
    return problems;
}

// Welds vertices by exact position, then requires every edge to be used exactly once in each
// direction: the surface is closed and consistently oriented.
bool is_closed_and_oriented(const MeshData& mesh) {
    std::map<std::tuple<float, float, float>, int> welded;
    std::vector<int> id(mesh.vertex_count());
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        id[i] = welded.try_emplace({p.x, p.y, p.z}, static_cast<int>(welded.size())).first->second;
    }
    std::map<std::pair<int, int>, int> directed;
    for (std::size_t tri = 0; tri < mesh.triangle_count(); ++tri)
        for (int k = 0; k < 3; ++k) ++directed[{id[mesh.indices[3 * tri + k]], id[mesh.indices[3 * tri + (k + 1) % 3]]}];
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
    }
    return true;
}

std::size_t unused_vertex_count(const MeshData& mesh) {
    std::vector<bool> used(mesh.vertex_count(), false);
    for (std::uint32_t index : mesh.indices) used.at(index) = true;
    return static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
}

void expect_well_formed(const MeshData& mesh) {
    EXPECT_NO_THROW(validate(mesh));
    EXPECT_EQ(unused_vertex_count(mesh), 0u);
    EXPECT_EQ(mesh.normals.size(), mesh.vertex_count());
    EXPECT_EQ(mesh.tangents.size(), mesh.vertex_count());
    EXPECT_EQ(mesh.uv0.size(), mesh.vertex_count());
    EXPECT_EQ(frame_problems(mesh), std::vector<std::string>{});
    EXPECT_EQ(winding_problems(mesh), std::vector<std::string>{});
    const DerivativeReport report = check_uv_derivatives(mesh);
    EXPECT_EQ(report.degenerate, 0);
    EXPECT_EQ(report.failures, std::vector<std::string>{});
    MeshData rebounded = mesh;
    compute_bounds(rebounded);
    EXPECT_EQ(rebounded.bounds_min, mesh.bounds_min);
    EXPECT_EQ(rebounded.bounds_max, mesh.bounds_max);
}

void expect_vec_near(glm::vec3 actual, glm::vec3 expected, float tolerance = kTolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// ---- the checkers themselves -----------------------------------------------------------------

TEST(ShapesCheckers, DerivativeCheckCatchesFlippedHandedness) {
    MeshData plane = make_plane(2.0f, 2.0f, 2);
    for (glm::vec4& t : plane.tangents) t.w = -1.0f;
    const DerivativeReport report = check_uv_derivatives(plane);
    EXPECT_EQ(report.failures.size(), 3 * plane.triangle_count());
}

TEST(ShapesCheckers, DerivativeCheckCatchesTangentAgainstU) {
    MeshData plane = make_plane(2.0f, 2.0f, 2);
    plane.tangents[0] = glm::vec4(-1, 0, 0, -1);  // bitangent still up, tangent backwards
    EXPECT_FALSE(check_uv_derivatives(plane).failures.empty());
}

TEST(ShapesCheckers, DerivativeCheckCatchesFlippedV) {
    MeshData plane = make_plane(2.0f, 2.0f, 2);
    for (glm::vec2& uv : plane.uv0) uv.y = 1.0f - uv.y;  // OpenGL-style v-up layout
    EXPECT_FALSE(check_uv_derivatives(plane).failures.empty());
}

TEST(ShapesCheckers, WindingCheckCatchesReversedTriangle) {
    MeshData cube = make_cube();
    std::swap(cube.indices[4], cube.indices[5]);
    EXPECT_FALSE(winding_problems(cube).empty());
    EXPECT_FALSE(is_closed_and_oriented(cube));
}

TEST(ShapesCheckers, FrameCheckCatchesNonUnitAndSkewedTangents) {
    MeshData plane = make_plane(1.0f, 1.0f);
    plane.tangents[0] = glm::vec4(0.7071f, 0.0f, 0.7071f, 1.0f);
    plane.tangents[1].w = 0.5f;
    EXPECT_EQ(frame_problems(plane).size(), 2u);
}

TEST(ShapesCheckers, ClosednessCheckCatchesHoles) {
    MeshData sphere = make_uv_sphere(8, 4);
    sphere.indices.resize(sphere.indices.size() - 3);
    EXPECT_FALSE(is_closed_and_oriented(sphere));
    EXPECT_FALSE(is_closed_and_oriented(make_plane(1.0f, 1.0f)));
}

// ---- sphere ----------------------------------------------------------------------------------

TEST(ShapesSphere, CountsForSeedStudyResolutions) {
    const MeshData faceted = make_uv_sphere(8, 4);
    EXPECT_EQ(faceted.vertex_count(), 43u);    // 3 rows of 9 (seam duplicated) + 8 per pole
    EXPECT_EQ(faceted.triangle_count(), 48u);  // 8 per pole band + 2 x 8 x 2 interior
    const MeshData smooth = make_uv_sphere(128, 64);
    EXPECT_EQ(smooth.vertex_count(), 63u * 129u + 2u * 128u);
    EXPECT_EQ(smooth.triangle_count(), 2u * 128u * 63u);
    const MeshData minimal = make_uv_sphere(3, 2);
    EXPECT_EQ(minimal.vertex_count(), 10u);
    EXPECT_EQ(minimal.triangle_count(), 6u);
}

TEST(ShapesSphere, NormalsAreUnitAndRadial) {
    const float radius = 2.5f;
    const MeshData sphere = make_uv_sphere(16, 9, radius);
    for (std::size_t i = 0; i < sphere.vertex_count(); ++i) {
        EXPECT_NEAR(glm::length(sphere.positions[i]), radius, 1e-5f) << i;
        expect_vec_near(sphere.normals[i], sphere.positions[i] / radius);
    }
}

TEST(ShapesSphere, FramesWindingAndDerivativesHoldAtManyResolutions) {
    for (auto [segments, rings] : {std::pair{3, 2}, {4, 3}, {5, 7}, {8, 4}, {31, 17}, {128, 64}}) {
        SCOPED_TRACE(std::to_string(segments) + "x" + std::to_string(rings));
        expect_well_formed(make_uv_sphere(segments, rings, 0.75f));
    }
}

TEST(ShapesSphere, SmoothSphereFrameFollowsUvDerivativesClosely) {
    const DerivativeReport report = check_uv_derivatives(make_uv_sphere(128, 64));
    EXPECT_GT(report.worst_tangent_cosine, 0.99f);
    EXPECT_GT(report.worst_bitangent_cosine, 0.99f);
}

TEST(ShapesSphere, BitangentPointsNorthAndVGrowsSouth) {
    const MeshData sphere = make_uv_sphere(12, 6);
    for (std::size_t i = 0; i < sphere.vertex_count(); ++i) {
        const glm::vec3 n = sphere.normals[i];
        const glm::vec3 b = glm::cross(n, glm::vec3(sphere.tangents[i])) * sphere.tangents[i].w;
        // North along the surface: +Y with its normal component removed; at the poles the
        // direction back toward the pole from this vertex's column.
        const float v = sphere.uv0[i].y;
        if (v == 0.0f) {
            EXPECT_EQ(sphere.positions[i], glm::vec3(0, 1, 0));
        } else if (v == 1.0f) {
            EXPECT_EQ(sphere.positions[i], glm::vec3(0, -1, 0));
        } else {
            const glm::vec3 north = glm::normalize(glm::vec3(0, 1, 0) - n * n.y);
            EXPECT_GT(glm::dot(b, north), 0.999f) << i;
        }
        EXPECT_NEAR(sphere.positions[i].y, std::cos(v * 3.14159265f), 1e-5f) << i;
    }
}

TEST(ShapesSphere, UvsCoverTheSquareWithDuplicatedSeam) {
    const int segments = 10;
    const int rings = 5;
    const MeshData sphere = make_uv_sphere(segments, rings);
    for (const glm::vec2& uv : sphere.uv0) {
        EXPECT_GE(uv.x, 0.0f);
        EXPECT_LE(uv.x, 1.0f);
        EXPECT_GE(uv.y, 0.0f);
        EXPECT_LE(uv.y, 1.0f);
    }
    for (int ring = 1; ring < rings; ++ring) {
        const std::size_t first = segments + static_cast<std::size_t>(ring - 1) * (segments + 1);
        const std::size_t last = first + segments;
        EXPECT_EQ(sphere.positions[first], sphere.positions[last]);
        EXPECT_EQ(sphere.uv0[first].x, 0.0f);
        EXPECT_EQ(sphere.uv0[last].x, 1.0f);
    }
    // Each pole vertex sits at its column's mid-u, under the apex of its triangle.
    const std::size_t south = sphere.vertex_count() - segments;
    for (int column = 0; column < segments; ++column) {
        EXPECT_FLOAT_EQ(sphere.uv0[column].x, (column + 0.5f) / segments);
        EXPECT_FLOAT_EQ(sphere.uv0[south + column].x, (column + 0.5f) / segments);
        EXPECT_EQ(sphere.uv0[south + column].y, 1.0f);
    }
}

TEST(ShapesSphere, IsClosedAndConsistentlyOriented) {
    EXPECT_TRUE(is_closed_and_oriented(make_uv_sphere(8, 4)));
    EXPECT_TRUE(is_closed_and_oriented(make_uv_sphere(7, 5)));
}

TEST(ShapesSphere, Bounds) {
    const MeshData sphere = make_uv_sphere(16, 8, 3.0f);  // columns and rings hit the extremes
    expect_vec_near(sphere.bounds_min, glm::vec3(-3.0f));
    expect_vec_near(sphere.bounds_max, glm::vec3(3.0f));
}

TEST(ShapesSphere, RejectsBadParameters) {
    EXPECT_THROW(make_uv_sphere(2, 4), Error);
    EXPECT_THROW(make_uv_sphere(8, 1), Error);
    EXPECT_THROW(make_uv_sphere(-8, 4), Error);
    EXPECT_THROW(make_uv_sphere(4097, 4), Error);
    EXPECT_THROW(make_uv_sphere(8, 4097), Error);
    EXPECT_THROW(make_uv_sphere(8, 4, 0.0f), Error);
    EXPECT_THROW(make_uv_sphere(8, 4, -1.0f), Error);
    EXPECT_THROW(make_uv_sphere(8, 4, std::numeric_limits<float>::quiet_NaN()), Error);
    EXPECT_NO_THROW(make_uv_sphere(3, 2));
}

// ---- plane -----------------------------------------------------------------------------------

TEST(ShapesPlane, CountsFrameAndWinding) {
    const MeshData plane = make_plane(4.0f, 2.0f, 3);
    EXPECT_EQ(plane.vertex_count(), 16u);
    EXPECT_EQ(plane.triangle_count(), 18u);
    expect_well_formed(plane);
    for (std::size_t i = 0; i < plane.vertex_count(); ++i) {
        EXPECT_EQ(plane.normals[i], glm::vec3(0, 0, 1));
        EXPECT_EQ(plane.tangents[i], glm::vec4(1, 0, 0, 1));
        EXPECT_EQ(plane.positions[i].z, 0.0f);
    }
}

TEST(ShapesPlane, UvOriginIsTopLeftAndVGrowsDown) {
    const float width = 4.0f;
    const float height = 2.0f;
    const MeshData plane = make_plane(width, height, 4);
    for (std::size_t i = 0; i < plane.vertex_count(); ++i) {
        const glm::vec3 p = plane.positions[i];
        EXPECT_NEAR(plane.uv0[i].x, p.x / width + 0.5f, 1e-6f);
        EXPECT_NEAR(plane.uv0[i].y, 0.5f - p.y / height, 1e-6f);
    }
}

TEST(ShapesPlane, Bounds) {
    const MeshData plane = make_plane(4.0f, 2.0f);
    EXPECT_EQ(plane.bounds_min, glm::vec3(-2.0f, -1.0f, 0.0f));
    EXPECT_EQ(plane.bounds_max, glm::vec3(2.0f, 1.0f, 0.0f));
}

TEST(ShapesPlane, RejectsBadParameters) {
    EXPECT_THROW(make_plane(0.0f, 1.0f), Error);
    EXPECT_THROW(make_plane(1.0f, -1.0f), Error);
    EXPECT_THROW(make_plane(std::numeric_limits<float>::infinity(), 1.0f), Error);
    EXPECT_THROW(make_plane(1.0f, 1.0f, 0), Error);
    EXPECT_THROW(make_plane(1.0f, 1.0f, 4097), Error);
}

// ---- cube ------------------------------------------------------------------------------------

TEST(ShapesCube, CountsFlatFacesAndBounds) {
    const float size = 2.0f;
    const MeshData cube = make_cube(size);
    EXPECT_EQ(cube.vertex_count(), 24u);
    EXPECT_EQ(cube.triangle_count(), 12u);
    expect_well_formed(cube);
    std::map<std::tuple<float, float, float>, int> per_normal;
    for (std::size_t i = 0; i < cube.vertex_count(); ++i) {
        const glm::vec3 n = cube.normals[i];
        ++per_normal[{n.x, n.y, n.z}];
        EXPECT_FLOAT_EQ(glm::dot(cube.positions[i], n), 0.5f * size) << i;  // on its face's plane
        EXPECT_FLOAT_EQ(std::abs(cube.positions[i].x), 0.5f * size);
        EXPECT_FLOAT_EQ(std::abs(cube.positions[i].y), 0.5f * size);
        EXPECT_FLOAT_EQ(std::abs(cube.positions[i].z), 0.5f * size);
    }
    EXPECT_EQ(per_normal.size(), 6u);
    for (const auto& [normal, count] : per_normal) EXPECT_EQ(count, 4);
    EXPECT_EQ(cube.bounds_min, glm::vec3(-1.0f));
    EXPECT_EQ(cube.bounds_max, glm::vec3(1.0f));
    EXPECT_TRUE(is_closed_and_oriented(cube));
}

TEST(ShapesCube, RejectsBadSize) {
    EXPECT_THROW(make_cube(0.0f), Error);
    EXPECT_THROW(make_cube(-2.0f), Error);
}

// ---- mirrored plane --------------------------------------------------------------------------

TEST(ShapesMirroredPlane, HandednessFlipsExactlyOnTheLeftHalf) {
    for (int subdivisions : {2, 4, 6}) {
        SCOPED_TRACE(subdivisions);
        const MeshData plane = make_mirrored_uv_plane(2.0f, 1.0f, subdivisions);
        const auto rows = static_cast<std::size_t>(subdivisions + 1);
        EXPECT_EQ(plane.vertex_count(), 2 * rows * static_cast<std::size_t>(subdivisions / 2 + 1));
        EXPECT_EQ(plane.triangle_count(), 2u * static_cast<std::size_t>(subdivisions * subdivisions));
        expect_well_formed(plane);
        for (std::size_t i = 0; i < plane.vertex_count(); ++i) {
            const float x = plane.positions[i].x;
            const glm::vec4 t = plane.tangents[i];
            if (x < 0.0f) {
                EXPECT_EQ(t, glm::vec4(-1, 0, 0, -1)) << i;
            } else if (x > 0.0f) {
                EXPECT_EQ(t, glm::vec4(1, 0, 0, 1)) << i;
            }
        }
        int left = 0;
        int right = 0;
        for (std::size_t tri = 0; tri < plane.triangle_count(); ++tri) {
            const std::uint32_t* corner = &plane.indices[3 * tri];
            const float centroid_x = plane.positions[corner[0]].x + plane.positions[corner[1]].x + plane.positions[corner[2]].x;
            const float expected_w = centroid_x < 0.0f ? -1.0f : 1.0f;
            (centroid_x < 0.0f ? left : right) += 1;
            for (int k = 0; k < 3; ++k) EXPECT_EQ(plane.tangents[corner[k]].w, expected_w) << tri;
        }
        EXPECT_EQ(left, right);
    }
}

TEST(ShapesMirroredPlane, LeftHalfUvsMirrorTheRightHalf) {
    const MeshData plane = make_mirrored_uv_plane(2.0f, 1.0f, 4);
    std::map<std::pair<float, float>, glm::vec2> right_uv;
    for (std::size_t i = 0; i < plane.vertex_count(); ++i)
        if (plane.tangents[i].w > 0.0f) right_uv[{plane.positions[i].x, plane.positions[i].y}] = plane.uv0[i];
    int mirrored = 0;
    for (std::size_t i = 0; i < plane.vertex_count(); ++i) {
        if (plane.tangents[i].w > 0.0f) continue;
        const auto match = right_uv.find({-plane.positions[i].x, plane.positions[i].y});
        ASSERT_NE(match, right_uv.end()) << i;
        EXPECT_EQ(plane.uv0[i], match->second) << i;
        ++mirrored;
    }
    EXPECT_EQ(mirrored, 15);
    EXPECT_EQ(plane.bounds_min, glm::vec3(-1.0f, -0.5f, 0.0f));
    EXPECT_EQ(plane.bounds_max, glm::vec3(1.0f, 0.5f, 0.0f));
}

TEST(ShapesMirroredPlane, RejectsBadParameters) {
    EXPECT_THROW(make_mirrored_uv_plane(1.0f, 1.0f, 3), Error);
    EXPECT_THROW(make_mirrored_uv_plane(1.0f, 1.0f, 0), Error);
    EXPECT_THROW(make_mirrored_uv_plane(0.0f, 1.0f), Error);
}

// ---- MeshData helpers ------------------------------------------------------------------------

TEST(ShapesMeshValidate, AcceptsEmptyOptionalStreams) {
    MeshData mesh = make_plane(1.0f, 1.0f);
    EXPECT_TRUE(mesh.uv1.empty());
    EXPECT_TRUE(mesh.colors.empty());
    EXPECT_NO_THROW(validate(mesh));
    mesh.tangents.clear();
    mesh.normals.clear();
    EXPECT_NO_THROW(validate(mesh));
}

TEST(ShapesMeshValidate, RejectsMismatchedStreams) {
    MeshData mesh = make_plane(1.0f, 1.0f);
    mesh.colors.assign(mesh.vertex_count() - 1, glm::vec4(1.0f));
    try {
        validate(mesh);
        FAIL() << "expected an Error";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("colors"), std::string::npos) << error.what();
    }
    mesh.colors.clear();
    mesh.uv0.push_back(glm::vec2(0.0f));
    EXPECT_THROW(validate(mesh), Error);
}

TEST(ShapesMeshValidate, RejectsBadIndices) {
    MeshData mesh = make_plane(1.0f, 1.0f);
    mesh.indices.back() = static_cast<std::uint32_t>(mesh.vertex_count());
    EXPECT_THROW(validate(mesh), Error);
    mesh = make_plane(1.0f, 1.0f);
    mesh.indices.pop_back();
    EXPECT_THROW(validate(mesh), Error);
}

TEST(ShapesMeshValidate, ComputeBounds) {
    MeshData mesh;
    mesh.bounds_min = glm::vec3(5.0f);
    compute_bounds(mesh);
    EXPECT_EQ(mesh.bounds_min, glm::vec3(0.0f));
    EXPECT_EQ(mesh.bounds_max, glm::vec3(0.0f));
    mesh.positions = {{1, -2, 3}, {-4, 5, 0}, {2, 2, -6}};
    compute_bounds(mesh);
    EXPECT_EQ(mesh.bounds_min, glm::vec3(-4, -2, -6));
    EXPECT_EQ(mesh.bounds_max, glm::vec3(2, 5, 3));
}

}  // namespace
}  // namespace eclat
