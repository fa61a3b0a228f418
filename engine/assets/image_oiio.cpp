// Images through OpenImageIO: every format the PNG/JPEG hot path (image_png.cpp, image_jpeg.cpp)
// does not take, and the pixel reference the tests compare that hot path against.
#include "assets/image.hpp"
#include "assets/image_codecs.hpp"

#include <algorithm>
#include <cstring>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "assets/buffer_memory.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"

namespace eclat {

namespace OIIO = OIIO_NAMESPACE;

namespace {
ImageData decode(const std::string& name, OIIO::Filesystem::IOProxy* proxy);

// The checks every image passes before a pixel is decoded, and what its header says: size,
// channels, the pixel type we keep (`pixels` stays empty). Shared by decode and header reads.
ImageData checked_header(const std::string& name, const OIIO::ImageSpec& spec) {
    const std::size_t component = spec.format == OIIO::TypeDesc::UINT8 ? 1 : spec.format == OIIO::TypeDesc::UINT16 ? 2 : 4;
    check_image_size(name, spec.width, spec.height, component);
    if (spec.nchannels < 1) throw Error({name}, "image has no channels");
    ImageData image;
    image.width = spec.width;
    image.height = spec.height;
    image.source_channels = spec.nchannels;
    if (spec.format == OIIO::TypeDesc::UINT16) image.type = PixelType::u16;
    else if (spec.format.basetype == OIIO::TypeDesc::HALF || spec.format.basetype == OIIO::TypeDesc::FLOAT ||
             spec.format.basetype == OIIO::TypeDesc::DOUBLE)
        image.type = PixelType::f32;
    return image;
}

// In place, for `count` RGBA texels whose first `c` (< 4) components are filled:
// grey → rgb, grey+alpha → rgb+a, rgb → rgb+1.
void fill_missing_channels(std::uint8_t* pixels, std::size_t count, int c, std::size_t bytes, PixelType type) {
    std::uint8_t one[4] = {0xff, 0xff, 0xff, 0xff};
    if (type == PixelType::f32) {
        const float f = 1.0f;
        std::memcpy(one, &f, 4);
    }
    for (std::size_t p = 0; p < count; ++p) {
        std::uint8_t* px = pixels + p * 4 * bytes;
        if (c == 2) std::memcpy(px + 3 * bytes, px + bytes, bytes);
        else std::memcpy(px + 3 * bytes, one, bytes);
        if (c <= 2) {
            std::memcpy(px + bytes, px, bytes);
            std::memcpy(px + 2 * bytes, px, bytes);
        }
    }
}

// `count` texels of `c` packed components at `src` → RGBA at `dst`, expanded as
// fill_missing_channels does. 8-bit RGB, the common case, gets a loop of its own.
void spread_to_rgba(const std::uint8_t* src, std::uint8_t* dst, std::size_t count, int c, std::size_t bytes, PixelType type) {
    if (c == 4) {
        std::memcpy(dst, src, count * 4 * bytes);
        return;
    }
    if (c == 3 && bytes == 1) {
        for (std::size_t p = 0; p < count; ++p, src += 3, dst += 4) {
            dst[0] = src[0];
            dst[1] = src[1];
            dst[2] = src[2];
            dst[3] = 0xff;
        }
        return;
    }
    const std::size_t texel = static_cast<std::size_t>(c) * bytes;
    for (std::size_t p = 0; p < count; ++p) std::memcpy(dst + p * 4 * bytes, src + p * texel, texel);
    fill_missing_channels(dst, count, c, bytes, type);
}
}  // namespace

ImageData oiio_decode_file(const std::string& name) { return decode(name, nullptr); }

ImageData oiio_read_header(const std::string& name) {
    // Opening reads the header only; no pixel is decoded here.
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(name);
    if (!in) throw Error({name}, "cannot read image: " + OIIO::geterror());
    return checked_header(name, in->spec());
}

ImageData oiio_decode_memory(const std::uint8_t* data, std::size_t size, const std::string& name) {
    OIIO::Filesystem::IOMemReader reader(data, size);
    return decode(name, &reader);
}

namespace {
ImageData decode(const std::string& name, OIIO::Filesystem::IOProxy* proxy) {
    // Straight (unassociated) alpha as stored, as glTF and our blending expect; by default OIIO
    // would premultiply PNG/TIFF colour by alpha on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in;
    if (proxy) {
        // From memory: pick the decoder by the name's extension, then hand it the bytes. The
        // plugins take the proxy from the open() configuration, so it goes there too.
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        in = OIIO::ImageInput::create(name, false, &config, proxy);
        if (in && !in->supports("ioproxy")) in.reset();
        OIIO::ImageSpec opened;
        if (in && !in->open(name, opened, config)) throw Error({name}, "cannot read image: " + in->geterror());
    } else {
        in = OIIO::ImageInput::open(name, &config);
    }
    if (!in) throw Error({name}, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    ImageData image = checked_header(name, spec);
    const OIIO::TypeDesc read_type = image.type == PixelType::u16   ? OIIO::TypeDesc::UINT16
                                     : image.type == PixelType::f32 ? OIIO::TypeDesc::FLOAT
                                                                    : OIIO::TypeDesc::UINT8;
    const std::size_t bytes = image.component_bytes();
    const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height;
    const int c = std::min(spec.nchannels, 4);
    allocate_bytes(image.pixels, count * 4 * bytes);
    // Untiled files stored in the type we keep (8-bit PNG and JPEG, 16-bit PNG) are read in
    // native bands of rows into one small buffer and spread to RGBA from there, while the band
    // is in cache. Through read_image(), OpenImageIO would first read the whole image into a
    // buffer of its own (12 MiB for a 2048² RGB PNG) and copy it over: one more big allocation
    // to fault in and one more pass over memory.
    const bool native = spec.tile_width == 0 && spec.depth <= 1 && spec.channelformats.empty() && spec.format == read_type &&
                        spec.nchannels == c;
    if (native) {
        // Small enough to come from malloc's arena (below its 128 KiB mmap threshold), so it is
        // not faulted in afresh for every image.
        constexpr std::size_t kBandBytes = std::size_t{96} << 10;
        const std::size_t row_bytes = static_cast<std::size_t>(spec.width) * c * bytes;
        const int band = static_cast<int>(std::clamp<std::size_t>(kBandBytes / row_bytes, 1, spec.height));
        std::vector<std::uint8_t> rows(static_cast<std::size_t>(band) * row_bytes);
        for (int y = 0; y < spec.height; y += band) {
            const int end = std::min(spec.height, y + band);
            if (!in->read_native_scanlines(0, 0, spec.y + y, spec.y + end, spec.z, rows.data()))
                throw Error({name}, "cannot decode image: " + in->geterror());
            spread_to_rgba(rows.data(), image.pixels.data() + static_cast<std::size_t>(y) * spec.width * 4 * bytes,
                           static_cast<std::size_t>(end - y) * spec.width, c, bytes, image.type);
        }
    } else {
        // Decode straight into the RGBA buffer (stride 4 components), then fill what the file lacks.
        const auto xstride = static_cast<OIIO::stride_t>(4 * bytes);
        if (!in->read_image(0, 0, 0, c, read_type, image.pixels.data(), xstride))
            throw Error({name}, "cannot decode image: " + in->geterror());
        if (c < 4) fill_missing_channels(image.pixels.data(), count, c, bytes, image.type);
    }
    in->close();
    return image;
}

void save(const std::filesystem::path& path, int width, int height, OIIO::TypeDesc type, const void* data) {
    std::string ext = lowercase_extension(path);
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        auto out = OIIO::ImageOutput::create(ext.empty() ? std::string("png") : ext.substr(1));
        if (!out) throw Error({path.string()}, "cannot write images of type '" + ext + "': " + OIIO::geterror());
        OIIO::ImageSpec spec(width, height, 4, type);
        // zlib level 6 (the default) costs ~0.25 s for a 1280x720 frame; level 1 is 5x faster
        // and files are only ~10 % larger. Output stays deterministic either way.
        spec.attribute("png:compressionLevel", 1);
        // The pixels are straight alpha: store them as given (OIIO would otherwise divide by alpha).
        spec.attribute("oiio:UnassociatedAlpha", 1);
        if (!out->open(tmp.string(), spec)) throw Error({path.string()}, "cannot open for writing: " + out->geterror());
        if (!out->write_image(type, data)) throw Error({path.string()}, "write failed: " + out->geterror());
        if (!out->close()) throw Error({path.string()}, "write failed: " + out->geterror());
    });
}
}  // namespace

void oiio_save(const std::filesystem::path& path, int width, int height, PixelType type, const void* data) {
    save(path, width, height, type == PixelType::f32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8, data);
}

}  // namespace eclat
