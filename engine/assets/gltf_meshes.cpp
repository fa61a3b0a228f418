#include "assets/gltf_meshes.hpp"

#include <cmath>
#include <optional>

#include "assets/gltf_accessors.hpp"
#include "assets/tangents.hpp"

namespace eclat::gltf_detail {

namespace {

std::vector<glm::vec4> attribute(GltfContext& ctx, const tinygltf::Primitive& prim, const std::string& name, const std::string& p,
                                 std::size_t expected_count) {
    auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) return {};
    std::string ap = p + "/attributes/" + name;
    if (it->second < 0 || static_cast<std::size_t>(it->second) >= ctx.model.accessors.size())
        ctx.fail(ap, "accessor " + std::to_string(it->second) + " does not exist");
    auto values = read_floats(ctx.model, it->second, [&](const std::string&, const std::string& m) { ctx.fail(ap, m); });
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
            ctx.fail(p + "/attributes", "material '" + material.name + "' samples a texture with TEXCOORD_" +
                                            std::to_string(s.uv_set) + ", which this primitive lacks");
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
    if (!prim.attributes.count("POSITION")) ctx.fail(p + "/attributes", "primitive has no POSITION");
    std::vector<glm::vec4> pos = attribute(ctx, prim, "POSITION", p, 0);
    MeshData m;
    m.positions.reserve(pos.size());
    for (const auto& v : pos) {
        if (!std::isfinite(v.x + v.y + v.z)) ctx.fail(p + "/attributes/POSITION", "contains a non-finite value");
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
            if (!prim.targets.empty()) ctx.warn(p + "/targets", "morph targets are not played; drawing the rest pose");
        }
        asset.meshes.push_back(std::move(out));
    }
}

}  // namespace eclat::gltf_detail
