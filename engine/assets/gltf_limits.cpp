#include "assets/gltf_limits.hpp"

#include "core/limits.hpp"

namespace eclat::gltf_detail {

void check_count_limits(const GltfSource& source) {
    const Json& root = source.json.root();
    const Json* accessors = member_array(root, "accessors");
    // The count of accessor `index` when the JSON gives one (tinygltf refuses the rest itself).
    auto count_of = [&](const Json& index) -> std::optional<std::uint64_t> {
        if (!accessors || !index.is_number_unsigned() || index.get<std::uint64_t>() >= accessors->size()) return std::nullopt;
        return member_unsigned((*accessors)[index.get<std::size_t>()], "count");
    };
    auto check = [&](Limit limit_id, std::uint64_t count, const std::string& pointer, const std::string& what) {
        if (count > limit(limit_id)) source.fail(pointer, what + over_limit(limit_id, count));
    };
    for (std::size_t i = 0; accessors && i < accessors->size(); ++i)
        if (auto count = member_unsigned((*accessors)[i], "count"))
            check(Limit::accessor_elements, *count, "/accessors/" + std::to_string(i) + "/count", "count: ");

    if (const Json* meshes = member_array(root, "meshes"))
        for (std::size_t m = 0; m < meshes->size(); ++m) {
            const Json* prims = member_array((*meshes)[m], "primitives");
            for (std::size_t k = 0; prims && k < prims->size(); ++k) {
                const Json& prim = (*prims)[k];
                const std::string p = "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(k);
                if (!prim.is_object()) continue;
                if (prim.contains("attributes") && prim.at("attributes").is_object() &&
                    prim.at("attributes").contains("POSITION"))
                    if (auto count = count_of(prim.at("attributes").at("POSITION")))
                        check(Limit::vertices, *count, p + "/attributes/POSITION", "");
                if (prim.contains("indices"))
                    if (auto count = count_of(prim.at("indices"))) check(Limit::indices, *count, p + "/indices", "");
                if (const Json* targets = member_array(prim, "targets"))
                    check(Limit::morph_targets, targets->size(), p + "/targets", "");
            }
        }

    if (const Json* skins = member_array(root, "skins"))
        for (std::size_t s = 0; s < skins->size(); ++s)
            if (const Json* joints = member_array((*skins)[s], "joints"))
                check(Limit::joints, joints->size(), "/skins/" + std::to_string(s) + "/joints", "");

    if (const Json* nodes = member_array(root, "nodes"))
        for (std::size_t n = 0; n < nodes->size(); ++n) {
            const Json& node = (*nodes)[n];
            if (!node.is_object() || !node.contains("extensions") || !node.at("extensions").is_object()) continue;
            const Json& ext = node.at("extensions");
            if (!ext.contains("EXT_mesh_gpu_instancing") || !ext.at("EXT_mesh_gpu_instancing").is_object()) continue;
            const Json& inst = ext.at("EXT_mesh_gpu_instancing");
            if (!inst.contains("attributes") || !inst.at("attributes").is_object()) continue;
            for (const auto& [name, index] : inst.at("attributes").items())
                if (auto count = count_of(index))
                    check(Limit::instances, *count,
                          "/nodes/" + std::to_string(n) + "/extensions/EXT_mesh_gpu_instancing/attributes/" + pointer_token(name),
                          "");
        }
}

}  // namespace eclat::gltf_detail
