// glTF 2.0 → GltfAsset. tinygltf parses (and decodes Draco); everything it hands over is checked
// here before it is trusted, and every error names the file, the JSON pointer and, where the
// JSON text is at hand, line:col.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <future>
#include <map>
#include <optional>
#include <semaphore>
#include <set>
#include <system_error>
#include <thread>

#include <glm/gtc/quaternion.hpp>
#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <glm/gtc/type_ptr.hpp>

#include "assets/buffer_memory.hpp"
#include "assets/gltf_accessors.hpp"
#include "assets/gltf_asset.hpp"
#include "assets/gltf_materials.hpp"
#include "assets/tangents.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/json.hpp"

namespace eclat {

using namespace gltf_detail;

namespace {

const std::set<std::string>& supported_extensions() {
    static const std::set<std::string> s = {"KHR_draco_mesh_compression", "KHR_lights_punctual", "KHR_texture_transform",
                                            "KHR_mesh_quantization",      "KHR_materials_emissive_strength",
                                            "EXT_mesh_gpu_instancing",    "ECLAT_materials_height"};
    return s;
}

// Keeps encoded image bytes for our own (parallel, OpenImageIO) decoding.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// tinygltf's ReadWholeFile (same messages), with the buffer from allocate_bytes(): a .bin of a
// few MiB is then not faulted in page by page.
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& filepath, void*) {
    std::ifstream f(filepath.c_str(), std::ifstream::binary);
    if (!f) {
        if (err) *err += "File open error : " + filepath + "\n";
        return false;
    }
    f.seekg(0, f.end);
    const std::streamoff size = f.tellg();
    f.seekg(0, f.beg);
    if (size < 0) {
        if (err) *err += "Invalid file size : " + filepath + " (does the path point to a directory?)";
        return false;
    }
    if (size == 0) {
        if (err) *err += "File is empty : " + filepath + "\n";
        return false;
    }
    allocate_bytes(*out, static_cast<std::size_t>(size));
    f.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
    return true;
}

struct GlbLayout {
    std::size_t json_length = 0;
    bool has_bin = false;
    std::size_t bin_length = 0;  // as the BIN chunk header says (tinygltf checks it against the file)
};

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
    if (bytes.size() < 20) refuse("truncated: " + std::to_string(bytes.size()) + " bytes cannot hold the GLB and JSON chunk headers");
    if (u32(4) != 2) refuse("GLB version " + std::to_string(u32(4)) + " is not supported (only 2)");
    const std::size_t length = u32(8);
    if (length > bytes.size())
        refuse("truncated: the header says " + std::to_string(length) + " bytes but the file has " + std::to_string(bytes.size()));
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

// tinygltf converts extras and extensions recursively, so a deep enough nest (a megabyte of
// '[') overflows the stack; glTF itself needs a handful of levels.
constexpr int kMaxJsonDepth = 256;

// Where the first value nested deeper than kMaxJsonDepth starts; nullopt if none is.
std::optional<std::size_t> too_deep(const std::string& text) {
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
            if (++depth > kMaxJsonDepth) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

const Json* member_array(const Json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    auto it = object.find(key);
    return it != object.end() && it->is_array() ? &*it : nullptr;
}

// A non-negative integer member, or nullopt (tinygltf then complains about it itself).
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

class Converter {
public:
    Converter(const std::filesystem::path& file, const GltfLoadOptions& options) : file_(file), options_(options) {}

    GltfAsset run() {
        parse();
        asset_.file = file_;
        check_extensions();
        validate_buffers(model_, options_.max_elements, fail_);
        start_images();
        // Materials and meshes are converted while the images decode: on two cores this hides
        // them (and the tinygltf parse, which started after the external images) behind the
        // decode instead of adding them after it. Image errors still come first, as when the
        // images were decoded before anything else.
        try {
            convert_materials();
            convert_meshes();
        } catch (const Error&) {
            finish_images();
            throw;
        }
        finish_images();
        apply_texture_means();
        convert_cameras_and_lights();
        convert_nodes();
        note_skipped_features();
        return std::move(asset_);
    }

private:
    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
        if (json_) throw Error(json_->locate(pointer), message);
        throw Error({file_.string(), 0, 0, pointer}, message);
    }
    void warn(const std::string& pointer, const std::string& message) { asset_.warnings.push_back(pointer + ": " + message); }

    void parse() {
        std::string ext = lowercase_extension(file_);
        if (ext != ".gltf" && ext != ".glb") throw Error({file_.string()}, "not a glTF file (expected .gltf or .glb)");
        std::string bytes = read_text_file(file_);
        if (ext == ".glb") glb_ = read_glb_layout(bytes, file_.string());
        std::string json_text = glb_ ? bytes.substr(20, glb_->json_length) : bytes;
        try {
            json_ = std::make_unique<JsonDocument>(JsonDocument::parse(json_text, file_.string()));
        } catch (const Error& e) {
            if (!glb_) throw;  // a syntax error in the JSON: line:col says it all
            throw Error(e.where(), e.message() + " (line:col in the JSON chunk)");
        }
        if (auto at = too_deep(json_text)) {
            SourceLocation where{file_.string(), 1, 1, ""};
            for (std::size_t i = 0; i < *at; ++i) {
                if (json_text[i] == '\n') {
                    ++where.line;
                    where.column = 1;
                } else {
                    ++where.column;
                }
            }
            throw Error(where, "JSON nested too deeply (more than " + std::to_string(kMaxJsonDepth) + " levels)");
        }
        check_image_views();
        check_extension_indices();
        check_draco_extensions(bytes);
        start_external_images();
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(keep_image_bytes, nullptr);
        loader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_whole_file, &tinygltf::WriteWholeFile, nullptr});
        std::string err, warn_text;
        std::string base = file_.parent_path().string();
        bool ok = ext == ".glb"
                      ? loader.LoadBinaryFromMemory(&model_, &err, &warn_text, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                    static_cast<unsigned>(bytes.size()), base)
                      : loader.LoadASCIIFromString(&model_, &err, &warn_text, bytes.data(),
                                                   static_cast<unsigned>(bytes.size()), base);
        if (!ok) {
            explain_refusal();
            while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
            if (err.size() > 300) err = err.substr(0, 300) + "...";  // it can quote a whole data: URI
            for (auto& c : err)
                if (c == '\n') c = ';';
            throw Error({file_.string()}, "invalid glTF: " + (err.empty() ? std::string("tinygltf could not parse it") : err));
        }
        if (!warn_text.empty()) warn("", warn_text.substr(0, warn_text.find_last_not_of('\n') + 1));
        fail_ = [this](const std::string& pointer, const std::string& message) { fail(pointer, message); };
    }

    // tinygltf copies an image's bufferView out of its buffer without a range check, so that is
    // checked first, in the JSON (a buffer tinygltf accepts holds exactly byteLength bytes).
    void check_image_views() const {
        const Json& root = json_->root();
        const Json* images = member_array(root, "images");
        if (!images) return;
        const Json* views = member_array(root, "bufferViews");
        const Json* buffers = member_array(root, "buffers");
        for (std::size_t i = 0; i < images->size(); ++i) {
            auto view = member_unsigned((*images)[i], "bufferView");
            if (!view) continue;
            if (!views || *view >= views->size())
                fail("/images/" + std::to_string(i) + "/bufferView", "bufferView " + std::to_string(*view) + " does not exist");
            const Json& bv = (*views)[*view];
            const std::string vp = "/bufferViews/" + std::to_string(*view);
            auto buffer = member_unsigned(bv, "buffer");
            if (!buffer) continue;
            if (!buffers || *buffer >= buffers->size())
                fail(vp + "/buffer", "buffer " + std::to_string(*buffer) + " does not exist");
            auto size = member_unsigned((*buffers)[*buffer], "byteLength");
            auto length = member_unsigned(bv, "byteLength");
            std::uint64_t offset = member_unsigned(bv, "byteOffset").value_or(0);
            if (size && length && (offset + *length > *size || offset + *length < offset))
                fail(vp, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(*length) +
                             " runs past buffer " + std::to_string(*buffer) + " (" + std::to_string(*size) + " bytes)");
        }
    }

    // Extension fields we read through tinygltf's GetNumberAsInt(), which converts any number to
    // int (undefined behaviour for 1e300): each must be a whole number in range, checked here.
    void check_extension_indices() const {
        const Json& root = json_->root();
        auto require_index = [&](const Json& object, const char* key, const std::string& pointer) {
            if (!object.is_object() || !object.contains(key)) return;
            const Json& v = object.at(key);
            if (!v.is_number_unsigned() || v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT32_MAX))
                fail(pointer + "/" + key, "expected a non-negative whole number (an index), found " + v.dump());
        };
        auto extension = [](const Json& object, const char* name) -> const Json* {
            if (!object.is_object() || !object.contains("extensions") || !object.at("extensions").is_object()) return nullptr;
            const Json& e = object.at("extensions");
            return e.contains(name) && e.at(name).is_object() ? &e.at(name) : nullptr;
        };
        if (const Json* nodes = member_array(root, "nodes"))
            for (std::size_t i = 0; i < nodes->size(); ++i) {
                const std::string p = "/nodes/" + std::to_string(i) + "/extensions";
                if (const Json* light = extension((*nodes)[i], "KHR_lights_punctual")) require_index(*light, "light", p + "/KHR_lights_punctual");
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

    // tinygltf's Draco path (ParseDracoExtension) indexes bufferViews, buffers and accessors
    // with the extension's values unchecked: a bad index reads past its vectors. Checked here,
    // in the JSON, before tinygltf sees the file.
    void check_draco_extensions(const std::string& file_bytes) const {
        const Json& root = json_->root();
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
                if (!view) fail(dp + "/bufferView", "expected the index of the bufferView holding the compressed data");
                if (!views || *view >= views->size())
                    fail(dp + "/bufferView", "bufferView " + std::to_string(*view) + " does not exist");
                const Json& bv = (*views)[*view];
                const std::string vp = "/bufferViews/" + std::to_string(*view);
                auto buffer = member_unsigned(bv, "buffer");
                if (!buffer || !buffers || *buffer >= buffers->size())
                    fail(vp + "/buffer", "the Draco data's bufferView names no existing buffer");
                auto size = member_unsigned((*buffers)[*buffer], "byteLength");
                auto length = member_unsigned(bv, "byteLength");
                std::uint64_t offset = member_unsigned(bv, "byteOffset").value_or(0);
                if (!size || !length || offset + *length > *size || offset + *length < offset)
                    fail(vp, "the Draco data's bufferView runs past buffer " + std::to_string(*buffer));
                if (prim.contains("indices")) {
                    auto indices = member_unsigned(prim, "indices");
                    if (!indices || *indices >= accessor_count) fail(pp + "/indices", "accessor does not exist");
                }
                const Json* attributes = draco.contains("attributes") && draco.at("attributes").is_object() ? &draco.at("attributes") : nullptr;
                const Json* prim_attributes =
                    prim.contains("attributes") && prim.at("attributes").is_object() ? &prim.at("attributes") : nullptr;
                if (!attributes) fail(dp + "/attributes", "expected an object mapping attribute names to Draco ids");
                for (const auto& [name, id] : attributes->items()) {
                    if (!id.is_number_unsigned() || id.get<std::uint64_t>() > static_cast<std::uint64_t>(INT32_MAX))
                        fail(dp + "/attributes/" + pointer_token(name), "expected a Draco attribute id (a whole number)");
                    if (!prim_attributes || !prim_attributes->contains(name))
                        fail(dp + "/attributes/" + pointer_token(name), "the primitive has no attribute '" + name + "' for it");
                    auto accessor = member_unsigned(*prim_attributes, name.c_str());
                    if (!accessor || *accessor >= accessor_count)
                        fail(pp + "/attributes/" + pointer_token(name), "accessor does not exist");
                }
                // tinygltf dereferences the attribute Draco returns for each id without a null
                // check, so the ids must exist in the compressed data: decode it once here.
                std::string data = buffer_bytes(*buffer, file_bytes);
                if (data.size() < offset + *length) continue;  // unreadable buffer: tinygltf's own error names it
                draco::DecoderBuffer in;
                in.Init(data.data() + offset, *length);
                draco::Decoder decoder;
                auto decoded = decoder.DecodeMeshFromBuffer(&in);
                if (!decoded.ok()) fail(dp, "the Draco data does not decode: " + decoded.status().error_msg_string());
                for (const auto& [name, id] : attributes->items())
                    if (!decoded.value()->GetAttributeByUniqueId(static_cast<std::uint32_t>(id.get<std::uint64_t>())))
                        fail(dp + "/attributes/" + pointer_token(name),
                             "the Draco data has no attribute with id " + std::to_string(id.get<std::uint64_t>()));
            }
        }
    }

    // The bytes of buffer `index` as tinygltf will see them: the .glb's BIN chunk, a data: URI
    // (base64) or a file next to the glTF; empty when it cannot be read (tinygltf then refuses
    // the file with its own message).
    std::string buffer_bytes(std::size_t index, const std::string& file_bytes) const {
        const Json& b = (*member_array(json_->root(), "buffers"))[index];
        if (!b.contains("uri") || !b.at("uri").is_string()) {
            if (!glb_ || !glb_->has_bin || index != 0) return {};
            std::size_t start = 20 + glb_->json_length + 8;
            return start <= file_bytes.size() ? file_bytes.substr(start, glb_->bin_length) : std::string();
        }
        const std::string uri = b.at("uri").get<std::string>();
        if (uri.rfind("data:", 0) == 0) {
            std::size_t comma = uri.find(',');
            return comma == std::string::npos ? std::string() : tinygltf::base64_decode(uri.substr(comma + 1));
        }
        try {
            return read_text_file(file_.parent_path() / url_decode(uri));
        } catch (const Error&) {
            return {};
        }
    }

    // tinygltf refused the file: look for the causes it reports without a place (buffers that
    // cannot be read or have the wrong size, bad byteStride, index accessors without a usable
    // bufferView) and name the JSON pointer. Returns if the cause is none of these.
    void explain_refusal() const {
        const Json& root = json_->root();
        const Json* accessors = member_array(root, "accessors");
        const Json* views = member_array(root, "bufferViews");
        if (const Json* buffers = member_array(root, "buffers")) {
            for (std::size_t i = 0; i < buffers->size(); ++i) {
                const Json& b = (*buffers)[i];
                const std::string p = "/buffers/" + std::to_string(i);
                auto want = member_unsigned(b, "byteLength");
                if (!want) {
                    if (b.is_object() && !b.contains("byteLength")) fail(p, "has no byteLength");
                    continue;
                }
                const std::string w = std::to_string(*want);
                auto u = b.is_object() ? b.find("uri") : b.end();
                const std::string uri = b.is_object() && u != b.end() && u->is_string() ? u->get<std::string>() : "";
                if (uri.empty()) {
                    if (!glb_) fail(p, "has no uri (only a .glb's buffer may leave it out)");
                    if (!glb_->has_bin) fail(p, "has no uri and the .glb has no BIN chunk");
                    if (*want > glb_->bin_length)
                        fail(p + "/byteLength", "byteLength " + w + " is larger than the BIN chunk (" +
                                                    std::to_string(glb_->bin_length) + " bytes)");
                } else if (uri.rfind("data:", 0) == 0) {
                    const std::size_t comma = uri.find(',');
                    const std::string head = uri.substr(5, comma == std::string::npos ? std::string::npos : comma - 5);
                    if (comma == std::string::npos || head.size() < 7 || head.compare(head.size() - 7, 7, ";base64") != 0)
                        fail(p + "/uri", "data: URI is not base64");
                    // The media types tinygltf decodes.
                    static const std::set<std::string> readable = {"application/octet-stream", "application/gltf-buffer",
                                                                   "image/jpeg", "image/png", "image/bmp", "image/gif",
                                                                   "text/plain"};
                    const std::string mime = head.substr(0, head.size() - 7);
                    if (!readable.count(mime))
                        fail(p + "/uri", "data: URI media type '" + mime + "' is not application/octet-stream");
                    const std::size_t chars = uri.size() - comma - 1;
                    std::size_t pad = 0;
                    while (pad < 2 && pad < chars && uri[uri.size() - 1 - pad] == '=') ++pad;
                    const std::size_t have = (chars - pad) * 3 / 4;
                    if (have != *want)
                        fail(p + "/byteLength", "its data: URI holds " + std::to_string(have) + " bytes but byteLength is " + w);
                } else {
                    const std::filesystem::path path = file_.parent_path() / url_decode(uri);
                    std::error_code ec;
                    if (!std::filesystem::is_regular_file(path, ec)) fail(p + "/uri", "buffer file '" + uri + "' not found");
                    const auto size = std::filesystem::file_size(path, ec);
                    if (!ec && size != *want)
                        fail(p + "/byteLength", uri + " has " + std::to_string(size) + " bytes but byteLength is " + w);
                }
            }
        }
        if (views) {
            for (std::size_t i = 0; i < views->size(); ++i) {
                auto stride = member_unsigned((*views)[i], "byteStride");
                if (stride && (*stride > 252 || *stride % 4 != 0))
                    fail("/bufferViews/" + std::to_string(i) + "/byteStride",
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
                    fail("/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(k) + "/indices",
                         "accessor " + std::to_string(*index) + " does not exist");
                const std::string ap = "/accessors/" + std::to_string(*index);
                auto view = member_unsigned((*accessors)[*index], "bufferView");
                if (!view) fail(ap, "an index accessor needs a bufferView");
                const std::size_t view_count = views ? views->size() : 0;
                if (*view >= view_count)
                    fail(ap + "/bufferView", "bufferView " + std::to_string(*view) + " does not exist (the file has " +
                                                 std::to_string(view_count) + ")");
            }
        }
    }

    void check_extensions() {
        asset_.extensions_used = model_.extensionsUsed;
        for (std::size_t i = 0; i < model_.extensionsRequired.size(); ++i) {
            const std::string& e = model_.extensionsRequired[i];
            if (!supported_extensions().count(e))
                fail("/extensionsRequired/" + std::to_string(i), "required extension '" + e + "' is not supported");
        }
        for (const auto& e : model_.extensionsUsed)
            if (!supported_extensions().count(e)) warn("/extensionsUsed", "extension '" + e + "' is not supported; ignored");
    }

    // --- images and textures ------------------------------------------------------------

    // Decoded on worker threads, one task per image; a metallic-roughness texture's mean (all
    // its material needs of it) is taken there too, while the pixels are still in cache.
    struct DecodedImage {
        ImageData image;
        std::optional<glm::vec4> mean;
    };
    // At most 2 × cores decodes (at least 4) run at once, the rest wait on the semaphore, so many
    // images cannot multiply the memory of decoding in flight. One per core measured slower
    // (WaterBottle load 1.25 × its decode floor instead of 1.04–1.08: decoding waits on page
    // faults, so a second decode per core fills the gaps).
    template <typename Decode>
    std::future<DecodedImage> decode_async(bool mean, Decode decode) {
        try {
            return std::async(std::launch::async, [this, mean, decode] {
                decode_slots_.acquire();
                struct Release {
                    std::counting_semaphore<64>& s;
                    ~Release() { s.release(); }
                } release{decode_slots_};
                DecodedImage d{decode(), std::nullopt};
                if (mean) d.mean = mean_texel(d.image);
                return d;
            });
        } catch (const std::system_error& e) {
            throw Error({file_.string()}, std::string("cannot start an image-decoding thread: ") + e.what());
        }
    }

    // Image files the JSON names (a uri that is not data:, no bufferView) start decoding before
    // tinygltf parses the file and reads its buffers; tinygltf never reads them
    // (TINYGLTF_NO_EXTERNAL_IMAGE). Everything else waits for tinygltf (start_images()).
    void start_external_images() {
        const Json& root = json_->root();
        const Json* images = member_array(root, "images");
        if (!images) return;
        if (images->size() > options_.max_images)
            fail("/images", std::to_string(images->size()) + " images, more than the " + std::to_string(options_.max_images) +
                                " a file may have");
        // Sources of metallicRoughnessTexture, found as far as the JSON is well formed; what
        // this misses is averaged later, on this thread (apply_texture_means()).
        wants_mean_.assign(images->size(), 0);
        const Json* textures = member_array(root, "textures");
        if (const Json* materials = member_array(root, "materials"))
            for (const Json& m : *materials) {
                if (!m.is_object() || !m.contains("pbrMetallicRoughness")) continue;
                const Json& pbr = m.at("pbrMetallicRoughness");
                if (!pbr.is_object() || !pbr.contains("metallicRoughnessTexture")) continue;
                auto texture = member_unsigned(pbr.at("metallicRoughnessTexture"), "index");
                if (!texture || !textures || *texture >= textures->size()) continue;
                auto source = member_unsigned((*textures)[*texture], "source");
                if (source && *source < images->size()) wants_mean_[*source] = 1;
            }
        image_jobs_.resize(images->size());
        for (std::size_t i = 0; i < images->size(); ++i) {
            const Json& img = (*images)[i];
            if (!img.is_object() || img.contains("bufferView")) continue;
            auto uri = img.find("uri");
            if (uri == img.end() || !uri->is_string()) continue;
            const std::string text = uri->get<std::string>();
            if (text.empty() || text.rfind("data:", 0) == 0) continue;
            std::filesystem::path path = file_.parent_path() / url_decode(text);
            image_jobs_[i] = decode_async(wants_mean_[i] != 0, [path] { return load_image(path); });
        }
    }

    void start_images() {
        image_jobs_.resize(model_.images.size());
        wants_mean_.resize(model_.images.size(), 0);
        asset_.image_names.resize(model_.images.size());
        asset_.images.resize(model_.images.size());  // filled by finish_images(); height maps from extras go after
        for (std::size_t i = 0; i < model_.images.size(); ++i) {
            const tinygltf::Image& img = model_.images[i];
            std::string pointer = "/images/" + std::to_string(i);
            const bool mean = wants_mean_[i] != 0;
            if (!img.image.empty()) {
                std::string hint = img.mimeType == "image/jpeg" ? ".jpg" : img.mimeType == "image/png" ? ".png" : "";
                if (hint.empty() && !img.uri.empty()) hint = std::filesystem::path(img.uri).extension().string();
                if (hint.empty()) hint = ".png";
                std::string name = file_.string() + " image " + std::to_string(i) + hint;
                asset_.image_names[i] = img.uri.empty() || img.uri.rfind("data:", 0) == 0 ? "image " + std::to_string(i) + " (embedded)" : img.uri;
                // The encoded bytes stay in model_, which outlives the task: no copy.
                const std::vector<std::uint8_t>* bytes = &img.image;
                if (!image_jobs_[i].valid())
                    image_jobs_[i] = decode_async(mean, [bytes, name] { return load_image_from_memory(*bytes, name); });
            } else if (!img.uri.empty()) {
                asset_.image_names[i] = img.uri;
                std::filesystem::path path = file_.parent_path() / url_decode(img.uri);
                if (!image_jobs_[i].valid()) image_jobs_[i] = decode_async(mean, [path] { return load_image(path); });
            } else {
                fail(pointer, "image has neither a uri nor a bufferView");
            }
        }
    }

    void finish_images() {
        for (std::size_t i = 0; i < image_jobs_.size(); ++i) {
            if (!image_jobs_[i].valid()) continue;
            try {
                DecodedImage d = image_jobs_[i].get();
                asset_.images[i] = std::move(d.image);
                if (d.mean) image_means_[static_cast<int>(i)] = *d.mean;
            } catch (const Error& e) {
                for (std::size_t k = i + 1; k < image_jobs_.size(); ++k)
                    if (image_jobs_[k].valid()) image_jobs_[k].wait();
                fail("/images/" + std::to_string(i), e.what());
            }
        }
        image_jobs_.clear();
    }

    TextureSlot texture_slot(int texture, int tex_coord, const tinygltf::ExtensionMap& extensions, const std::string& pointer) {
        TextureSlot slot;
        if (texture < 0 || static_cast<std::size_t>(texture) >= model_.textures.size())
            fail(pointer + "/index", "texture " + std::to_string(texture) + " does not exist");
        const tinygltf::Texture& t = model_.textures[static_cast<std::size_t>(texture)];
        std::string tp = "/textures/" + std::to_string(texture);
        if (t.source < 0 || static_cast<std::size_t>(t.source) >= model_.images.size())
            fail(tp + "/source", "image " + std::to_string(t.source) + " does not exist");
        slot.image = t.source;
        if (t.sampler >= 0) {
            if (static_cast<std::size_t>(t.sampler) >= model_.samplers.size())
                fail(tp + "/sampler", "sampler " + std::to_string(t.sampler) + " does not exist");
            const tinygltf::Sampler& s = model_.samplers[static_cast<std::size_t>(t.sampler)];
            auto wrap = [](int w) {
                return w == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE ? TextureWrap::clamp
                       : w == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? TextureWrap::mirror
                                                                    : TextureWrap::repeat;
            };
            slot.wrap = wrap(s.wrapS);
            slot.wrap_t = wrap(s.wrapT);
            slot.filter = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? TextureFilter::nearest : TextureFilter::linear;
            slot.mipmaps = s.minFilter == -1 || s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
                           s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST ||
                           s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR ||
                           s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
        }
        slot.uv_set = tex_coord;
        auto tt = extensions.find("KHR_texture_transform");
        if (tt != extensions.end()) apply_texture_transform(slot, tt->second, pointer + "/extensions/KHR_texture_transform");
        if (slot.uv_set < 0 || slot.uv_set > 1) {
            warn(pointer, "texCoord " + std::to_string(slot.uv_set) + " is not supported (only 0 and 1); using 0");
            slot.uv_set = 0;
        }
        return slot;
    }

    // KHR_texture_transform: uv' = T · R · S · uv (the spec's order), texCoord may be overridden.
    void apply_texture_transform(TextureSlot& slot, const tinygltf::Value& ext, const std::string& pointer) {
        auto number = [](const tinygltf::Value& v) { return static_cast<float>(v.IsNumber() ? v.GetNumberAsDouble() : 0.0); };
        glm::vec2 offset(0), scale(1);
        float rotation = 0;
        if (ext.Has("offset") && ext.Get("offset").IsArray() && ext.Get("offset").ArrayLen() == 2)
            offset = {number(ext.Get("offset").Get(0)), number(ext.Get("offset").Get(1))};
        if (ext.Has("scale") && ext.Get("scale").IsArray() && ext.Get("scale").ArrayLen() == 2)
            scale = {number(ext.Get("scale").Get(0)), number(ext.Get("scale").Get(1))};
        if (ext.Has("rotation")) rotation = number(ext.Get("rotation"));
        if (ext.Has("texCoord") && ext.Get("texCoord").IsInt()) slot.uv_set = ext.Get("texCoord").GetNumberAsInt();
        if (!std::isfinite(offset.x + offset.y + scale.x + scale.y + rotation)) fail(pointer, "non-finite texture transform");
        float c = std::cos(rotation), s = std::sin(rotation);
        // Rows of T·R·S with R = [c s; −s c].
        slot.uv_transform[0] = {c * scale.x, s * scale.y, offset.x};
        slot.uv_transform[1] = {-s * scale.x, c * scale.y, offset.y};
    }

    // --- materials ----------------------------------------------------------------------

    void convert_materials() {
        for (std::size_t i = 0; i < model_.materials.size(); ++i) {
            const tinygltf::Material& m = model_.materials[i];
            std::string p = "/materials/" + std::to_string(i);
            Material out;
            out.name = m.name.empty() ? "material " + std::to_string(i) : m.name;
            const auto& pbr = m.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() == 4)
                out.base_color = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
            if (pbr.baseColorTexture.index >= 0)
                out.map(MapKind::base_color) = texture_slot(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                                            pbr.baseColorTexture.extensions, p + "/pbrMetallicRoughness/baseColorTexture");
            if (m.occlusionTexture.index >= 0) {
                out.map(MapKind::occlusion) = texture_slot(m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                                           m.occlusionTexture.extensions, p + "/occlusionTexture");
                out.occlusion_strength = static_cast<float>(std::clamp(m.occlusionTexture.strength, 0.0, 1.0));
            }
            if (m.normalTexture.index >= 0) {
                out.map(MapKind::normal) = texture_slot(m.normalTexture.index, m.normalTexture.texCoord,
                                                        m.normalTexture.extensions, p + "/normalTexture");
                out.normal_scale = static_cast<float>(m.normalTexture.scale);
            }
            float metallic = static_cast<float>(pbr.metallicFactor), roughness = static_cast<float>(pbr.roughnessFactor);
            if (pbr.metallicRoughnessTexture.index >= 0) {
                // Phong has one k_s and shininess per material: the texture's mean stands for it
                // (glTF: green = roughness, blue = metallic, both scaled by the factors).
                // Its image may still be decoding: apply_texture_means() finishes the job.
                TextureSlot mr = texture_slot(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                              pbr.metallicRoughnessTexture.extensions, p + "/pbrMetallicRoughness/metallicRoughnessTexture");
                pending_means_.push_back({i, mr.image});
            }
            out.phong = phong_from_metallic_roughness(metallic, roughness);
            out.specular_tint = std::clamp(metallic, 0.0f, 1.0f);
            if (m.emissiveFactor.size() == 3) out.emissive = glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
            auto strength = m.extensions.find("KHR_materials_emissive_strength");
            if (strength != m.extensions.end() && strength->second.Has("emissiveStrength"))
                out.emissive *= static_cast<float>(strength->second.Get("emissiveStrength").GetNumberAsDouble());
            if (m.emissiveTexture.index >= 0)
                out.map(MapKind::emissive) = texture_slot(m.emissiveTexture.index, m.emissiveTexture.texCoord,
                                                          m.emissiveTexture.extensions, p + "/emissiveTexture");
            out.alpha_mode = m.alphaMode == "MASK" ? AlphaMode::mask : m.alphaMode == "BLEND" ? AlphaMode::blend : AlphaMode::opaque;
            out.alpha_cutoff = static_cast<float>(m.alphaCutoff);
            out.double_sided = m.doubleSided;
            read_height(m, out, p);
            read_phong_extras(m.extras, out, p + "/extras");
            out.displacement = Displacement::vertex;
            asset_.materials.push_back(std::move(out));
        }
    }

    // The metallic/roughness parts of convert_materials() that need the texture's mean, once the
    // images are decoded; the file's own Phong extras still win.
    void apply_texture_means() {
        for (const auto& [index, image] : pending_means_) {
            const tinygltf::Material& m = model_.materials[index];
            Material& out = asset_.materials[index];
            auto known = image_means_.find(image);
            const glm::vec4 mean = known != image_means_.end() ? known->second : mean_texel(asset_.images[static_cast<std::size_t>(image)]);
            const float roughness = static_cast<float>(m.pbrMetallicRoughness.roughnessFactor) * mean.g;
            const float metallic = static_cast<float>(m.pbrMetallicRoughness.metallicFactor) * mean.b;
            out.phong = phong_from_metallic_roughness(metallic, roughness);
            out.specular_tint = std::clamp(metallic, 0.0f, 1.0f);
            read_phong_extras(m.extras, out, "/materials/" + std::to_string(index) + "/extras");
        }
    }

    // Our height texture: ECLAT_materials_height, or Blender custom properties in extras.
    void read_height(const tinygltf::Material& m, Material& out, const std::string& p) {
        auto ext = m.extensions.find("ECLAT_materials_height");
        if (ext != m.extensions.end()) {
            const tinygltf::Value& e = ext->second;
            std::string ep = p + "/extensions/ECLAT_materials_height";
            if (!e.Has("heightTexture") || !e.Get("heightTexture").Has("index"))
                fail(ep, "needs heightTexture.index");
            const tinygltf::Value& t = e.Get("heightTexture");
            int tex_coord = t.Has("texCoord") ? t.Get("texCoord").GetNumberAsInt() : 0;
            out.map(MapKind::height) = texture_slot(t.Get("index").GetNumberAsInt(), tex_coord, {}, ep + "/heightTexture");
            if (e.Has("scale")) out.height_scale = static_cast<float>(e.Get("scale").GetNumberAsDouble());
            if (e.Has("offset")) out.height_offset = static_cast<float>(e.Get("offset").GetNumberAsDouble());
            return;
        }
        const tinygltf::Value& x = m.extras;
        if (x.IsObject() && x.Has("height_texture")) {
            const tinygltf::Value& v = x.Get("height_texture");
            if (!v.IsString()) fail(p + "/extras/height_texture", "expected a path relative to the glTF file");
            std::filesystem::path path = (file_.parent_path() / v.Get<std::string>()).lexically_normal();
            auto known = extra_images_.find(path.string());
            if (known == extra_images_.end()) {
                try {
                    asset_.images.push_back(load_image(path));
                } catch (const Error& e) {
                    fail(p + "/extras/height_texture", e.what());
                }
                asset_.image_names.push_back(v.Get<std::string>());
                known = extra_images_.emplace(path.string(), static_cast<int>(asset_.images.size() - 1)).first;
            }
            out.map(MapKind::height).image = known->second;
            if (x.Has("height_scale") && x.Get("height_scale").IsNumber())
                out.height_scale = static_cast<float>(x.Get("height_scale").GetNumberAsDouble());
            if (x.Has("height_offset") && x.Get("height_offset").IsNumber())
                out.height_offset = static_cast<float>(x.Get("height_offset").GetNumberAsDouble());
        }
    }

    // Explicit Phong parameters in extras override the metallic/roughness mapping.
    void read_phong_extras(const tinygltf::Value& x, Material& out, const std::string& p) {
        if (!x.IsObject()) return;
        auto read = [&](const char* key, float& target) {
            if (!x.Has(key)) return;
            if (!x.Get(key).IsNumber()) fail(p + "/" + key, std::string("expected a number for '") + key + "'");
            target = static_cast<float>(x.Get(key).GetNumberAsDouble());
        };
        read("ka", out.phong.ka);
        read("kd", out.phong.kd);
        read("ks", out.phong.ks);
        read("shininess", out.phong.shininess);
    }

    // --- meshes -------------------------------------------------------------------------

    void convert_meshes() {
        for (std::size_t mi = 0; mi < model_.meshes.size(); ++mi) {
            const tinygltf::Mesh& mesh = model_.meshes[mi];
            GltfMesh out;
            out.name = mesh.name.empty() ? "mesh " + std::to_string(mi) : mesh.name;
            for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
                std::string p = "/meshes/" + std::to_string(mi) + "/primitives/" + std::to_string(pi);
                const tinygltf::Primitive& prim = mesh.primitives[pi];
                if (prim.material >= 0 && static_cast<std::size_t>(prim.material) >= model_.materials.size())
                    fail(p + "/material", "material " + std::to_string(prim.material) + " does not exist");
                std::optional<MeshData> data = convert_primitive(prim, p);
                if (!data) continue;
                asset_.triangle_count += data->triangle_count();
                asset_.mesh_data.push_back(std::move(*data));
                out.primitives.push_back({static_cast<std::uint32_t>(asset_.mesh_data.size() - 1), prim.material});
                if (!prim.targets.empty()) warn(p + "/targets", "morph targets are not played; drawing the rest pose");
            }
            asset_.meshes.push_back(std::move(out));
        }
    }

    std::vector<glm::vec4> attribute(const tinygltf::Primitive& prim, const std::string& name, const std::string& p,
                                     std::size_t expected_count) {
        auto it = prim.attributes.find(name);
        if (it == prim.attributes.end()) return {};
        std::string ap = p + "/attributes/" + name;
        if (it->second < 0 || static_cast<std::size_t>(it->second) >= model_.accessors.size())
            fail(ap, "accessor " + std::to_string(it->second) + " does not exist");
        auto values = read_floats(model_, it->second, [&](const std::string&, const std::string& m) { fail(ap, m); });
        if (expected_count && values.size() != expected_count)
            fail(ap, name + " has " + std::to_string(values.size()) + " elements but POSITION has " + std::to_string(expected_count));
        return values;
    }

    std::optional<MeshData> convert_primitive(const tinygltf::Primitive& prim, const std::string& p) {
        int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            static const char* names[] = {"points", "lines", "line loop", "line strip"};
            warn(p + "/mode", std::string("mode ") + (mode >= 0 && mode < 4 ? names[mode] : std::to_string(mode).c_str()) +
                                  " is not drawn; primitive skipped");
            return std::nullopt;
        }
        if (!prim.attributes.count("POSITION")) fail(p + "/attributes", "primitive has no POSITION");
        std::vector<glm::vec4> pos = attribute(prim, "POSITION", p, 0);
        MeshData m;
        m.positions.reserve(pos.size());
        for (const auto& v : pos) {
            if (!std::isfinite(v.x + v.y + v.z)) fail(p + "/attributes/POSITION", "contains a non-finite value");
            m.positions.emplace_back(v);
        }
        // Reserved: growing by doubling would allocate (and fault in) each stream ~17 times.
        auto convert = [&](const char* name, auto& out, auto element) {
            std::vector<glm::vec4> values = attribute(prim, name, p, pos.size());
            out.reserve(values.size());
            for (const auto& v : values) out.push_back(element(v));
        };
        convert("NORMAL", m.normals, [](const glm::vec4& v) { return glm::vec3(v); });
        convert("TANGENT", m.tangents, [](const glm::vec4& v) { return glm::vec4(glm::vec3(v), v.w < 0 ? -1.0f : 1.0f); });
        convert("TEXCOORD_0", m.uv0, [](const glm::vec4& v) { return glm::vec2(v); });
        convert("TEXCOORD_1", m.uv1, [](const glm::vec4& v) { return glm::vec2(v); });
        auto colors = attribute(prim, "COLOR_0", p, pos.size());
        if (!colors.empty()) {
            int comps = component_count(model_.accessors[static_cast<std::size_t>(prim.attributes.at("COLOR_0"))].type);
            m.colors.reserve(colors.size());
            for (auto c : colors) m.colors.push_back(comps == 3 ? glm::vec4(glm::vec3(c), 1.0f) : c);
        }
        for (const auto& [name, _] : prim.attributes)
            if (name.rfind("TEXCOORD_", 0) == 0 && name != "TEXCOORD_0" && name != "TEXCOORD_1")
                warn(p + "/attributes/" + name, "only two UV sets are used");

        std::vector<std::uint32_t> indices;
        if (prim.indices >= 0) {
            std::string ip = p + "/indices";
            indices = read_indices(model_, prim.indices, [&](const std::string&, const std::string& msg) { fail(ip, msg); });
            for (std::uint32_t i : indices)
                if (i >= pos.size())
                    fail(ip, "index " + std::to_string(i) + " is out of range for " + std::to_string(pos.size()) + " vertices");
        } else {
            indices.resize(pos.size());
            for (std::size_t i = 0; i < pos.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
        }
        m.indices = mode == TINYGLTF_MODE_TRIANGLES ? std::move(indices) : triangle_list(indices, mode);
        if (m.indices.size() % 3 != 0) m.indices.resize(m.indices.size() - m.indices.size() % 3);
        if (m.indices.empty()) {
            warn(p, "no complete triangle; primitive skipped");
            return std::nullopt;
        }
        if (m.normals.empty()) {
            generate_flat_normals(m);
            warn(p + "/attributes", "no NORMAL: flat normals generated");
        }
        const Material* material = prim.material >= 0 ? &asset_.materials[static_cast<std::size_t>(prim.material)] : nullptr;
        if (material) check_uv_sets(*material, m, p);
        if (m.tangents.empty() && material && material->map(MapKind::normal).image >= 0)
            generate_tangents(m, material->map(MapKind::normal).uv_set);
        compute_bounds(m);
        validate(m);
        return m;
    }

    void check_uv_sets(const Material& material, const MeshData& m, const std::string& p) {
        for (int k = 0; k < kMapCount; ++k) {
            const TextureSlot& s = material.maps[k];
            if (s.image < 0) continue;
            bool has = s.uv_set == 0 ? !m.uv0.empty() : !m.uv1.empty();
            if (!has)
                fail(p + "/attributes", "material '" + material.name + "' samples a texture with TEXCOORD_" +
                                            std::to_string(s.uv_set) + ", which this primitive lacks");
        }
    }

    static std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& in, int mode) {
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

    // --- cameras, lights, nodes ---------------------------------------------------------

    void convert_cameras_and_lights() {
        for (const auto& c : model_.cameras) {
            GltfCamera out;
            out.name = c.name;
            out.orthographic = c.type == "orthographic";
            if (out.orthographic) {
                out.xmag = static_cast<float>(c.orthographic.xmag);
                out.ymag = static_cast<float>(c.orthographic.ymag);
                out.znear = static_cast<float>(c.orthographic.znear);
                out.zfar = static_cast<float>(c.orthographic.zfar);
            } else {
                out.yfov = static_cast<float>(c.perspective.yfov);
                out.aspect = static_cast<float>(c.perspective.aspectRatio);
                out.znear = static_cast<float>(c.perspective.znear);
                out.zfar = static_cast<float>(c.perspective.zfar);
            }
            asset_.cameras.push_back(out);
        }
        for (std::size_t i = 0; i < model_.lights.size(); ++i) {
            const auto& l = model_.lights[i];
            GltfLight out;
            out.name = l.name;
            out.type = l.type == "directional" ? GltfLight::Type::directional
                       : l.type == "spot"      ? GltfLight::Type::spot
                                               : GltfLight::Type::point;
            if (l.color.size() == 3) out.color = glm::vec3(l.color[0], l.color[1], l.color[2]);
            out.intensity = static_cast<float>(l.intensity);
            out.range = static_cast<float>(l.range);
            out.inner_cone = static_cast<float>(l.spot.innerConeAngle);
            out.outer_cone = static_cast<float>(l.spot.outerConeAngle);
            asset_.lights.push_back(out);
        }
    }

    void convert_nodes() {
        const std::size_t n = model_.nodes.size();
        asset_.nodes.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const tinygltf::Node& node = model_.nodes[i];
            std::string p = "/nodes/" + std::to_string(i);
            GltfNode& out = asset_.nodes[i];
            out.name = node.name.empty() ? "node " + std::to_string(i) : node.name;
            if (node.matrix.size() == 16) {
                glm::mat4 m;
                for (int k = 0; k < 16; ++k) glm::value_ptr(m)[k] = static_cast<float>(node.matrix[static_cast<std::size_t>(k)]);
                out.local.matrix = m;
            } else {
                if (node.translation.size() == 3)
                    out.local.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
                if (node.rotation.size() == 4)
                    out.local.rotation = glm::normalize(glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                                                                  static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2])));
                if (node.scale.size() == 3) out.local.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
            }
            if (node.mesh >= 0) {
                if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) fail(p + "/mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
                out.mesh = node.mesh;
            }
            if (node.camera >= 0) {
                if (static_cast<std::size_t>(node.camera) >= model_.cameras.size()) fail(p + "/camera", "camera " + std::to_string(node.camera) + " does not exist");
                out.camera = node.camera;
            }
            auto light = node.extensions.find("KHR_lights_punctual");
            if (light != node.extensions.end() && light->second.Has("light")) {
                int li = light->second.Get("light").GetNumberAsInt();
                if (li < 0 || static_cast<std::size_t>(li) >= model_.lights.size())
                    fail(p + "/extensions/KHR_lights_punctual/light", "light " + std::to_string(li) + " does not exist");
                out.light = li;
            }
            auto inst = node.extensions.find("EXT_mesh_gpu_instancing");
            if (inst != node.extensions.end()) read_instances(inst->second, out, p + "/extensions/EXT_mesh_gpu_instancing");
            if (node.skin >= 0) warn(p + "/skin", "skins are not played; drawing the rest pose");
            for (std::size_t c = 0; c < node.children.size(); ++c) {
                int child = node.children[c];
                std::string cp = p + "/children/" + std::to_string(c);
                if (child < 0 || static_cast<std::size_t>(child) >= n) fail(cp, "node " + std::to_string(child) + " does not exist");
                if (static_cast<std::size_t>(child) == i) fail(cp, "a node cannot be its own child");
                if (asset_.nodes[static_cast<std::size_t>(child)].parent >= 0)
                    fail(cp, "node " + std::to_string(child) + " already has parent " +
                                 std::to_string(asset_.nodes[static_cast<std::size_t>(child)].parent) + " (the node graph must be a tree)");
                asset_.nodes[static_cast<std::size_t>(child)].parent = static_cast<int>(i);
                out.children.push_back(child);
            }
        }
        // Cycles: every node has at most one parent, so the walk up from a node reaches a root, a
        // node already known to reach one, or a node of this same walk (a cycle). Each node is
        // walked once: O(n) however deep the tree.
        auto parent_of = [&](int node) { return asset_.nodes[static_cast<std::size_t>(node)].parent; };
        std::vector<char> state(n, 0);  // 0 not walked yet, 1 on the current walk, 2 reaches a root
        for (std::size_t i = 0; i < n; ++i) {
            int at = static_cast<int>(i);
            for (; at >= 0 && state[static_cast<std::size_t>(at)] == 0; at = parent_of(at)) state[static_cast<std::size_t>(at)] = 1;
            if (at >= 0 && state[static_cast<std::size_t>(at)] == 1) fail("/nodes/" + std::to_string(i), "node hierarchy has a cycle");
            for (at = static_cast<int>(i); at >= 0 && state[static_cast<std::size_t>(at)] == 1; at = parent_of(at))
                state[static_cast<std::size_t>(at)] = 2;
        }
        int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
        if (!model_.scenes.empty()) {
            if (static_cast<std::size_t>(scene) >= model_.scenes.size()) fail("/scene", "scene " + std::to_string(scene) + " does not exist");
            const auto& roots = model_.scenes[static_cast<std::size_t>(scene)].nodes;
            for (std::size_t r = 0; r < roots.size(); ++r) {
                if (roots[r] < 0 || static_cast<std::size_t>(roots[r]) >= n)
                    fail("/scenes/" + std::to_string(scene) + "/nodes/" + std::to_string(r), "node " + std::to_string(roots[r]) + " does not exist");
                if (asset_.nodes[static_cast<std::size_t>(roots[r])].parent >= 0)
                    fail("/scenes/" + std::to_string(scene) + "/nodes/" + std::to_string(r), "a scene root must not have a parent");
                asset_.roots.push_back(roots[r]);
            }
        } else {
            for (std::size_t i = 0; i < n; ++i)
                if (asset_.nodes[i].parent < 0) asset_.roots.push_back(static_cast<int>(i));
        }
    }

    void read_instances(const tinygltf::Value& ext, GltfNode& out, const std::string& p) {
        if (!ext.Has("attributes")) return;
        const tinygltf::Value& attrs = ext.Get("attributes");
        auto read = [&](const char* name) -> std::vector<glm::vec4> {
            if (!attrs.Has(name)) return {};
            std::string ap = p + "/attributes/" + name;
            return read_floats(model_, attrs.Get(name).GetNumberAsInt(), [&](const std::string&, const std::string& m) { fail(ap, m); });
        };
        auto t = read("TRANSLATION"), r = read("ROTATION"), s = read("SCALE");
        std::size_t count = std::max({t.size(), r.size(), s.size()});
        if ((!t.empty() && t.size() != count) || (!r.empty() && r.size() != count) || (!s.empty() && s.size() != count))
            fail(p + "/attributes", "instance attributes have different counts");
        for (std::size_t i = 0; i < count; ++i) {
            Transform tr;
            if (!t.empty()) tr.translation = glm::vec3(t[i]);
            if (!r.empty()) tr.rotation = glm::normalize(glm::quat(r[i].w, r[i].x, r[i].y, r[i].z));
            if (!s.empty()) tr.scale = glm::vec3(s[i]);
            out.instances.push_back(local_matrix(tr));
        }
    }

    void note_skipped_features() {
        if (!model_.animations.empty())
            warn("/animations", std::to_string(model_.animations.size()) + " animation(s) not played; drawing the rest pose");
        if (!model_.skins.empty()) warn("/skins", std::to_string(model_.skins.size()) + " skin(s) not applied");
    }

    std::filesystem::path file_;
    GltfLoadOptions options_;
    tinygltf::Model model_;
    std::unique_ptr<JsonDocument> json_;
    std::optional<GlbLayout> glb_;
    Fail fail_;
    GltfAsset asset_;
    std::map<std::string, int> extra_images_;  // height maps named in extras, decoded once per file
    // Declared after model_, so destroyed before it: a task may still read model_'s image bytes.
    // Declared before image_jobs_ so that it outlives them: a job's future waits for its task
    // when destroyed, and the task releases its slot.
    std::counting_semaphore<64> decode_slots_{static_cast<std::ptrdiff_t>(std::clamp(2 * std::thread::hardware_concurrency(), 4u, 64u))};
    std::vector<std::future<DecodedImage>> image_jobs_;  // by image; invalid = not started
    std::vector<char> wants_mean_;                       // by image: a metallicRoughnessTexture source
    std::map<int, glm::vec4> image_means_;               // by image, computed while decoding
    std::vector<std::pair<std::size_t, int>> pending_means_;  // (material, image) waiting for a mean
};

}  // namespace

GltfAsset load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options) {
    return Converter(file, options).run();
}

}  // namespace eclat
