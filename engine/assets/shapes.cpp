#include "assets/shapes.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "core/error.hpp"

namespace eclat {

namespace {

constexpr int max_divisions = 4096;

void require_divisions(const char* shape, const char* name, int value, int minimum) {
    if (value < minimum || value > max_divisions)
        throw Error(std::string(shape) + ": " + name + " must be in [" + std::to_string(minimum) + ", " +
                    std::to_string(max_divisions) + "], got " + std::to_string(value));
}

void require_size(const char* shape, const char* name, float value) {
    if (!std::isfinite(value) || value <= 0.0f)
        throw Error(std::string(shape) + ": " + name + " must be positive and finite, got " + std::to_string(value));
}

void push_vertex(MeshData& mesh, glm::vec3 position, glm::vec3 normal, glm::vec4 tangent, glm::vec2 uv) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
    mesh.tangents.push_back(tangent);
    mesh.uv0.push_back(uv);
}

void push_triangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Appends a (cols+1) x (rows+1) vertex grid. `place(s, t)` returns the position for s running
// left to right and t top to bottom *as seen from the front*, so the fixed index pattern below
// is CCW from the front whatever the UVs do.
template <typename Place, typename Uv>
void append_grid(MeshData& mesh, int cols, int rows, glm::vec3 normal, glm::vec4 tangent, Place place, Uv uv_at) {
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int r = 0; r <= rows; ++r) {
        for (int c = 0; c <= cols; ++c) {
            const float s = static_cast<float>(c) / static_cast<float>(cols);
            const float t = static_cast<float>(r) / static_cast<float>(rows);
            push_vertex(mesh, place(s, t), normal, tangent, uv_at(s, t));
        }
    }
    const auto stride = static_cast<std::uint32_t>(cols + 1);
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const std::uint32_t top_left = first + static_cast<std::uint32_t>(r) * stride + static_cast<std::uint32_t>(c);
            const std::uint32_t bottom_left = top_left + stride;
            push_triangle(mesh, top_left, bottom_left, bottom_left + 1);
            push_triangle(mesh, top_left, bottom_left + 1, top_left + 1);
        }
    }
}

}  // namespace

MeshData make_uv_sphere(int segments, int rings, float radius) {
    require_divisions("uv sphere", "segments", segments, 3);
    require_divisions("uv sphere", "rings", rings, 2);
    require_size("uv sphere", "radius", radius);

    // Pole rows have one vertex per column (at its mid-u); the other rows repeat column 0 as
    // the seam column so UVs do not wrap.
    const auto columns = static_cast<std::uint32_t>(segments);
    const auto row_start = [&](int ring) -> std::uint32_t {
        return ring == 0 ? 0u : columns + static_cast<std::uint32_t>(ring - 1) * (columns + 1);
    };

    MeshData mesh;
    const std::size_t vertex_total = row_start(rings) + columns;
    mesh.positions.reserve(vertex_total);
    mesh.normals.reserve(vertex_total);
    mesh.tangents.reserve(vertex_total);
    mesh.uv0.reserve(vertex_total);

    // Angles in double so the float results stay accurate at 4096 divisions.
    const double two_pi = 2.0 * std::numbers::pi;
    for (int ring = 0; ring <= rings; ++ring) {
        const double v = static_cast<double>(ring) / rings;
        const bool pole = ring == 0 || ring == rings;
        // Exact values at the poles so every pole vertex has the same position and normal.
        const double sin_theta = pole ? 0.0 : std::sin(v * std::numbers::pi);
        const double cos_theta = ring == 0 ? 1.0 : ring == rings ? -1.0 : std::cos(v * std::numbers::pi);
        const int last_column = pole ? segments - 1 : segments;
        for (int column = 0; column <= last_column; ++column) {
            const double u = (column + (pole ? 0.5 : 0.0)) / segments;
            // The seam column reuses column 0's angle so the seam is watertight.
            const double phi = column == segments ? 0.0 : u * two_pi;
            const double sin_phi = std::sin(phi);
            const double cos_phi = std::cos(phi);
            // phi turns from +X toward -Z, so u grows to the right seen from outside.
            const glm::vec3 normal(static_cast<float>(sin_theta * cos_phi), static_cast<float>(cos_theta),
                                   static_cast<float>(-sin_theta * sin_phi));
            // dP/dphi without its sin(theta) factor: still defined at the poles.
            const glm::vec4 tangent(static_cast<float>(-sin_phi), 0.0f, static_cast<float>(-cos_phi), 1.0f);
            push_vertex(mesh, normal * radius, normal, tangent, glm::vec2(static_cast<float>(u), static_cast<float>(v)));
        }
    }

    for (int ring = 0; ring < rings; ++ring) {
        for (std::uint32_t column = 0; column < columns; ++column) {
            const std::uint32_t top_left = row_start(ring) + column;
            const std::uint32_t bottom_left = row_start(ring + 1) + column;
            // In the pole bands the pole vertex of this column stands in for both corners on
            // the pole side, so those bands have one triangle per column.
            if (ring == 0) {
                push_triangle(mesh, top_left, bottom_left, bottom_left + 1);
            } else if (ring == rings - 1) {
                push_triangle(mesh, top_left, bottom_left, top_left + 1);
            } else {
                push_triangle(mesh, top_left, bottom_left, bottom_left + 1);
                push_triangle(mesh, top_left, bottom_left + 1, top_left + 1);
            }
        }
    }
    compute_bounds(mesh);
    return mesh;
}

MeshData make_plane(float width, float height, int subdivisions) {
    require_size("plane", "width", width);
    require_size("plane", "height", height);
    require_divisions("plane", "subdivisions", subdivisions, 1);
    MeshData mesh;
    append_grid(
        mesh, subdivisions, subdivisions, {0, 0, 1}, {1, 0, 0, 1},
        [&](float s, float t) { return glm::vec3((s - 0.5f) * width, (0.5f - t) * height, 0.0f); },
        [](float s, float t) { return glm::vec2(s, t); });
    compute_bounds(mesh);
    return mesh;
}

MeshData make_cube(float size) {
    require_size("cube", "size", size);
    struct Face {
        glm::vec3 normal, right;  // right = +u direction; image up = cross(normal, right)
    };
    const Face faces[] = {
        {{1, 0, 0}, {0, 0, -1}}, {{-1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {1, 0, 0}},
        {{0, -1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}},  {{0, 0, -1}, {-1, 0, 0}},
    };
    MeshData mesh;
    const float half = 0.5f * size;
    for (const Face& face : faces) {
        const glm::vec3 up = glm::cross(face.normal, face.right);
        append_grid(
            mesh, 1, 1, face.normal, glm::vec4(face.right, 1.0f),
            [&](float s, float t) { return face.normal * half + face.right * ((s - 0.5f) * size) + up * ((0.5f - t) * size); },
            [](float s, float t) { return glm::vec2(s, t); });
    }
    compute_bounds(mesh);
    return mesh;
}

MeshData make_mirrored_uv_plane(float width, float height, int subdivisions) {
    require_size("mirrored uv plane", "width", width);
    require_size("mirrored uv plane", "height", height);
    require_divisions("mirrored uv plane", "subdivisions", subdivisions, 2);
    if (subdivisions % 2 != 0)
        throw Error("mirrored uv plane: subdivisions must be even (the mirror line is a grid line), got " +
                    std::to_string(subdivisions));
    MeshData mesh;
    const int half_cols = subdivisions / 2;
    const float half_width = 0.5f * width;
    const auto y_at = [&](float t) { return (0.5f - t) * height; };
    // Left half: x from -width/2 to 0 while u falls from 1 to 0, so +u points along -X.
    append_grid(
        mesh, half_cols, subdivisions, {0, 0, 1}, {-1, 0, 0, -1},
        [&](float s, float t) { return glm::vec3((s - 1.0f) * half_width, y_at(t), 0.0f); },
        [](float s, float t) { return glm::vec2(1.0f - s, t); });
    append_grid(
        mesh, half_cols, subdivisions, {0, 0, 1}, {1, 0, 0, 1},
        [&](float s, float t) { return glm::vec3(s * half_width, y_at(t), 0.0f); },
        [](float s, float t) { return glm::vec2(s, t); });
    compute_bounds(mesh);
    return mesh;
}

}  // namespace eclat
