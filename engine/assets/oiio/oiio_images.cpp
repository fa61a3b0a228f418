// Decoding and saving through OpenImageIO, inside the module: every format the PNG/JPEG hot path
// (image_png.cpp, image_jpeg.cpp) does not take, and the pixel reference the tests compare that
// hot path against. The size checks happen on the caller's side (image_oiio.cpp), between
// open_image() and read_rgba(), so no pixel is allocated before them.
#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "assets/oiio/oiio_parts.hpp"

namespace eclat::oiio_module {

namespace OIIO = OIIO_NAMESPACE;

struct Reader {
    std::unique_ptr<OIIO::Filesystem::IOMemReader> proxy;  // for bytes in memory; outlives `in`
    std::unique_ptr<OIIO::ImageInput> in;
    OIIO::TypeDesc read_type = OIIO::TypeDesc::UINT8;
    std::size_t bytes = 1;  // per component of what we keep
};

namespace {
// In place, for `count` RGBA texels whose first `c` (< 4) components are filled:
// grey → rgb, grey+alpha → rgb+a, rgb → rgb+1.
void fill_missing_channels(std::uint8_t* pixels, std::size_t count, int c, std::size_t bytes, bool f32) {
    std::uint8_t one[4] = {0xff, 0xff, 0xff, 0xff};
    if (f32) {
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
void spread_to_rgba(const std::uint8_t* src, std::uint8_t* dst, std::size_t count, int c, std::size_t bytes, bool f32) {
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
    fill_missing_channels(dst, count, c, bytes, f32);
}

bool read_pixels(Reader& r, std::uint8_t* rgba, std::string& error) {
    const OIIO::ImageSpec& spec = r.in->spec();
    const std::size_t bytes = r.bytes;
    const bool f32 = r.read_type == OIIO::TypeDesc::FLOAT;
    const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height;
    const int c = std::min(spec.nchannels, 4);
    // Untiled files stored in the type we keep (8-bit PNG and JPEG, 16-bit PNG) are read in
    // native bands of rows into one small buffer and spread to RGBA from there, while the band
    // is in cache. Through read_image(), OpenImageIO would first read the whole image into a
    // buffer of its own (12 MiB for a 2048² RGB PNG) and copy it over: one more big allocation
    // to fault in and one more pass over memory.
    const bool native = spec.tile_width == 0 && spec.depth <= 1 && spec.channelformats.empty() && spec.format == r.read_type &&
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
            if (!r.in->read_native_scanlines(0, 0, spec.y + y, spec.y + end, spec.z, rows.data())) {
                error = "cannot decode image: " + r.in->geterror();
                return false;
            }
            spread_to_rgba(rows.data(), rgba + static_cast<std::size_t>(y) * spec.width * 4 * bytes,
                           static_cast<std::size_t>(end - y) * spec.width, c, bytes, f32);
        }
    } else {
        // Decode straight into the RGBA buffer (stride 4 components), then fill what the file lacks.
        const auto xstride = static_cast<OIIO::stride_t>(4 * bytes);
        if (!r.in->read_image(0, 0, 0, c, r.read_type, rgba, xstride)) {
            error = "cannot decode image: " + r.in->geterror();
            return false;
        }
        if (c < 4) fill_missing_channels(rgba, count, c, bytes, f32);
    }
    r.in->close();
    return true;
}

Reader* open(const std::string& name, const std::uint8_t* data, std::size_t size, ImageHeader& header, std::string& error) {
    auto r = std::make_unique<Reader>();
    // Straight (unassociated) alpha as stored, as glTF and our blending expect; by default OIIO
    // would premultiply PNG/TIFF colour by alpha on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    if (data) {
        // From memory: pick the decoder by the name's extension, then hand it the bytes. The
        // plugins take the proxy from the open() configuration, so it goes there too.
        r->proxy = std::make_unique<OIIO::Filesystem::IOMemReader>(const_cast<std::uint8_t*>(data), size);
        OIIO::Filesystem::IOProxy* proxy = r->proxy.get();
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        r->in = OIIO::ImageInput::create(name, false, &config, proxy);
        if (r->in && !r->in->supports("ioproxy")) r->in.reset();
        OIIO::ImageSpec opened;
        if (r->in && !r->in->open(name, opened, config)) {
            error = "cannot read image: " + r->in->geterror();
            return nullptr;
        }
    } else {
        r->in = OIIO::ImageInput::open(name, &config);
    }
    if (!r->in) {
        error = "cannot read image: " + OIIO::geterror();
        return nullptr;
    }
    const OIIO::ImageSpec& spec = r->in->spec();
    header.width = spec.width;
    header.height = spec.height;
    header.channels = spec.nchannels;
    header.type = 0;
    if (spec.format == OIIO::TypeDesc::UINT16) header.type = 1;
    else if (spec.format.basetype == OIIO::TypeDesc::HALF || spec.format.basetype == OIIO::TypeDesc::FLOAT ||
             spec.format.basetype == OIIO::TypeDesc::DOUBLE)
        header.type = 2;
    r->read_type = header.type == 1 ? OIIO::TypeDesc::UINT16 : header.type == 2 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    r->bytes = header.type == 1 ? 2 : header.type == 2 ? 4 : 1;
    return r.release();
}
}  // namespace

Reader* open_image(const char* name, const std::uint8_t* data, std::size_t size, ImageHeader* header, std::string* error) {
    try {
        return open(name, data, size, *header, *error);
    } catch (const std::exception& e) {
        *error = std::string("cannot read image: ") + e.what();
        return nullptr;
    }
}

bool read_rgba(Reader* reader, void* rgba, std::string* error) {
    try {
        return read_pixels(*reader, static_cast<std::uint8_t*>(rgba), *error);
    } catch (const std::exception& e) {
        *error = std::string("cannot decode image: ") + e.what();
        return false;
    }
}

void close_image(Reader* reader) { delete reader; }

bool save_image(const char* path, const char* format, int width, int height, bool f32, const void* rgba, std::string* error) {
    try {
        const OIIO::TypeDesc type = f32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
        auto out = OIIO::ImageOutput::create(format);
        if (!out) {
            *error = std::string("cannot write images of type '.") + format + "': " + OIIO::geterror();
            return false;
        }
        OIIO::ImageSpec spec(width, height, 4, type);
        // zlib level 6 (the default) costs ~0.25 s for a 1280x720 frame; level 1 is 5x faster
        // and files are only ~10 % larger. Output stays deterministic either way.
        spec.attribute("png:compressionLevel", 1);
        // The pixels are straight alpha: store them as given (OIIO would otherwise divide by alpha).
        spec.attribute("oiio:UnassociatedAlpha", 1);
        if (!out->open(path, spec)) {
            *error = "cannot open for writing: " + out->geterror();
            return false;
        }
        if (!out->write_image(type, rgba) || !out->close()) {
            *error = "write failed: " + out->geterror();
            return false;
        }
        return true;
    } catch (const std::exception& e) {
        *error = std::string("write failed: ") + e.what();
        return false;
    }
}

}  // namespace eclat::oiio_module
