#include "assets/gltf_images.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>

#include "assets/gltf_materials.hpp"
#include "assets/gltf_paths.hpp"
#include "assets/image_handoff.hpp"
#include "assets/mipmaps.hpp"
#include "core/error.hpp"

namespace eclat::gltf_detail {

namespace {
bool png_or_jpeg(const std::vector<std::uint8_t>& b) {
    static const std::uint8_t png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (b.size() >= 8 && std::equal(png, png + 8, b.begin())) return true;
    return b.size() >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff;
}

// An image whose bytes are neither PNG nor JPEG and that did not decode: the validator's
// IMAGE_UNRECOGNIZED_FORMAT, a warning. Thrown by the decode task, caught by finish().
struct UnrecognisedImage : Error {
    using Error::Error;
};

// The file's first bytes, enough for png_or_jpeg; nullopt when it cannot be opened.
std::optional<std::vector<std::uint8_t>> signature(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::vector<std::uint8_t> bytes(8, 0);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    return bytes;
}

// An image that is not there: every material map sampling it is unbound, which is what glTF
// defines for an absent texture (the factor alone: base colour and emissive × 1, no occlusion,
// the geometric normal), and a metallic-roughness mean of 1 (the factors as they are).
void drop_image(GltfAsset& asset, int image) {
    for (Material& m : asset.materials)
        for (TextureSlot& slot : m.maps)
            if (slot.image == image) slot.image = -1;
}
}  // namespace

// Decoded on worker threads, one task per image; a metallic-roughness texture's mean (all its
// material needs of it) is taken there too, while the pixels are still in cache.
template <typename Decode>
std::future<ImageDecoder::DecodedImage> ImageDecoder::decode_async(bool mean, ImageUse use, Decode decode) {
    try {
        return std::async(std::launch::async, [this, mean, use, decode] {
            decode_slots_.acquire();
            struct Release {
                std::counting_semaphore<64>& s;
                bool held = true;
                ~Release() {
                    if (held) s.release();
                }
            } release{decode_slots_};
            DecodedImage d{decode(), std::nullopt};
            if (mean) d.mean = mean_texel(d.image);
            // The chain while the decoded pixels are still in cache, off the thread that uploads.
            if (use.chain() && !d.image.pixels.empty()) {
                d.image.mips_srgb = use.srgb_mips && d.image.type == PixelType::u8;
                d.image.mips = build_mip_chain(d.image, d.image.mips_srgb);
            }
            // An image sampled in one colour space is all its texture needs: the consumer may
            // upload it now. The slot goes first: while this thread waits, another decodes.
            if (options_.handoff && use.one_space() && !d.image.pixels.empty()) {
                release.s.release();
                release.held = false;
                const bool srgb = use.srgb;
                (void)options_.handoff->offer(d.image, srgb, srgb ? use.srgb_mips : use.linear_mips);
            }
            return d;
        });
    } catch (const std::system_error& e) {
        throw Error({source_.file.string()}, std::string("cannot start an image-decoding thread: ") + e.what());
    }
}

// Pixels, or (GltfLoadOptions::decode_images false) the header alone.
ImageData ImageDecoder::read_file(const std::filesystem::path& path) const {
    return source_.decode_images ? load_image(path) : load_image_header(path);
}

ImageData ImageDecoder::read_memory(const std::vector<std::uint8_t>& bytes, const std::string& name) const {
    try {
        return source_.decode_images ? load_image_from_memory(bytes, name) : load_image_header_from_memory(bytes, name);
    } catch (const Error& e) {
        if (png_or_jpeg(bytes)) throw;
        throw UnrecognisedImage(e.where(), e.message());
    }
}

ImageData ImageDecoder::read_external(const std::filesystem::path& path) const {
    try {
        return read_file(path);
    } catch (const Error& e) {
        // Not there (or not readable) stays an error: the file the glTF names is missing.
        std::error_code ec;
        std::optional<std::vector<std::uint8_t>> head = std::filesystem::is_regular_file(path, ec) ? signature(path)
                                                                                                   : std::nullopt;
        if (!head || png_or_jpeg(*head)) throw;
        throw UnrecognisedImage(e.where(), e.message());
    }
}

void ImageDecoder::start_external() {
    const Json& root = source_.json.root();
    const Json* images = member_array(root, "images");
    if (!images) return;
    if (images->size() > options_.max_images)
        source_.fail("/images", std::to_string(images->size()) + " images, more than the limit images = " +
                                    std::to_string(options_.max_images) + " (--limits FILE raises it; docs/limits.md)");
    // Sources of metallicRoughnessTexture, found as far as the JSON is well formed; what this
    // misses is averaged later, on the loader's thread (apply_texture_means()).
    wants_mean_.assign(images->size(), 0);
    image_uses_.assign(images->size(), ImageUse{});
    const Json* textures = member_array(root, "textures");
    const Json* samplers = member_array(root, "samplers");
    // A textureInfo member of `owner` sampled in that colour space, if the JSON is well formed
    // so far. The maps gltf_materials.cpp reads; one this misses is only a chain built at upload.
    auto sampled_as = [&](const Json& owner, const char* member, bool srgb) {
        if (!owner.is_object() || !owner.contains(member) || !textures) return;
        auto texture = member_unsigned(owner.at(member), "index");
        if (!texture || *texture >= textures->size()) return;
        const Json& t = (*textures)[*texture];
        auto source = member_unsigned(t, "source");
        if (!source || *source >= images->size()) return;
        // NEAREST (9728) and LINEAR (9729) read level 0 alone: that use needs no chain.
        bool mipmaps = true;
        if (auto sampler = member_unsigned(t, "sampler"); sampler && samplers && *sampler < samplers->size())
            if (auto min_filter = member_unsigned((*samplers)[*sampler], "minFilter"))
                mipmaps = *min_filter != 9728 && *min_filter != 9729;
        ImageUse& use = image_uses_[*source];
        (srgb ? use.srgb : use.linear) = true;
        if (mipmaps) (srgb ? use.srgb_mips : use.linear_mips) = true;
    };
    if (const Json* materials = member_array(root, "materials"))
        for (const Json& m : *materials) {
            if (m.is_object() && m.contains("pbrMetallicRoughness"))
                sampled_as(m.at("pbrMetallicRoughness"), "baseColorTexture", true);
            sampled_as(m, "emissiveTexture", true);
            sampled_as(m, "normalTexture", false);
            sampled_as(m, "occlusionTexture", false);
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
        std::filesystem::path path = uri_path(source_, text, "/images/" + std::to_string(i) + "/uri");
        image_jobs_[i] = decode_async(wants_mean_[i] != 0, use_of(i), [path, this] { return read_external(path); });
    }
}

void ImageDecoder::start(const GltfContext& ctx) {
    const tinygltf::Model& model = ctx.model;
    GltfAsset& asset = ctx.asset;
    image_jobs_.resize(model.images.size());
    wants_mean_.resize(model.images.size(), 0);
    asset.image_names.resize(model.images.size());
    asset.images.resize(model.images.size());  // filled by finish(); height maps from extras go after
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const tinygltf::Image& img = model.images[i];
        std::string pointer = "/images/" + std::to_string(i);
        const bool mean = wants_mean_[i] != 0;
        if (!img.image.empty()) {
            std::string hint = img.mimeType == "image/jpeg" ? ".jpg" : img.mimeType == "image/png" ? ".png" : "";
            if (hint.empty() && !img.uri.empty()) hint = std::filesystem::path(img.uri).extension().string();
            if (hint.empty()) hint = ".png";
            std::string name = source_.file.string() + " image " + std::to_string(i) + hint;
            asset.image_names[i] = img.uri.empty() || img.uri.rfind("data:", 0) == 0
                                       ? "image " + std::to_string(i) + " (embedded)"
                                       : img.uri;
            // The encoded bytes stay in the model, which outlives the task: no copy.
            const std::vector<std::uint8_t>* bytes = &img.image;
            if (!image_jobs_[i].valid())
                image_jobs_[i] = decode_async(mean, use_of(i), [bytes, name, this] { return read_memory(*bytes, name); });
        } else if (!img.uri.empty()) {
            asset.image_names[i] = img.uri;
            std::filesystem::path path = uri_path(source_, img.uri, pointer + "/uri");
            if (!image_jobs_[i].valid())
                image_jobs_[i] = decode_async(mean, use_of(i), [path, this] { return read_external(path); });
        } else {
            ctx.fail(pointer, "image has neither a uri nor a bufferView");
        }
    }
}

void ImageDecoder::finish(GltfAsset& asset) {
    for (std::size_t i = 0; i < image_jobs_.size(); ++i) {
        if (!image_jobs_[i].valid()) continue;
        try {
            DecodedImage d = image_jobs_[i].get();
            asset.images[i] = std::move(d.image);
            if (d.mean) image_means_[static_cast<int>(i)] = *d.mean;
        } catch (const UnrecognisedImage& e) {
            // A warning, as the validator's: drawn without it, as peers do. The message names
            // the file (or "image N (embedded)") and why the decoder gave up.
            const std::string name = i < asset.image_names.size() ? asset.image_names[i] : std::string();
            asset.warnings.push_back("/images/" + std::to_string(i) + ": unrecognised image format (neither PNG nor JPEG)" +
                                     (name.empty() ? std::string() : " in " + name) + ", textures using it drawn as if absent (" +
                                     e.what() + ")");
            drop_image(asset, static_cast<int>(i));
            image_means_[static_cast<int>(i)] = glm::vec4(1.0f);
            continue;
        } catch (const Error& e) {
            for (std::size_t k = i + 1; k < image_jobs_.size(); ++k)
                if (image_jobs_[k].valid()) image_jobs_[k].wait();
            source_.fail("/images/" + std::to_string(i), e.what());
        }
    }
    image_jobs_.clear();
}

}  // namespace eclat::gltf_detail
