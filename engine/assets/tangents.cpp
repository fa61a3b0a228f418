#include "assets/tangents.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "core/error.hpp"

namespace eclat {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// MikkTSpace's NotZero: anything above the smallest normal float counts.
bool not_zero(float x) { return std::abs(x) > std::numeric_limits<float>::min(); }
bool not_zero(glm::vec3 v) { return not_zero(v.x) || not_zero(v.y) || not_zero(v.z); }
glm::vec3 normalize_if_not_zero(glm::vec3 v) { return not_zero(v) ? glm::normalize(v) : v; }
glm::vec3 project(glm::vec3 v, glm::vec3 n) { return v - glm::dot(n, v) * n; }

// Appends a copy of vertex v (every stream that is present) and returns its index.
std::uint32_t append_copy(MeshData& mesh, std::uint32_t v) {
    const auto copy = [v](auto& stream) {
        if (!stream.empty()) {
            const auto value = stream[v];  // by value: push_back may reallocate
            stream.push_back(value);
        }
    };
    copy(mesh.positions);
    copy(mesh.normals);
    copy(mesh.tangents);
    copy(mesh.uv0);
    copy(mesh.uv1);
    copy(mesh.colors);
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

// Stores one value per corner into `stream` (normals or tangents, already vertex-sized). A
// vertex keeps its first corner's value; a corner with a different value moves to a copy of
// the vertex, shared by later corners with that same value. Copies of v are chained through
// `next` so the search stays per vertex.
template <typename T>
void assign_per_corner(MeshData& mesh, std::vector<T> MeshData::*stream, const std::vector<T>& corner_values) {
    const std::size_t original = mesh.vertex_count();
    std::vector<bool> assigned(original, false);
    std::vector<std::uint32_t> next(original, kNone);
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
        const std::uint32_t v = mesh.indices[c];
        const T& value = corner_values[c];
        if (!assigned[v]) {
            (mesh.*stream)[v] = value;
            assigned[v] = true;
            continue;
        }
        std::uint32_t u = v;
        while ((mesh.*stream)[u] != value && next[u] != kNone) u = next[u];
        if ((mesh.*stream)[u] != value) {
            const std::uint32_t copy = append_copy(mesh, v);
            (mesh.*stream)[copy] = value;
            next[u] = copy;
            next.push_back(kNone);
            u = copy;
        }
        mesh.indices[c] = u;
    }
}

// MikkTSpace identifies vertices by value, not by index: equal position, normal and UV weld.
// Returns, per vertex, the first vertex with the same values (+0 and -0 weld, as in C).
std::vector<std::uint32_t> weld(const MeshData& mesh, const std::vector<glm::vec2>& uv) {
    using Key = std::array<std::uint32_t, 8>;
    struct Hash {
        std::size_t operator()(const Key& k) const {
            std::size_t h = 1469598103934665603ull;
            for (std::uint32_t x : k) h = (h ^ x) * 1099511628211ull;
            return h;
        }
    };
    std::unordered_map<Key, std::uint32_t, Hash> first;
    first.reserve(mesh.vertex_count());
    std::vector<std::uint32_t> rep(mesh.vertex_count());
    for (std::uint32_t v = 0; v < rep.size(); ++v) {
        const glm::vec3 p = mesh.positions[v], n = mesh.normals[v];
        const float values[8] = {p.x, p.y, p.z, n.x, n.y, n.z, uv[v].x, uv[v].y};
        Key key;
        for (int i = 0; i < 8; ++i) key[i] = std::bit_cast<std::uint32_t>(values[i] + 0.0f);
        rep[v] = first.try_emplace(key, v).first->second;
    }
    return rep;
}

constexpr unsigned kOrientPreserving = 1, kGroupWithAny = 2;  // MikkTSpace's triangle flags

struct Triangle {
    std::array<std::uint32_t, 3> v;  // welded vertex ids
    glm::vec3 os{0.0f}, ot{0.0f};    // unit dP/ds, dP/dt (MikkTSpace's s, t are our u, v)
    unsigned flags = kGroupWithAny;
    std::array<std::int32_t, 3> neighbour{-1, -1, -1};  // across edge i -> i+1
    std::array<std::int32_t, 3> group{-1, -1, -1};      // per corner
};

struct Group {
    std::uint32_t vertex;  // welded id the group is around
    bool orient_preserving;
    std::vector<std::uint32_t> triangles;
};

int corner_of(const Triangle& t, std::uint32_t vertex) { return t.v[0] == vertex ? 0 : t.v[1] == vertex ? 1 : 2; }

// MikkTSpace's InitTriInfo: eq. 18/19 of Mikkelsen's thesis, signed by the UV orientation.
void init_triangle(Triangle& t, const MeshData& mesh, const std::vector<glm::vec2>& uv) {
    const glm::vec3 d1 = mesh.positions[t.v[1]] - mesh.positions[t.v[0]];
    const glm::vec3 d2 = mesh.positions[t.v[2]] - mesh.positions[t.v[0]];
    const glm::vec2 t21 = uv[t.v[1]] - uv[t.v[0]];
    const glm::vec2 t31 = uv[t.v[2]] - uv[t.v[0]];
    const float signed_area = t21.x * t31.y - t21.y * t31.x;
    const glm::vec3 os = t31.y * d1 - t21.y * d2;
    const glm::vec3 ot = -t31.x * d1 + t21.x * d2;
    if (signed_area > 0) t.flags |= kOrientPreserving;
    if (!not_zero(signed_area)) return;
    const float sign = signed_area > 0 ? 1.0f : -1.0f;
    const float len_s = glm::length(os), len_t = glm::length(ot);
    if (not_zero(len_s)) t.os = (sign / len_s) * os;
    if (not_zero(len_t)) t.ot = (sign / len_t) * ot;
    const float area = std::abs(signed_area);
    if (not_zero(len_s / area) && not_zero(len_t / area)) t.flags &= ~kGroupWithAny;
}

// MikkTSpace's BuildNeighborsFast: edges sorted by (min id, max id, triangle); each edge pairs
// with the first later unpaired edge running the other way.
void find_neighbours(std::vector<Triangle>& tris) {
    struct Edge {
        std::uint32_t lo, hi, tri, edge;
    };
    std::vector<Edge> edges;
    edges.reserve(3 * tris.size());
    for (std::uint32_t f = 0; f < tris.size(); ++f)
        for (std::uint32_t i = 0; i < 3; ++i) {
            const std::uint32_t a = tris[f].v[i], b = tris[f].v[(i + 1) % 3];
            edges.push_back({std::min(a, b), std::max(a, b), f, i});
        }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& x, const Edge& y) { return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri); });
    for (std::size_t i = 0; i < edges.size(); ++i) {
        Triangle& a = tris[edges[i].tri];
        if (a.neighbour[edges[i].edge] != -1) continue;
        const std::uint32_t from = a.v[edges[i].edge];
        for (std::size_t j = i + 1; j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi; ++j) {
            Triangle& b = tris[edges[j].tri];
            if (b.v[(edges[j].edge + 1) % 3] == from && b.neighbour[edges[j].edge] == -1) {
                a.neighbour[edges[i].edge] = static_cast<std::int32_t>(edges[j].tri);
                b.neighbour[edges[j].edge] = static_cast<std::int32_t>(edges[i].tri);
                break;
            }
        }
    }
}

// MikkTSpace's Build4RuleGroups + AssignRecur: flood from each unassigned corner of a triangle
// with UV area through the triangles around that vertex (edge neighbours), keeping those with
// the same orientation. A zero-UV-area triangle takes the orientation of the first group that
// reaches it. An explicit stack (left neighbour first) visits in the recursion's order.
std::vector<Group> build_groups(std::vector<Triangle>& tris) {
    std::vector<Group> groups;
    std::vector<std::int32_t> stack;
    for (std::uint32_t f = 0; f < tris.size(); ++f) {
        for (int i = 0; i < 3; ++i) {
            if ((tris[f].flags & kGroupWithAny) != 0 || tris[f].group[i] != -1) continue;
            const auto g = static_cast<std::int32_t>(groups.size());
            groups.push_back({tris[f].v[i], (tris[f].flags & kOrientPreserving) != 0, {f}});
            tris[f].group[i] = g;
            stack = {tris[f].neighbour[(i + 2) % 3], tris[f].neighbour[i]};
            while (!stack.empty()) {
                const std::int32_t n = stack.back();
                stack.pop_back();
                if (n < 0) continue;
                Triangle& t = tris[n];
                const int k = corner_of(t, groups[g].vertex);
                if (t.group[k] != -1) continue;
                if ((t.flags & kGroupWithAny) != 0 && t.group[0] == -1 && t.group[1] == -1 && t.group[2] == -1)
                    t.flags = (t.flags & ~kOrientPreserving) | (groups[g].orient_preserving ? kOrientPreserving : 0u);
                if (((t.flags & kOrientPreserving) != 0) != groups[g].orient_preserving) continue;
                groups[g].triangles.push_back(static_cast<std::uint32_t>(n));
                t.group[k] = g;
                stack.push_back(t.neighbour[(k + 2) % 3]);
                stack.push_back(t.neighbour[k]);
            }
        }
    }
    return groups;
}

// MikkTSpace's EvalTspace: the group's dP/ds, each triangle's projected onto the vertex's
// normal plane and weighted by the triangle's angle at the vertex (also measured in that plane).
glm::vec3 group_tangent(const Group& group, const std::vector<Triangle>& tris, const MeshData& mesh, glm::vec3 n) {
    glm::vec3 sum(0.0f);
    for (std::uint32_t f : group.triangles) {
        const Triangle& t = tris[f];
        if ((t.flags & kGroupWithAny) != 0) continue;
        const int i = corner_of(t, group.vertex);
        const glm::vec3 p = mesh.positions[t.v[i]];
        const glm::vec3 e1 = normalize_if_not_zero(project(mesh.positions[t.v[(i + 2) % 3]] - p, n));
        const glm::vec3 e2 = normalize_if_not_zero(project(mesh.positions[t.v[(i + 1) % 3]] - p, n));
        const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
        sum += angle * normalize_if_not_zero(project(t.os, n));
    }
    return sum;
}

glm::vec3 unit_normal(glm::vec3 n) {
    const float len = glm::length(n);
    return len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f);
}

// Unit T orthogonal to n from t; where t has no usable direction, the one closest to +X (or
// +Z when n is close to X), which is where MikkTSpace's default tangent (1, 0, 0) points.
glm::vec3 orthonormal_tangent(glm::vec3 t, glm::vec3 n) {
    for (glm::vec3 candidate : {t, glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)}) {
        const glm::vec3 p = project(candidate, n);
        const float len = glm::length(p);
        if (len > 1e-3f * glm::length(candidate) && std::isfinite(len)) return p / len;
    }
    return {1, 0, 0};  // n itself is not finite
}

// MikkTSpace's tangent for every corner of mesh.indices, in the glTF convention (header).
std::vector<glm::vec4> corner_tangents(const MeshData& mesh, const std::vector<glm::vec2>& uv) {
    const std::vector<std::uint32_t> rep = weld(mesh, uv);
    const std::size_t corners = mesh.indices.size();
    // Triangles with two equal positions take no part; their corners copy a good one later.
    std::vector<Triangle> tris;
    std::vector<std::uint32_t> tri_of(corners / 3, kNone);
    for (std::size_t f = 0; f < corners / 3; ++f) {
        Triangle t;
        for (int i = 0; i < 3; ++i) t.v[i] = rep[mesh.indices[3 * f + i]];
        const auto& p = mesh.positions;
        if (p[t.v[0]] == p[t.v[1]] || p[t.v[0]] == p[t.v[2]] || p[t.v[1]] == p[t.v[2]]) continue;
        init_triangle(t, mesh, uv);
        tri_of[f] = static_cast<std::uint32_t>(tris.size());
        tris.push_back(t);
    }
    find_neighbours(tris);
    const std::vector<Group> groups = build_groups(tris);
    std::vector<glm::vec4> group_results(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const glm::vec3 n = unit_normal(mesh.normals[groups[g].vertex]);
        // MikkTSpace's sign is +1 for orientation-preserving UVs; glTF's w is its negation.
        const float w = groups[g].orient_preserving ? -1.0f : 1.0f;
        group_results[g] = glm::vec4(group_tangent(groups[g], tris, mesh, n), w);
    }
    // Corners outside every group keep MikkTSpace's default: (1, 0, 0), MikkTSpace sign -1.
    const glm::vec4 fallback(1, 0, 0, 1);
    std::vector<glm::vec4> result(corners, fallback);
    std::vector<std::uint32_t> first_good_corner(mesh.vertex_count(), kNone);
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t t = tri_of[c / 3];
        if (t == kNone) continue;
        const std::int32_t g = tris[t].group[c % 3];
        if (g >= 0) result[c] = group_results[g];
        std::uint32_t& first = first_good_corner[tris[t].v[c % 3]];
        if (first == kNone) first = static_cast<std::uint32_t>(c);
    }
    for (std::size_t c = 0; c < corners; ++c) {
        if (tri_of[c / 3] == kNone) {
            const std::uint32_t source = first_good_corner[rep[mesh.indices[c]]];
            if (source != kNone) result[c] = result[source];
        }
    }
    for (std::size_t c = 0; c < corners; ++c) {
        const glm::vec3 n = unit_normal(mesh.normals[mesh.indices[c]]);
        result[c] = glm::vec4(orthonormal_tangent(glm::vec3(result[c]), n), result[c].w);
    }
    return result;
}

}  // namespace

void generate_flat_normals(MeshData& mesh) {
    validate(mesh);
    std::vector<glm::vec3> face_normals(mesh.indices.size());
    for (std::size_t c = 0; c < mesh.indices.size(); c += 3) {
        // Double precision so tiny but valid triangles still normalise to unit length.
        const glm::dvec3 p0(mesh.positions[mesh.indices[c]]);
        const glm::dvec3 cross = glm::cross(glm::dvec3(mesh.positions[mesh.indices[c + 1]]) - p0,
                                            glm::dvec3(mesh.positions[mesh.indices[c + 2]]) - p0);
        const double len = glm::length(cross);
        const glm::vec3 n = len > 0.0 && std::isfinite(len) ? glm::vec3(cross / len) : glm::vec3(0, 0, 1);
        face_normals[c] = face_normals[c + 1] = face_normals[c + 2] = n;
    }
    mesh.tangents.clear();
    mesh.normals.assign(mesh.vertex_count(), glm::vec3(0, 0, 1));
    assign_per_corner(mesh, &MeshData::normals, face_normals);
}

void generate_tangents(MeshData& mesh, int uv_set) {
    if (uv_set != 0 && uv_set != 1) throw Error("generate_tangents: uv_set must be 0 or 1, got " + std::to_string(uv_set));
    validate(mesh);
    if (mesh.vertex_count() == 0) {
        mesh.tangents.clear();
        return;
    }
    const std::vector<glm::vec2>& uv = uv_set == 0 ? mesh.uv0 : mesh.uv1;
    if (mesh.normals.empty()) throw Error("generate_tangents: mesh has no normals (generate_flat_normals makes them)");
    if (uv.empty())
        throw Error("generate_tangents: mesh has no uv" + std::to_string(uv_set) + " (TEXCOORD_" + std::to_string(uv_set) +
                    ") to derive tangents from");
    const std::vector<glm::vec4> corners = corner_tangents(mesh, uv);
    // Unreferenced vertices still get a valid frame.
    mesh.tangents.resize(mesh.vertex_count());
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
        mesh.tangents[v] = glm::vec4(orthonormal_tangent(glm::vec3(1, 0, 0), unit_normal(mesh.normals[v])), 1.0f);
    assign_per_corner(mesh, &MeshData::tangents, corners);
}

}  // namespace eclat
