#include "assets/gltf_meshes.hpp"

#include <cmath>
#include <optional>

#include "assets/gltf_accessors.hpp"
#include "assets/tangents.hpp"

namespace eclat::gltf_detail {

namespace {

// The element type each vertex attribute must have (glTF 2.0 "Meshes"; morph target
// TANGENT deltas are VEC3). A wrong one would be read as the wrong vector: refused.
void check_attribute_type(GltfContext& ctx, const std::string& name, const tinygltf::Accessor& a, const std::string& ap) {
    const bool morph = ap.find("/targets/") != std::string::npos;
    auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
    const char* want = name == "POSITION" || name == "NORMAL"    ? "VEC3"
                       : name == "TANGENT"                       ? (morph ? "VEC3" : "VEC4")
                       : starts("TEXCOORD_")                     ? "VEC2"
                       : starts("JOINTS_") || starts("WEIGHTS_") ? "VEC4"
                                                                 : nullptr;
    static const char* names[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    const char* found = a.type >= 1 && a.type <= 4 ? names[a.type] : "a matrix";
    if (want && component_count(a.type) != (want[3] - '0')) ctx.fail(ap, name + " must be " + want + ", accessor is " + found);
    if (starts("COLOR_") && a.type != TINYGLTF_TYPE_VEC3 && a.type != TINYGLTF_TYPE_VEC4)
        ctx.fail(ap, name + " must be VEC3 or VEC4, accessor is " + found);
}

std::vector<glm::vec4> attribute(GltfContext& ctx, const tinygltf::Primitive& prim, const std::string& name, const std::string& p,
                                 std::size_t expected_count) {
    auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) return {};
    std::string ap = p + "/attributes/" + name;
    if (it->second < 0 || static_cast<std::size_t>(it->second) >= ctx.model.accessors.size())
        ctx.fail(ap, "accessor " + std::to_string(it->second) + " does not exist");
    check_attribute_type(ctx, name, ctx.model.accessors[static_cast<std::size_t>(it->second)], ap);
    auto values = read_floats(ctx.model, it->second, [&](const std::string&, const std::string& m) { ctx.fail(ap, m); });
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i].x + values[i].y + values[i].z + values[i].w))
            ctx.fail(ap, "accessor " + std::to_string(it->second) + " (/accessors/" + std::to_string(it->second) +
                             ") contains a non-finite value at element " + std::to_string(i));
    if (expected_count && values.size() != expected_count)
        ctx.fail(ap,
                 name + " has " + std::to_string(values.size()) + " elements but POSITION has " + std::to_string(expected_count));
    return values;
}

std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& in, int mode) {
    if (mode == TINYGLTF_MODE_TRIANGLES) return in;
    std::vector<std::uint32_t> out;
    for (std::size_t i = 2; i < in.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            out.insert(out.end(), {in[0], in[i - 1], in[i]});
        } else if (i % 2 == 0) {
            out.insert(out.end(), {in[i - 2], in[i - 1], in[i]});
        } else {
            out.insert(out.end(), {in[i - 1], in[i - 2], in[i]});  // keep CCW on odd strip triangles
        }
    }
    return out;
}

void check_uv_sets(GltfContext& ctx, const Material& material, const MeshData& m, const std::string& p) {
    for (int k = 0; k < kMapCount; ++k) {
        const TextureSlot& s = material.maps[k];
        if (s.image < 0) continue;
        bool has = s.uv_set == 0 ? !m.uv0.empty() : !m.uv1.empty();
        if (!has)
            ctx.fail(p + "/material", "material '" + material.name + "' samples a texture with TEXCOORD_" +
                                          std::to_string(s.uv_set) + ", which this primitive lacks");
    }
}

// JOINTS_n must be unsigned byte or short (glTF 2.0 "Skinned Mesh Attributes"); the eight
// weights are normalised to sum 1 (exporters round them; a vertex with none follows joint 0).
void read_skin_attributes(GltfContext& ctx, const tinygltf::Primitive& prim, const std::string& p, MeshData& m) {
    const std::size_t n = m.positions.size();
    auto joints = [&](const char* name) {
        std::vector<glm::u16vec4> out;
        auto it = prim.attributes.find(name);
        if (it == prim.attributes.end()) return out;
        std::vector<glm::vec4> values = attribute(ctx, prim, name, p, n);
        const auto& a = ctx.model.accessors[static_cast<std::size_t>(it->second)];
        if ((a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
             a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) ||
            a.normalized || a.type != TINYGLTF_TYPE_VEC4)
            ctx.fail(p + "/attributes/" + name, "joint indices must be VEC4 unsigned byte or unsigned short, not normalized");
        out.reserve(values.size());
        for (const auto& v : values) out.emplace_back(glm::u16vec4(v));
        return out;
    };
    m.joints0 = joints("JOINTS_0");
    m.joints1 = joints("JOINTS_1");
    m.weights0 = attribute(ctx, prim, "WEIGHTS_0", p, n);
    m.weights1 = attribute(ctx, prim, "WEIGHTS_1", p, n);
    if (m.joints0.empty() != m.weights0.empty()) ctx.fail(p + "/attributes", "JOINTS_0 and WEIGHTS_0 must come together");
    if (m.joints1.empty() != m.weights1.empty()) ctx.fail(p + "/attributes", "JOINTS_1 and WEIGHTS_1 must come together");
    if (!m.joints1.empty() && m.joints0.empty()) ctx.fail(p + "/attributes", "JOINTS_1 without JOINTS_0");
    for (std::size_t i = 0; i < m.weights0.size(); ++i) {
        glm::vec4& w0 = m.weights0[i];
        glm::vec4 zero(0.0f);
        glm::vec4& w1 = m.weights1.empty() ? zero : m.weights1[i];
        w0 = glm::max(w0, glm::vec4(0.0f));
        w1 = glm::max(w1, glm::vec4(0.0f));
        const float sum = w0.x + w0.y + w0.z + w0.w + w1.x + w1.y + w1.z + w1.w;
        if (!std::isfinite(sum)) ctx.fail(p + "/attributes/WEIGHTS_0", "contains a non-finite weight");
        if (sum > 0.0f) {
            w0 /= sum;
            w1 /= sum;
        } else {
            w0 = glm::vec4(1, 0, 0, 0);
        }
    }
}

// Morph targets: POSITION, NORMAL and TANGENT deltas (TANGENT deltas are xyz, no handedness).
void read_morph_targets(GltfContext& ctx, const tinygltf::Primitive& prim, const std::string& p, MeshData& m) {
    const std::size_t n = m.positions.size();
    for (std::size_t t = 0; t < prim.targets.size(); ++t) {
        const std::string tp = p + "/targets/" + std::to_string(t);
        MorphTarget target;
        for (const auto& [name, index] : prim.targets[t]) {
            const std::string ap = tp + "/" + name;
            if (name != "POSITION" && name != "NORMAL" && name != "TANGENT") {
                ctx.warn(ap, "only POSITION, NORMAL and TANGENT morph deltas are applied");
                continue;
            }
            std::vector<glm::vec4> values = read_floats(ctx.model, index,
                                                        [&](const std::string&, const std::string& msg) { ctx.fail(ap, msg); });
            if (values.size() != n)
                ctx.fail(ap, name + " has " + std::to_string(values.size()) + " elements but POSITION has " + std::to_string(n));
            std::vector<glm::vec3>& out = name == "POSITION" ? target.positions
                                          : name == "NORMAL" ? target.normals
                                                             : target.tangents;
            out.reserve(n);
            for (const auto& v : values) {
                if (!std::isfinite(v.x + v.y + v.z)) ctx.fail(ap, "contains a non-finite value");
                out.emplace_back(v);
            }
        }
        m.morph_targets.push_back(std::move(target));
    }
}

std::optional<MeshData> convert_primitive(GltfContext& ctx, const tinygltf::Primitive& prim, const std::string& p) {
    const tinygltf::Model& model = ctx.model;
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        static const char* names[] = {"points", "lines", "line loop", "line strip"};
        ctx.warn(p + "/mode", std::string("mode ") + (mode >= 0 && mode < 4 ? names[mode] : std::to_string(mode).c_str()) +
                                  " is not drawn; primitive skipped");
        return std::nullopt;
    }
    // Legal (an extension may supply positions), but there is nothing to draw.
    if (!prim.attributes.count("POSITION")) {
        ctx.warn(p + "/attributes", "no POSITION; primitive skipped");
        return std::nullopt;
    }
    std::vector<glm::vec4> pos = attribute(ctx, prim, "POSITION", p, 0);
    MeshData m;
    m.positions.reserve(pos.size());
    for (const auto& v : pos) {
        m.positions.emplace_back(v);
    }
    // Reserved: growing by doubling would allocate (and fault in) each stream ~17 times.
    auto convert = [&](const char* name, auto& out, auto element) {
        std::vector<glm::vec4> values = attribute(ctx, prim, name, p, pos.size());
        out.reserve(values.size());
        for (const auto& v : values) out.push_back(element(v));
    };
    convert("NORMAL", m.normals, [](const glm::vec4& v) { return glm::vec3(v); });
    convert("TANGENT", m.tangents, [](const glm::vec4& v) { return glm::vec4(glm::vec3(v), v.w < 0 ? -1.0f : 1.0f); });
    convert("TEXCOORD_0", m.uv0, [](const glm::vec4& v) { return glm::vec2(v); });
    convert("TEXCOORD_1", m.uv1, [](const glm::vec4& v) { return glm::vec2(v); });
    auto colors = attribute(ctx, prim, "COLOR_0", p, pos.size());
    if (!colors.empty()) {
        int comps = component_count(model.accessors[static_cast<std::size_t>(prim.attributes.at("COLOR_0"))].type);
        m.colors.reserve(colors.size());
        for (auto c : colors) m.colors.push_back(comps == 3 ? glm::vec4(glm::vec3(c), 1.0f) : c);
    }
    read_skin_attributes(ctx, prim, p, m);
    read_morph_targets(ctx, prim, p, m);
    for (const auto& [name, _] : prim.attributes)
        if ((name.rfind("JOINTS_", 0) == 0 || name.rfind("WEIGHTS_", 0) == 0) && name.back() != '0' && name.back() != '1')
            ctx.warn(p + "/attributes/" + name, "only eight joint influences (JOINTS_0/1, WEIGHTS_0/1) are used");
    for (const auto& [name, _] : prim.attributes)
        if (name.rfind("TEXCOORD_", 0) == 0 && name != "TEXCOORD_0" && name != "TEXCOORD_1")
            ctx.warn(p + "/attributes/" + name, "only two UV sets are used");

    std::vector<std::uint32_t> indices;
    if (prim.indices >= 0) {
        std::string ip = p + "/indices";
        indices = read_indices(model, prim.indices, [&](const std::string&, const std::string& msg) { ctx.fail(ip, msg); });
        for (std::uint32_t i : indices)
            if (i >= pos.size())
                ctx.fail(ip, "index " + std::to_string(i) + " is out of range for " + std::to_string(pos.size()) + " vertices");
    } else {
        indices.resize(pos.size());
        for (std::size_t i = 0; i < pos.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    m.indices = mode == TINYGLTF_MODE_TRIANGLES ? std::move(indices) : triangle_list(indices, mode);
    if (m.indices.size() % 3 != 0) m.indices.resize(m.indices.size() - m.indices.size() % 3);
    if (m.indices.empty()) {
        ctx.warn(p, "no complete triangle; primitive skipped");
        return std::nullopt;
    }
    if (m.normals.empty()) {
        generate_flat_normals(m);
        ctx.warn(p + "/attributes", "no NORMAL: flat normals generated");
    }
    const Material* material = prim.material >= 0 ? &ctx.asset.materials[static_cast<std::size_t>(prim.material)] : nullptr;
    if (material) check_uv_sets(ctx, *material, m, p);
    if (m.tangents.empty() && material && material->map(MapKind::normal).image >= 0)
        generate_tangents(m, material->map(MapKind::normal).uv_set);
    compute_bounds(m);
    validate(m);
    return m;
}

}  // namespace

void convert_meshes(GltfContext& ctx) {
    const tinygltf::Model& model = ctx.model;
    GltfAsset& asset = ctx.asset;
    for (std::size_t mi = 0; mi < model.meshes.size(); ++mi) {
        const tinygltf::Mesh& mesh = model.meshes[mi];
        GltfMesh out;
        out.name = mesh.name.empty() ? "mesh " + std::to_string(mi) : mesh.name;
        for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            std::string p = "/meshes/" + std::to_string(mi) + "/primitives/" + std::to_string(pi);
            const tinygltf::Primitive& prim = mesh.primitives[pi];
            if (prim.material >= 0 && static_cast<std::size_t>(prim.material) >= model.materials.size())
                ctx.fail(p + "/material", "material " + std::to_string(prim.material) + " does not exist");
            std::optional<MeshData> data = convert_primitive(ctx, prim, p);
            if (!data) continue;
            asset.triangle_count += data->triangle_count();
            asset.mesh_data.push_back(std::move(*data));
            out.primitives.push_back({static_cast<std::uint32_t>(asset.mesh_data.size() - 1), prim.material});
            if (prim.targets.size() != mesh.primitives.front().targets.size())
                ctx.fail(p + "/targets", "has " + std::to_string(prim.targets.size()) + " morph targets but primitive 0 has " +
                                             std::to_string(mesh.primitives.front().targets.size()) +
                                             " (every primitive of a mesh has the same targets)");
        }
        const std::size_t targets = mesh.primitives.empty() ? 0 : mesh.primitives.front().targets.size();
        out.weights.assign(targets, 0.0f);
        if (!mesh.weights.empty()) {
            if (mesh.weights.size() != targets)
                ctx.fail("/meshes/" + std::to_string(mi) + "/weights", "has " + std::to_string(mesh.weights.size()) +
                                                                           " weights but the mesh has " +
                                                                           std::to_string(targets) + " morph targets");
            for (std::size_t k = 0; k < targets; ++k) out.weights[k] = static_cast<float>(mesh.weights[k]);
        }
        asset.meshes.push_back(std::move(out));
    }
}

}  // namespace eclat::gltf_detail
