// PNG through libspng: decoded straight into RGBA8 or RGBA16 (tRNS applied), encoded from RGBA8.
#include <spng.h>
#include <zlib.h>  // Z_RLE only (libspng-dev depends on zlib1g-dev)

#include <algorithm>
#include <cstring>
#include <memory>

#include "assets/buffer_memory.hpp"
#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "assets/png_inflate.hpp"
#include "core/error.hpp"

namespace eclat {

namespace {
struct ContextDeleter {
    void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Context = std::unique_ptr<spng_ctx, ContextDeleter>;

std::string spng_message(int code) { return spng_strerror(code); }

// The channels OpenImageIO reports for this file (its libpng reader expands palettes to RGB and
// turns tRNS into an alpha channel), kept as ImageData::source_channels.
int source_channels(const spng_ihdr& ihdr, bool has_trns) {
    switch (ihdr.color_type) {
        case SPNG_COLOR_TYPE_GRAYSCALE: return has_trns ? 2 : 1;
        case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA: return 2;
        case SPNG_COLOR_TYPE_TRUECOLOR:
        case SPNG_COLOR_TYPE_INDEXED: return has_trns ? 4 : 3;
        default: return 4;
    }
}
}  // namespace

bool has_png_signature(const std::uint8_t* data, std::size_t size) {
    static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    return size >= 8 && std::memcmp(data, kSignature, 8) == 0;
}

namespace {
Context open_png(const std::uint8_t* data, std::size_t size, const std::string& name) {
    Context ctx(spng_ctx_new(0));
    if (!ctx) throw Error({name}, "cannot read image: out of memory");
    // A bad CRC in an ancillary chunk drops that chunk (as libpng does); critical chunks still fail.
    spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_DISCARD);
    spng_set_png_buffer(ctx.get(), data, size);
    return ctx;
}

// What the header says, after the size check; `pixels` stays empty.
ImageData checked_header(spng_ctx* ctx, const std::string& name) {
    spng_ihdr ihdr{};
    if (int rc = spng_get_ihdr(ctx, &ihdr)) throw Error({name}, "cannot read image: " + spng_message(rc));
    const bool sixteen = ihdr.bit_depth == 16;
    check_image_size(name, static_cast<int>(ihdr.width), static_cast<int>(ihdr.height), sixteen ? 2 : 1);
    spng_trns trns{};
    const bool has_trns = spng_get_trns(ctx, &trns) == 0;
    ImageData image;
    image.width = static_cast<int>(ihdr.width);
    image.height = static_cast<int>(ihdr.height);
    image.source_channels = source_channels(ihdr, has_trns);
    image.type = sixteen ? PixelType::u16 : PixelType::u8;
    return image;
}

// Whether png_inflate may decode it: 8 bits, and libspng has read every chunk before the image
// data without an error (the header's tRNS query reads them) and found no tRNS. The rest
// png_inflate checks itself.
bool plain_candidate(spng_ctx* ctx, const ImageData& header) {
    spng_trns trns{};
    return header.type == PixelType::u8 && spng_get_trns(ctx, &trns) == SPNG_ECHUNKAVAIL;
}
}  // namespace

ImageData read_png_header(const std::uint8_t* data, std::size_t size, const std::string& name) {
    Context ctx = open_png(data, size, name);
    return checked_header(ctx.get(), name);
}

ImageData decode_png(const std::uint8_t* data, std::size_t size, const std::string& name) {
    Context ctx = open_png(data, size, name);
    ImageData image = checked_header(ctx.get(), name);
    // Host byte order for 16 bits, grey replicated to RGB, missing alpha = 1, no gamma applied.
    const int format = image.type == PixelType::u16 ? SPNG_FMT_RGBA16 : SPNG_FMT_RGBA8;
    std::size_t decoded = 0;
    if (int rc = spng_decoded_image_size(ctx.get(), format, &decoded))
        throw Error({name}, "cannot read image: " + spng_message(rc));
    if (plain_candidate(ctx.get(), image)) {
        // Its work space is the pixels' own buffer and one byte per row more (the filter bytes).
        allocate_bytes(image.pixels, std::max(decoded, plain_png_work_bytes(image.width, image.height)));
        const bool done = inflate_plain_png(data, size, image.width, image.height, image.pixels.data());
        image.pixels.resize(decoded);  // smaller: nothing moves
        if (done) return image;
    } else {
        allocate_bytes(image.pixels, decoded);
    }
    if (int rc = spng_decode_image(ctx.get(), image.pixels.data(), decoded, format, SPNG_DECODE_TRNS))
        throw Error({name}, "cannot decode image: " + spng_message(rc));
    return image;
}

PngRows::PngRows(const std::uint8_t* data, std::size_t size, const std::string& name) : name_(name), data_(data), size_(size) {
    Context ctx = open_png(data, size, name);
    header_ = std::make_unique<ImageData>(checked_header(ctx.get(), name));
    spng_ihdr ihdr{};
    spng_get_ihdr(ctx.get(), &ihdr);  // read (and checked) by checked_header
    rows_in_order_ = header_->type == PixelType::u8 && ihdr.interlace_method == SPNG_INTERLACE_NONE;
    plain_ = plain_candidate(ctx.get(), *header_);
    ctx_.reset(ctx.release());
}

PngRows::~PngRows() = default;

void PngRows::Free::operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }

bool PngRows::decode_plain(std::uint8_t* work) {
    return plain_ && !started_ && inflate_plain_png(data_, size_, header_->width, header_->height, work);
}

void PngRows::next_rgba8(std::uint8_t* row) {
    const std::size_t bytes = static_cast<std::size_t>(header_->width) * 4;
    if (!started_) {
        // The options decode_png uses, so each row is the one it gives.
        if (int rc = spng_decode_image(ctx_.get(), nullptr, 0, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS | SPNG_DECODE_PROGRESSIVE))
            throw Error({name_}, "cannot decode image: " + spng_message(rc));
        started_ = true;
    }
    const int rc = spng_decode_row(ctx_.get(), row, bytes);
    // SPNG_EOI comes with the last row: it is decoded.
    if (rc != 0 && rc != SPNG_EOI) throw Error({name_}, "cannot decode image: " + spng_message(rc));
}

std::string encode_png_rgba8(const std::string& name, int width, int height, const std::uint8_t* rgba) {
    Context ctx(spng_ctx_new(SPNG_CTX_ENCODER));
    if (!ctx) throw Error({name}, "cannot write image: out of memory");
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    // zlib level 6 (the default) costs ~0.25 s for a 1280x720 frame; level 1 is 5x faster and
    // files are only ~10 % larger. No time or text chunks, so output is deterministic.
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1);
    // One filter (SUB) for every row instead of trying all five per row, and zlib's run-length
    // strategy: 2-2.6x less CPU than adaptive filtering at level 1 (1280x720 renders: 18-32 ms
    // instead of 46-65), and the files came out 1-14 % smaller (bench/README.md, "PNG encode").
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_STRATEGY, Z_RLE);
    spng_ihdr ihdr{};
    ihdr.width = static_cast<std::uint32_t>(width);
    ihdr.height = static_cast<std::uint32_t>(height);
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    if (int rc = spng_set_ihdr(ctx.get(), &ihdr)) throw Error({name}, "cannot write image: " + spng_message(rc));
    const std::size_t bytes = static_cast<std::size_t>(width) * height * 4;
    if (int rc = spng_encode_image(ctx.get(), rgba, bytes, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE))
        throw Error({name}, "cannot write image: " + spng_message(rc));
    std::size_t size = 0;
    int rc = 0;
    void* png = spng_get_png_buffer(ctx.get(), &size, &rc);
    if (!png) throw Error({name}, "cannot write image: " + spng_message(rc));
    std::string out(static_cast<const char*>(png), size);
    std::free(png);
    return out;
}

}  // namespace eclat
