#include "assets/gltf_paths.hpp"

#include <fstream>

#include "assets/buffer_memory.hpp"
#include "core/limits.hpp"
#include "core/path_policy.hpp"

namespace eclat::gltf_detail {

std::filesystem::path named_path(const GltfSource& source, const std::string& named, const std::string& pointer) {
    ResolvedPath r = source.paths.resolve(source.file.parent_path(), named);
    if (!r.refusal.empty()) source.fail(pointer, r.refusal);
    return r.path;
}

std::filesystem::path uri_path(const GltfSource& source, const std::string& uri, const std::string& pointer) {
    // The scheme is judged as written: "file%3A..." decodes to a relative name, "file:..." does not.
    const std::string scheme = uri_scheme(uri);
    if (!scheme.empty()) source.fail(pointer, source.paths.resolve(source.file.parent_path(), uri).refusal);
    return named_path(source, url_decode(uri), pointer);
}

void check_named_paths(const GltfSource& source) {
    const Json& root = source.json.root();
    auto check_uris = [&](const char* array) {
        const Json* items = member_array(root, array);
        for (std::size_t i = 0; items && i < items->size(); ++i) {
            const Json& item = (*items)[i];
            if (!item.is_object()) continue;
            auto uri = item.find("uri");
            if (uri == item.end() || !uri->is_string()) continue;
            const std::string text = uri->get<std::string>();
            if (text.empty() || text.rfind("data:", 0) == 0) continue;  // decoded in memory, never opened
            uri_path(source, text, "/" + std::string(array) + "/" + std::to_string(i) + "/uri");
        }
    };
    check_uris("buffers");
    check_uris("images");
    if (const Json* materials = member_array(root, "materials"))
        for (std::size_t i = 0; i < materials->size(); ++i) {
            const Json& m = (*materials)[i];
            if (!m.is_object() || !m.contains("extras") || !m.at("extras").is_object()) continue;
            const Json& extras = m.at("extras");
            auto h = extras.find("height_texture");
            if (h != extras.end() && h->is_string())
                named_path(source, h->get<std::string>(), "/materials/" + std::to_string(i) + "/extras/height_texture");
        }
}

bool policy_file_exists(const std::string& path, void* user_data) {
    const auto* policy = static_cast<const PathPolicy*>(user_data);
    if (!policy->allows(path)) return false;
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

// tinygltf's ReadWholeFile (same messages), refusing what the policy does not allow, with the
// buffer from allocate_bytes(): a .bin of a few MiB is then not faulted in page by page.
bool policy_read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user_data) {
    const auto* policy = static_cast<const PathPolicy*>(user_data);
    if (!policy->allows(path)) {
        if (err) *err += "File outside the allowed roots : " + path + "\n";
        return false;
    }
    std::ifstream f(path.c_str(), std::ifstream::binary);
    if (!f) {
        if (err) *err += "File open error : " + path + "\n";
        return false;
    }
    f.seekg(0, f.end);
    const std::streamoff size = f.tellg();
    f.seekg(0, f.beg);
    if (size < 0) {
        if (err) *err += "Invalid file size : " + path + " (does the path point to a directory?)";
        return false;
    }
    if (size == 0) {
        if (err) *err += "File is empty : " + path + "\n";
        return false;
    }
    if (static_cast<std::uint64_t>(size) > limit(Limit::file_bytes)) {
        if (err) *err += path + ": " + over_limit(Limit::file_bytes, static_cast<std::uint64_t>(size)) + "\n";
        return false;
    }
    allocate_bytes(*out, static_cast<std::size_t>(size));
    f.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
    return true;
}

std::string identity_expand_path(const std::string& path, void*) { return path; }

}  // namespace eclat::gltf_detail
