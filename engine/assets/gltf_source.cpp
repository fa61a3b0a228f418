#include "assets/gltf_source.hpp"

#include <cctype>
#include <cstring>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/limits.hpp"

namespace eclat::gltf_detail {

namespace {

// The .glb header and chunk table, checked as tinygltf checks them but with messages that say
// what is wrong (tinygltf's are "Invalid glTF binary.").
GlbLayout read_glb_layout(const std::string& bytes, const std::string& file) {
    auto u32 = [&](std::size_t at) {
        std::uint32_t v = 0;
        std::memcpy(&v, bytes.data() + at, 4);
        return static_cast<std::size_t>(v);
    };
    auto refuse = [&](const std::string& message) { throw Error({file}, message); };
    if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) refuse("not a binary glTF (the file does not start with 'glTF')");
    if (bytes.size() < 20)
        refuse("truncated: " + std::to_string(bytes.size()) + " bytes cannot hold the GLB and JSON chunk headers");
    if (u32(4) != 2) refuse("GLB version " + std::to_string(u32(4)) + " is not supported (only 2)");
    const std::size_t length = u32(8);
    if (length > bytes.size())
        refuse("truncated: the header says " + std::to_string(length) + " bytes but the file has " +
               std::to_string(bytes.size()));
    if (u32(16) != 0x4E4F534Au) refuse("the first chunk is not the JSON chunk");
    GlbLayout out;
    out.json_length = u32(12);
    if (out.json_length == 0 || 20 + out.json_length > length)
        refuse("the JSON chunk (" + std::to_string(out.json_length) + " bytes) does not fit in the " + std::to_string(length) +
               " bytes the header gives");
    if (20 + out.json_length + 8 <= length) {
        out.has_bin = true;
        out.bin_length = u32(20 + out.json_length);
    }
    return out;
}

// Where the first value nested deeper than the limit json_depth starts; nullopt if none is.
std::optional<std::size_t> too_deep(const std::string& text) {
    const std::uint64_t max_depth = limit(Limit::json_depth);
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (static_cast<std::uint64_t>(++depth) > max_depth) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

JsonDocument parse_json(const std::filesystem::path& file, std::string json_text, bool glb) {
    try {
        return JsonDocument::parse(std::move(json_text), file.string());
    } catch (const Error& e) {
        if (!glb) throw;  // a syntax error in the JSON: line:col says it all
        throw Error(e.where(), e.message() + " (line:col in the JSON chunk)");
    }
}

}  // namespace

GltfSource read_gltf_source(const std::filesystem::path& file) {
    const std::string ext = lowercase_extension(file);
    if (ext != ".gltf" && ext != ".glb") throw Error({file.string()}, "not a glTF file (expected .gltf or .glb)");
    std::string bytes = read_text_file(file);
    std::optional<GlbLayout> glb;
    if (ext == ".glb") glb = read_glb_layout(bytes, file.string());
    std::string json_text = glb ? bytes.substr(20, glb->json_length) : bytes;
    GltfSource source{file, std::move(bytes), glb, parse_json(file, std::move(json_text), glb.has_value()), {}};
    const std::string& text = source.json.text();
    if (auto at = too_deep(text)) {
        SourceLocation where{file.string(), 1, 1, ""};
        for (std::size_t i = 0; i < *at; ++i) {
            if (text[i] == '\n') {
                ++where.line;
                where.column = 1;
            } else {
                ++where.column;
            }
        }
        throw Error(where, "JSON nested too deeply: more than " + limit_text(Limit::json_depth));
    }
    return source;
}

const Json* member_array(const Json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    auto it = object.find(key);
    return it != object.end() && it->is_array() ? &*it : nullptr;
}

std::optional<std::uint64_t> member_unsigned(const Json& object, const char* key) {
    if (!object.is_object()) return std::nullopt;
    auto it = object.find(key);
    if (it == object.end() || !it->is_number_unsigned()) return std::nullopt;
    return it->get<std::uint64_t>();
}

std::string url_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

}  // namespace eclat::gltf_detail
