#pragma once
// A glTF file's images decoded in parallel (internal to engine/assets): OpenImageIO, one task
// per image, external files started before tinygltf parses the file, the rest once it has.
#include <algorithm>
#include <future>
#include <map>
#include <optional>
#include <semaphore>
#include <thread>
#include <vector>

#include <glm/vec4.hpp>

#include "assets/gltf_context.hpp"

namespace eclat::gltf_detail {

class ImageDecoder {
public:
    // `source` must outlive the decoder, and so must the model given to start(): its tasks read
    // the model's encoded image bytes. Destroying the decoder waits for its tasks.
    ImageDecoder(const GltfSource& source, const GltfLoadOptions& options) : source_(source), options_(options) {}
    ImageDecoder(const ImageDecoder&) = delete;  // its tasks hold `this`
    ImageDecoder& operator=(const ImageDecoder&) = delete;

    // Image files the JSON names (a uri that is not data:, no bufferView) start decoding before
    // tinygltf parses the file and reads its buffers; tinygltf never reads them
    // (TINYGLTF_NO_EXTERNAL_IMAGE). Throws Error for more than GltfLoadOptions::max_images.
    void start_external();
    // Every other image of the parsed model; sizes asset.images and asset.image_names (names
    // filled here, pixels by finish()).
    void start(const GltfContext& ctx);
    // Waits for every decode and moves the pixels into asset.images; the first failure, in
    // image order, throws Error with its /images/N pointer (after the other tasks are done).
    void finish(GltfAsset& asset);

    // Means of metallicRoughnessTexture sources, by image, taken while decoding.
    const std::map<int, glm::vec4>& means() const { return image_means_; }

private:
    struct DecodedImage {
        ImageData image;
        std::optional<glm::vec4> mean;
    };
    // How the materials sample an image, from the JSON: as a map in which colour spaces (base
    // colour and emissive sRGB, normal and occlusion linear), and in which through a sampler
    // whose minFilter reads mipmaps (absent = yes, as gltf_materials.cpp reads it). A chain is
    // built here for the one space that reads mipmaps, none when both do (the uploads build one
    // per space, as without build_mip_chains) or neither does (it would never be sampled).
    struct ImageUse {
        bool srgb = false, linear = false;
        bool srgb_mips = false, linear_mips = false;
        bool one_space() const { return srgb != linear; }
        bool chain() const { return srgb_mips != linear_mips; }
    };
    template <typename Decode>
    std::future<DecodedImage> decode_async(bool mean, ImageUse use, Decode decode);
    ImageUse use_of(std::size_t image) const {
        return options_.build_mip_chains && image < image_uses_.size() ? image_uses_[image] : ImageUse{};
    }
    ImageData read_file(const std::filesystem::path& path) const;
    ImageData read_memory(const std::vector<std::uint8_t>& bytes, const std::string& name) const;
    // read_file for a file the glTF names: bytes that are neither PNG nor JPEG (glTF's two image
    // formats) and do not decode throw UnrecognisedImage, as read_memory's callers do for
    // embedded bytes; a missing or unreadable file, or PNG/JPEG that does not decode, Error.
    ImageData read_external(const std::filesystem::path& path) const;

    const GltfSource& source_;
    GltfLoadOptions options_;
    // At most 2 × cores decodes (at least 4) run at once, the rest wait on the semaphore, so many
    // images cannot multiply the memory of decoding in flight. One per core measured slower
    // (WaterBottle load 1.25 × its decode floor instead of 1.04–1.08: decoding waits on page
    // faults, so a second decode per core fills the gaps). Declared before image_jobs_ so that
    // it outlives them: a job's future waits for its task when destroyed, and the task releases
    // its slot.
    std::counting_semaphore<64> decode_slots_{
        static_cast<std::ptrdiff_t>(std::clamp(2 * std::thread::hardware_concurrency(), 4u, 64u))};
    std::vector<std::future<DecodedImage>> image_jobs_;  // by image; invalid = not started
    std::vector<char> wants_mean_;                       // by image: a metallicRoughnessTexture source
    std::vector<ImageUse> image_uses_;                   // by image, from the JSON's materials
    std::map<int, glm::vec4> image_means_;               // by image, computed while decoding
};

}  // namespace eclat::gltf_detail
