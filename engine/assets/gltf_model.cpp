#include "assets/gltf_model.hpp"

#include <cstdint>
#include <set>
#include <string>

#include "assets/gltf_guard.hpp"
#include "assets/gltf_paths.hpp"
#include "core/error.hpp"

namespace eclat::gltf_detail {

namespace {

const std::set<std::string>& supported_extensions() {
    static const std::set<std::string> s = {
        "KHR_draco_mesh_compression",      "KHR_lights_punctual",     "KHR_texture_transform", "KHR_mesh_quantization",
        "KHR_materials_emissive_strength", "EXT_mesh_gpu_instancing", "KHR_materials_ior",     "KHR_materials_specular",
        "ECLAT_materials_height"};
    return s;
}

// Keeps encoded image bytes for our own (parallel, OpenImageIO) decoding.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// tinygltf 2.7 refuses a .gltf buffer without `uri` even when no bufferView uses it, which is
// legal (the data may come from an extension: EXT_meshopt_compression's fallback buffers look
// so). Such buffers reach tinygltf as a one-byte data: URI, which nothing reads; returns the
// JSON text to parse, empty when the file's own text will do.
std::string text_without_unused_uriless_buffers(const GltfSource& source, GltfAsset& asset) {
    const Json& root = source.json.root();
    const Json* buffers = member_array(root, "buffers");
    if (source.glb || !buffers) return {};
    std::set<std::uint64_t> used;
    if (const Json* views = member_array(root, "bufferViews"))
        for (const Json& view : *views)
            if (auto buffer = member_unsigned(view, "buffer")) used.insert(*buffer);
    Json patched;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        const Json& b = (*buffers)[i];
        if (!b.is_object() || b.contains("uri") || used.count(i)) continue;
        if (patched.is_null()) patched = root;
        patched["buffers"][i]["byteLength"] = 1;
        patched["buffers"][i]["uri"] = "data:application/octet-stream;base64,AA==";
        asset.warnings.push_back("/buffers/" + std::to_string(i) + ": no uri and no bufferView uses it; ignored");
    }
    return patched.is_null() ? std::string() : patched.dump();
}

}  // namespace

void parse_model(const GltfSource& source, tinygltf::Model& model, GltfAsset& asset) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keep_image_bytes, nullptr);
    // Every file tinygltf opens passes the same policy as ours (it joins base + uri itself).
    loader.SetFsCallbacks(
        {&policy_file_exists, &identity_expand_path, &policy_read_whole_file, nullptr, const_cast<PathPolicy*>(&source.paths)});
    std::string err, warn_text;
    const std::string base = source.file.parent_path().string();
    const std::string patched = text_without_unused_uriless_buffers(source, asset);
    const std::string& bytes = patched.empty() ? source.bytes : patched;
    bool ok = source.glb
                  ? loader.LoadBinaryFromMemory(&model, &err, &warn_text, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                static_cast<unsigned>(bytes.size()), base)
                  : loader.LoadASCIIFromString(&model, &err, &warn_text, bytes.data(), static_cast<unsigned>(bytes.size()), base);
    if (!ok) {
        explain_refusal(source);
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
        if (err.size() > 300) err = err.substr(0, 300) + "...";  // it can quote a whole data: URI
        for (auto& c : err)
            if (c == '\n') c = ';';
        throw Error({source.file.string()}, "invalid glTF: " + (err.empty() ? std::string("tinygltf could not parse it") : err));
    }
    if (!warn_text.empty()) asset.warnings.push_back(": " + warn_text.substr(0, warn_text.find_last_not_of('\n') + 1));
}

void check_extensions(GltfContext& ctx) {
    const tinygltf::Model& model = ctx.model;
    ctx.asset.extensions_used = model.extensionsUsed;
    for (std::size_t i = 0; i < model.extensionsRequired.size(); ++i) {
        const std::string& e = model.extensionsRequired[i];
        if (!supported_extensions().count(e))
            ctx.fail("/extensionsRequired/" + std::to_string(i), "required extension '" + e + "' is not supported");
    }
    for (const auto& e : model.extensionsUsed)
        if (!supported_extensions().count(e)) ctx.warn("/extensionsUsed", "extension '" + e + "' is not supported; ignored");
}

}  // namespace eclat::gltf_detail
