#include "assets/gltf_guard.hpp"

#include <cstdint>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>

#include "assets/gltf_paths.hpp"
#include "assets/gltf_tinygltf.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"

namespace eclat::gltf_detail {

namespace {

// tinygltf copies an image's bufferView out of its buffer without a range check, so that is
// checked first, in the JSON (a buffer tinygltf accepts holds exactly byteLength bytes).
void check_image_views(const GltfSource& source) {
    const Json& root = source.json.root();
    const Json* images = member_array(root, "images");
    if (!images) return;
    const Json* views = member_array(root, "bufferViews");
    const Json* buffers = member_array(root, "buffers");
    for (std::size_t i = 0; i < images->size(); ++i) {
        auto view = member_unsigned((*images)[i], "bufferView");
        if (!view) continue;
        if (!views || *view >= views->size())
            source.fail("/images/" + std::to_string(i) + "/bufferView",
                        "bufferView " + std::to_string(*view) + " does not exist");
        const Json& bv = (*views)[*view];
        const std::string vp = "/bufferViews/" + std::to_string(*view);
        auto buffer = member_unsigned(bv, "buffer");
        if (!buffer) continue;
        if (!buffers || *buffer >= buffers->size())
            source.fail(vp + "/buffer", "buffer " + std::to_string(*buffer) + " does not exist");
        auto size = member_unsigned((*buffers)[*buffer], "byteLength");
        auto length = member_unsigned(bv, "byteLength");
        std::uint64_t offset = member_unsigned(bv, "byteOffset").value_or(0);
        if (size && length && (offset + *length > *size || offset + *length < offset))
            source.fail(vp, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(*length) +
                                " runs past buffer " + std::to_string(*buffer) + " (" + std::to_string(*size) + " bytes)");
    }
}

// Extension fields we read through tinygltf's GetNumberAsInt(), which converts any number to
// int (undefined behaviour for 1e300): each must be a whole number in range, checked here.
void check_extension_indices(const GltfSource& source) {
    const Json& root = source.json.root();
    auto require_index = [&](const Json& object, const char* key, const std::string& pointer) {
        if (!object.is_object() || !object.contains(key)) return;
        const Json& v = object.at(key);
        if (!v.is_number_unsigned() || v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT32_MAX))
            source.fail(pointer + "/" + key, "expected a non-negative whole number (an index), found " + v.dump());
    };
    auto extension = [](const Json& object, const char* name) -> const Json* {
        if (!object.is_object() || !object.contains("extensions") || !object.at("extensions").is_object()) return nullptr;
        const Json& e = object.at("extensions");
        return e.contains(name) && e.at(name).is_object() ? &e.at(name) : nullptr;
    };
    if (const Json* nodes = member_array(root, "nodes"))
        for (std::size_t i = 0; i < nodes->size(); ++i) {
            const std::string p = "/nodes/" + std::to_string(i) + "/extensions";
            if (const Json* light = extension((*nodes)[i], "KHR_lights_punctual"))
                require_index(*light, "light", p + "/KHR_lights_punctual");
            if (const Json* inst = extension((*nodes)[i], "EXT_mesh_gpu_instancing"))
                if (inst->contains("attributes") && inst->at("attributes").is_object())
                    for (const auto& [name, value] : inst->at("attributes").items())
                        require_index(inst->at("attributes"), name.c_str(), p + "/EXT_mesh_gpu_instancing/attributes");
        }
    if (const Json* materials = member_array(root, "materials"))
        for (std::size_t i = 0; i < materials->size(); ++i)
            if (const Json* height = extension((*materials)[i], "ECLAT_materials_height"))
                if (height->contains("heightTexture")) {
                    const std::string p = "/materials/" + std::to_string(i) + "/extensions/ECLAT_materials_height/heightTexture";
                    require_index(height->at("heightTexture"), "index", p);
                    require_index(height->at("heightTexture"), "texCoord", p);
                }
}

// The bytes of buffer `index` as tinygltf will see them: the .glb's BIN chunk, a data: URI
// (base64) or a file next to the glTF; empty when it cannot be read (tinygltf then refuses
// the file with its own message).
std::string buffer_bytes(const GltfSource& source, std::size_t index) {
    const Json& b = (*member_array(source.json.root(), "buffers"))[index];
    if (!b.contains("uri") || !b.at("uri").is_string()) {
        if (!source.glb || !source.glb->has_bin || index != 0) return {};
        std::size_t start = 20 + source.glb->json_length + 8;
        return start <= source.bytes.size() ? source.bytes.substr(start, source.glb->bin_length) : std::string();
    }
    const std::string uri = b.at("uri").get<std::string>();
    if (uri.rfind("data:", 0) == 0) {
        std::size_t comma = uri.find(',');
        return comma == std::string::npos ? std::string() : decode_base64(uri.substr(comma + 1));
    }
    const std::filesystem::path path = uri_path(source, uri, "/buffers/" + std::to_string(index) + "/uri");
    try {
        return read_text_file(path);
    } catch (const Error&) {
        return {};
    }
}

// tinygltf's Draco path (ParseDracoExtension) indexes bufferViews, buffers and accessors
// with the extension's values unchecked: a bad index reads past its vectors. Checked here,
// in the JSON, before tinygltf sees the file.
void check_draco_extensions(const GltfSource& source) {
    const Json& root = source.json.root();
    const Json* meshes = member_array(root, "meshes");
    if (!meshes) return;
    const Json* views = member_array(root, "bufferViews");
    const Json* buffers = member_array(root, "buffers");
    const Json* accessors = member_array(root, "accessors");
    const std::size_t accessor_count = accessors ? accessors->size() : 0;
    for (std::size_t m = 0; m < meshes->size(); ++m) {
        const Json* prims = member_array((*meshes)[m], "primitives");
        if (!prims) continue;
        for (std::size_t k = 0; k < prims->size(); ++k) {
            const Json& prim = (*prims)[k];
            const std::string pp = "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(k);
            if (!prim.is_object() || !prim.contains("extensions") || !prim.at("extensions").is_object()) continue;
            const Json& exts = prim.at("extensions");
            if (!exts.contains("KHR_draco_mesh_compression")) continue;
            const Json& draco = exts.at("KHR_draco_mesh_compression");
            const std::string dp = pp + "/extensions/KHR_draco_mesh_compression";
            auto view = member_unsigned(draco, "bufferView");
            if (!view) source.fail(dp + "/bufferView", "expected the index of the bufferView holding the compressed data");
            if (!views || *view >= views->size())
                source.fail(dp + "/bufferView", "bufferView " + std::to_string(*view) + " does not exist");
            const Json& bv = (*views)[*view];
            const std::string vp = "/bufferViews/" + std::to_string(*view);
            auto buffer = member_unsigned(bv, "buffer");
            if (!buffer || !buffers || *buffer >= buffers->size())
                source.fail(vp + "/buffer", "the Draco data's bufferView names no existing buffer");
            auto size = member_unsigned((*buffers)[*buffer], "byteLength");
            auto length = member_unsigned(bv, "byteLength");
            std::uint64_t offset = member_unsigned(bv, "byteOffset").value_or(0);
            if (!size || !length || offset + *length > *size || offset + *length < offset)
                source.fail(vp, "the Draco data's bufferView runs past buffer " + std::to_string(*buffer));
            if (prim.contains("indices")) {
                auto indices = member_unsigned(prim, "indices");
                if (!indices || *indices >= accessor_count) source.fail(pp + "/indices", "accessor does not exist");
            }
            const Json* attributes = draco.contains("attributes") && draco.at("attributes").is_object() ? &draco.at("attributes")
                                                                                                        : nullptr;
            const Json* prim_attributes = prim.contains("attributes") && prim.at("attributes").is_object()
                                              ? &prim.at("attributes")
                                              : nullptr;
            if (!attributes) source.fail(dp + "/attributes", "expected an object mapping attribute names to Draco ids");
            for (const auto& [name, id] : attributes->items()) {
                if (!id.is_number_unsigned() || id.get<std::uint64_t>() > static_cast<std::uint64_t>(INT32_MAX))
                    source.fail(dp + "/attributes/" + pointer_token(name), "expected a Draco attribute id (a whole number)");
                if (!prim_attributes || !prim_attributes->contains(name))
                    source.fail(dp + "/attributes/" + pointer_token(name),
                                "the primitive has no attribute '" + name + "' for it");
                auto accessor = member_unsigned(*prim_attributes, name.c_str());
                if (!accessor || *accessor >= accessor_count)
                    source.fail(pp + "/attributes/" + pointer_token(name), "accessor does not exist");
            }
            // tinygltf dereferences the attribute Draco returns for each id without a null
            // check, so the ids must exist in the compressed data: decode it once here.
            std::string data = buffer_bytes(source, *buffer);
            if (data.size() < offset + *length) continue;  // unreadable buffer: tinygltf's own error names it
            draco::DecoderBuffer in;
            in.Init(data.data() + offset, *length);
            draco::Decoder decoder;
            auto decoded = decoder.DecodeMeshFromBuffer(&in);
            if (!decoded.ok()) source.fail(dp, "the Draco data does not decode: " + decoded.status().error_msg_string());
            for (const auto& [name, id] : attributes->items())
                if (!decoded.value()->GetAttributeByUniqueId(static_cast<std::uint32_t>(id.get<std::uint64_t>())))
                    source.fail(dp + "/attributes/" + pointer_token(name),
                                "the Draco data has no attribute with id " + std::to_string(id.get<std::uint64_t>()));
        }
    }
}

// tinygltf reports a missing required property or an unknown accessor type without saying
// which object lacks it: found here, in the JSON, with its pointer (glTF 2.0 schema's
// "required" lists for the objects tinygltf refuses without them).
void explain_missing_properties(const GltfSource& source) {
    const Json& root = source.json.root();
    if (!root.is_object() || !root.contains("asset") || !root.at("asset").is_object())
        source.fail("/asset", "the required \"asset\" object is missing");
    if (!root.at("asset").contains("version")) source.fail("/asset/version", "the required \"version\" is missing");
    static const std::pair<const char*, std::vector<const char*>> required[] = {
        {"accessors", {"componentType", "count", "type"}},
        {"bufferViews", {"buffer", "byteLength"}},
        {"buffers", {"byteLength"}},
        {"cameras", {"type"}},
        {"meshes", {"primitives"}},
        {"skins", {"joints"}},
        {"animations", {"channels", "samplers"}},
    };
    for (const auto& [array_key, keys] : required) {
        const Json* array = member_array(root, array_key);
        for (std::size_t i = 0; array && i < array->size(); ++i)
            for (const char* key : keys)
                if ((*array)[i].is_object() && !(*array)[i].contains(key))
                    source.fail("/" + std::string(array_key) + "/" + std::to_string(i),
                                "the required \"" + std::string(key) + "\" is missing");
    }
    static const std::set<std::string> types = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    const Json* accessors = member_array(root, "accessors");
    for (std::size_t i = 0; accessors && i < accessors->size(); ++i) {
        const Json& type = (*accessors)[i].at("type");
        if (!type.is_string() || !types.count(type.get<std::string>()))
            source.fail("/accessors/" + std::to_string(i) + "/type",
                        type.dump() + " is not an accessor type (SCALAR, VEC2-4, MAT2-4)");
    }
}

}  // namespace

void check_before_tinygltf(const GltfSource& source) {
    check_image_views(source);
    check_extension_indices(source);
    check_draco_extensions(source);
}

void explain_refusal(const GltfSource& source) {
    explain_missing_properties(source);
    const Json& root = source.json.root();
    const std::optional<GlbLayout>& glb = source.glb;
    const Json* accessors = member_array(root, "accessors");
    const Json* views = member_array(root, "bufferViews");
    if (const Json* buffers = member_array(root, "buffers")) {
        for (std::size_t i = 0; i < buffers->size(); ++i) {
            const Json& b = (*buffers)[i];
            const std::string p = "/buffers/" + std::to_string(i);
            auto want = member_unsigned(b, "byteLength");
            if (!want) {
                if (b.is_object() && !b.contains("byteLength")) source.fail(p, "has no byteLength");
                continue;
            }
            const std::string w = std::to_string(*want);
            auto u = b.is_object() ? b.find("uri") : b.end();
            const std::string uri = b.is_object() && u != b.end() && u->is_string() ? u->get<std::string>() : "";
            if (uri.empty()) {
                if (!glb) source.fail(p, "has no uri (only a .glb's buffer may leave it out)");
                if (!glb->has_bin) source.fail(p, "has no uri and the .glb has no BIN chunk");
                if (*want > glb->bin_length)
                    source.fail(p + "/byteLength", "byteLength " + w + " is larger than the BIN chunk (" +
                                                       std::to_string(glb->bin_length) + " bytes)");
            } else if (uri.rfind("data:", 0) == 0) {
                const std::size_t comma = uri.find(',');
                const std::string head = uri.substr(5, comma == std::string::npos ? std::string::npos : comma - 5);
                if (comma == std::string::npos || head.size() < 7 || head.compare(head.size() - 7, 7, ";base64") != 0)
                    source.fail(p + "/uri", "data: URI is not base64");
                // The media types tinygltf decodes.
                static const std::set<std::string> readable = {"application/octet-stream",
                                                               "application/gltf-buffer",
                                                               "image/jpeg",
                                                               "image/png",
                                                               "image/bmp",
                                                               "image/gif",
                                                               "text/plain"};
                const std::string mime = head.substr(0, head.size() - 7);
                if (!readable.count(mime))
                    source.fail(p + "/uri", "data: URI media type '" + mime + "' is not application/octet-stream");
                const std::size_t chars = uri.size() - comma - 1;
                std::size_t pad = 0;
                while (pad < 2 && pad < chars && uri[uri.size() - 1 - pad] == '=') ++pad;
                const std::size_t have = (chars - pad) * 3 / 4;
                if (have != *want)
                    source.fail(p + "/byteLength",
                                "its data: URI holds " + std::to_string(have) + " bytes but byteLength is " + w);
            } else {
                const std::filesystem::path path = uri_path(source, uri, p + "/uri");
                std::error_code ec;
                if (!std::filesystem::is_regular_file(path, ec)) source.fail(p + "/uri", "buffer file '" + uri + "' not found");
                const auto size = std::filesystem::file_size(path, ec);
                if (!ec && size != *want)
                    source.fail(p + "/byteLength", uri + " has " + std::to_string(size) + " bytes but byteLength is " + w);
            }
        }
    }
    if (views) {
        for (std::size_t i = 0; i < views->size(); ++i) {
            auto stride = member_unsigned((*views)[i], "byteStride");
            if (stride && (*stride > 252 || *stride % 4 != 0))
                source.fail("/bufferViews/" + std::to_string(i) + "/byteStride",
                            "byteStride " + std::to_string(*stride) + " must be a multiple of 4 in 4..252");
        }
    }
    const Json* meshes = member_array(root, "meshes");
    for (std::size_t m = 0; meshes && m < meshes->size(); ++m) {
        const Json* prims = member_array((*meshes)[m], "primitives");
        for (std::size_t k = 0; prims && k < prims->size(); ++k) {
            auto index = member_unsigned((*prims)[k], "indices");
            if (!index) continue;
            if (!accessors || *index >= accessors->size())
                source.fail("/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(k) + "/indices",
                            "accessor " + std::to_string(*index) + " does not exist");
            const std::string ap = "/accessors/" + std::to_string(*index);
            auto view = member_unsigned((*accessors)[*index], "bufferView");
            if (!view) source.fail(ap, "an index accessor needs a bufferView");
            const std::size_t view_count = views ? views->size() : 0;
            if (*view >= view_count)
                source.fail(ap + "/bufferView", "bufferView " + std::to_string(*view) + " does not exist (the file has " +
                                                    std::to_string(view_count) + ")");
        }
    }
}

}  // namespace eclat::gltf_detail
