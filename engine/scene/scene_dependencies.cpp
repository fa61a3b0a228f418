#include "scene/scene_dependencies.hpp"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include <nlohmann/json.hpp>

#include "core/file_io.hpp"

namespace eclat {

namespace fs = std::filesystem;

namespace {
// The JSON text of a .gltf file, or the JSON chunk of a .glb (12-byte header, then chunk 0:
// length, type "JSON", bytes).
std::string gltf_json_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) return bytes;
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (bytes.compare(16, 4, "JSON") != 0 || length > bytes.size() - 20) return {};
    return bytes.substr(20, length);
}

// "%20" → " " (glTF URIs are URI-encoded; file names are not).
std::string percent_decode(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}
}  // namespace

std::vector<fs::path> gltf_external_files(const fs::path& gltf_file) {
    std::vector<fs::path> out;
    nlohmann::json root = nlohmann::json::parse(gltf_json_text(gltf_file), nullptr, /*allow_exceptions=*/false);
    if (!root.is_object()) return out;
    for (const char* array : {"buffers", "images"}) {
        auto it = root.find(array);
        if (it == root.end() || !it->is_array()) continue;
        for (const auto& item : *it) {
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            std::string uri = item["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) continue;
            out.push_back((gltf_file.parent_path() / percent_decode(uri)).lexically_normal());
        }
    }
    return out;
}

void add_scene_dependencies(Scene& scene) {
    std::vector<fs::path>& deps = scene.dependencies;
    deps.push_back(scene.file);
    deps.push_back(scene.pipeline);
    for (const std::string& f : scene.image_files) {
        std::error_code ec;
        // glTF images are named "model.gltf: uri" (not a path); they come from the glTF below.
        if (fs::is_regular_file(f, ec)) deps.emplace_back(f);
    }
    std::set<std::string> sources;
    scene.world.view<SourceRef>().each([&](Entity, const SourceRef& s) { sources.insert(s.file); });
    for (const std::string& f : sources) {
        if (f.empty()) continue;
        deps.emplace_back(f);
        std::string ext = lowercase_extension(f);
        if (ext == ".gltf" || ext == ".glb")
            for (fs::path& e : gltf_external_files(f)) deps.push_back(std::move(e));
    }
    std::set<fs::path> seen;
    std::vector<fs::path> unique;
    for (fs::path& p : deps) {
        if (p.empty()) continue;
        std::error_code ec;
        fs::path a = fs::absolute(p, ec).lexically_normal();
        if (seen.insert(a).second) unique.push_back(std::move(a));
    }
    deps = std::move(unique);
}

}  // namespace eclat
