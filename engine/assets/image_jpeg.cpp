// JPEG through TurboJPEG (libjpeg-turbo): decoded straight into RGBA8, encoded from RGBA8.
#include <turbojpeg.h>

#include <cstdlib>
#include <cstring>
#include <memory>

#include "assets/buffer_memory.hpp"
#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "core/error.hpp"

namespace eclat {

namespace {
struct HandleDeleter {
    void operator()(void* handle) const { tjDestroy(handle); }
};
using Handle = std::unique_ptr<void, HandleDeleter>;
}  // namespace

bool has_jpeg_signature(const std::uint8_t* data, std::size_t size) {
    return size >= 3 && data[0] == 0xff && data[1] == 0xd8 && data[2] == 0xff;
}

namespace {
// What the header says, after the size check; empty where OpenImageIO is to take the file.
std::optional<ImageData> checked_header(void* tj, const std::uint8_t* data, std::size_t size, const std::string& name) {
    int width = 0, height = 0, subsampling = 0, colorspace = 0;
    if (tjDecompressHeader3(tj, data, static_cast<unsigned long>(size), &width, &height, &subsampling, &colorspace) != 0)
        return std::nullopt;
    if (colorspace == TJCS_CMYK || colorspace == TJCS_YCCK) return std::nullopt;
    check_image_size(name, width, height, 1);
    ImageData image;
    image.width = width;
    image.height = height;
    image.source_channels = colorspace == TJCS_GRAY ? 1 : 3;
    return image;
}
}  // namespace

std::optional<ImageData> read_jpeg_header(const std::uint8_t* data, std::size_t size, const std::string& name) {
    Handle tj(tjInitDecompress());
    if (!tj) throw Error({name}, std::string("cannot read image: ") + tjGetErrorStr2(nullptr));
    return checked_header(tj.get(), data, size, name);
}

std::optional<ImageData> decode_jpeg(const std::uint8_t* data, std::size_t size, const std::string& name) {
    Handle tj(tjInitDecompress());
    if (!tj) throw Error({name}, std::string("cannot read image: ") + tjGetErrorStr2(nullptr));
    std::optional<ImageData> image = checked_header(tj.get(), data, size, name);
    if (!image) return std::nullopt;
    const int width = image->width, height = image->height;
    allocate_bytes(image->pixels, static_cast<std::size_t>(width) * height * 4);
    // Flags 0: libjpeg's defaults (accurate integer DCT, fancy upsampling), as OpenImageIO's
    // libjpeg reader uses, so the pixels are the same. Grey is replicated to RGB, alpha = 255.
    if (tjDecompress2(tj.get(), data, static_cast<unsigned long>(size), image->pixels.data(), width, 0, height, TJPF_RGBA, 0) !=
        0) {
        // A warning (a truncated file, padded with grey as libjpeg does) still gives an image.
        if (tjGetErrorCode(tj.get()) != TJERR_WARNING)
            throw Error({name}, std::string("cannot decode image: ") + tjGetErrorStr2(tj.get()));
    }
    return image;
}

std::string encode_jpeg_rgba8(const std::string& name, int width, int height, const std::uint8_t* rgba) {
    Handle tj(tjInitCompress());
    if (!tj) throw Error({name}, std::string("cannot write image: ") + tjGetErrorStr2(nullptr));
    unsigned char* jpeg = nullptr;
    unsigned long size = 0;
    // Quality 95 with full-resolution chroma (4:4:4): renders have sharp coloured edges that
    // 4:2:0 would smear. Alpha is dropped (JPEG has none).
    constexpr int kQuality = 95;
    if (tjCompress2(tj.get(), rgba, width, 0, height, TJPF_RGBA, &jpeg, &size, TJSAMP_444, kQuality, 0) != 0) {
        tjFree(jpeg);
        throw Error({name}, std::string("cannot write image: ") + tjGetErrorStr2(tj.get()));
    }
    std::string out(reinterpret_cast<const char*>(jpeg), size);
    tjFree(jpeg);
    return out;
}

}  // namespace eclat
