#include "assets/png_inflate.hpp"

#include <bit>
#include <cstring>

#include "assets/buffer_memory.hpp"
#include "assets/byte_buffer.hpp"
#include "assets/png_unfilter.hpp"

#if defined(ECLAT_HAVE_LIBDEFLATE)
#include <libdeflate.h>
#endif

namespace eclat {

#if defined(ECLAT_HAVE_LIBDEFLATE)
namespace {
std::uint32_t be32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

bool is_type(const std::uint8_t* type, const char (&name)[5]) { return std::memcmp(type, name, 4) == 0; }

// One per call (~10 KiB, next to ~3 ms of inflating).
struct Decompressor {
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    ~Decompressor() { libdeflate_free_decompressor(d); }
};

// The IDAT bytes, when the chunks are what the header comment allows; `idat` points into `data`
// when there is one IDAT, else into `joined`.
bool plain_chunks(const std::uint8_t* data, std::size_t size, int width, int height, int& channels, const std::uint8_t*& idat,
                  std::size_t& idat_size, ByteBuffer& joined) {
    static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 8 || std::memcmp(data, kSignature, 8) != 0) return false;
    std::size_t at = 8;
    bool header = false, in_idat = false, idat_done = false;
    const std::uint8_t* first = nullptr;
    std::size_t count = 0, total = 0, run_start = 0;
    while (at + 12 <= size) {
        const std::uint32_t length = be32(data + at);
        const std::uint8_t* type = data + at + 4;
        if (length > size - at - 12) return false;
        const std::uint8_t* body = type + 4;
        if (libdeflate_crc32(0, type, std::size_t{length} + 4) != be32(body + length)) return false;
        at += 12 + std::size_t{length};
        if (!header) {  // IHDR first: 8-bit RGB (2) or RGBA (6), deflate, filter method 0, no interlacing
            if (!is_type(type, "IHDR") || length != 13 || be32(body) != static_cast<std::uint32_t>(width) ||
                be32(body + 4) != static_cast<std::uint32_t>(height) || body[8] != 8 || (body[9] != 2 && body[9] != 6) ||
                body[10] != 0 || body[11] != 0 || body[12] != 0)
                return false;
            channels = body[9] == 6 ? 4 : 3;
            header = true;
            continue;
        }
        if (is_type(type, "IDAT")) {
            if (idat_done) return false;  // IDATs must be one run
            if (count == 0) {
                first = body;
                run_start = at - 12 - std::size_t{length};
            }
            total += length;
            ++count;
            in_idat = true;
            continue;
        }
        if (in_idat) idat_done = true;
        if (is_type(type, "IEND")) {
            if (count == 0 || length != 0 || at != size) return false;
            idat_size = total;
            if (count == 1) {
                idat = first;
                return true;
            }
            // Several: joined once, into memory made resident in one call (allocate_bytes), not
            // grown chunk by chunk (WaterBottle's textures have 264-487 IDATs); a ByteBuffer, as
            // the copies below write every byte of it.
            allocate_bytes(joined, total);
            std::size_t chunk = run_start, filled = 0;
            for (std::size_t i = 0; i < count; ++i) {
                const std::uint32_t n = be32(data + chunk);
                std::memcpy(joined.data() + filled, data + chunk + 8, n);
                filled += n;
                chunk += 12 + std::size_t{n};
            }
            idat = joined.data();
            return true;
        }
        if (is_type(type, "tRNS")) return false;                    // alpha from a colour key: libspng's
        if ((type[0] & 0x20) == 0 && !is_type(type, "PLTE")) return false;  // an unknown critical chunk
        if (idat_done) return false;  // ancillary chunks after the image: libspng's to judge
    }
    return false;  // no IEND
}

}  // namespace

bool inflate_plain_png(const std::uint8_t* data, std::size_t size, int width, int height, std::uint8_t* work) {
    if (width <= 0 || height <= 0) return false;
    int channels = 0;
    const std::uint8_t* idat = nullptr;
    std::size_t idat_size = 0;
    // The IDATs joined, where there are several: freed on return, as a decode thread's memory
    // kept until it exits grew a long snapshot run's peak (bench/snapshot_rss.sh).
    ByteBuffer joined;
    if (!plain_chunks(data, size, width, height, channels, idat, idat_size, joined)) return false;
    const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
    const std::size_t bpp = static_cast<std::size_t>(channels), stride = w * bpp;
    const Decompressor decompressor;
    if (!decompressor.d) return false;
    // No actual-size pointer: the stream must give exactly the filtered rows (more or fewer:
    // libspng's to judge).
    if (libdeflate_zlib_decompress(decompressor.d, idat, idat_size, work, (stride + 1) * h, nullptr) != LIBDEFLATE_SUCCESS)
        return false;
    // Unfilter row by row (PNG filters work on bytes, `bpp` apart, and on the row above once
    // unfiltered; the first row's "above" is zeros). RGBA rows move down as they are undone,
    // closing up the filter bytes in the same pass: row y to y · stride, y + 1 bytes before its
    // source, past every byte of row y − 1 (its "above", already in place) and short of row y + 1.
    // RGB rows stay where they are, for the expansion below.
    const std::uint8_t* prior = nullptr;
    for (std::size_t y = 0; y < h; ++y) {
        const std::uint8_t* src = work + y * (stride + 1) + 1;
        std::uint8_t* dst = channels == 4 ? work + y * stride : work + y * (stride + 1) + 1;
        if (!unfilter_png_row(src[-1], src, dst, prior, stride, bpp)) return false;  // not a PNG filter: libspng reports it
        prior = dst;
    }
    if (channels == 4) return true;
    // RGB to RGBA, last pixel first: pixel (x, y) goes from y(3w + 1) + 1 + 3x to 4(wy + x),
    // never below where an earlier pixel is still to be read (the very first reads before it
    // writes). Four bytes read, the fourth (the next pixel's, or the next row's filter byte, or
    // for the very last pixel the first byte past the RGB rows, still inside `work`) replaced
    // by alpha: one load and one store a pixel.
    constexpr bool kLittle = std::endian::native == std::endian::little;
    constexpr std::uint32_t kRgb = kLittle ? 0x00ffffffu : 0xffffff00u, kOpaque = ~kRgb;
    for (std::size_t y = h; y-- > 0;) {
        const std::uint8_t* src = work + y * (stride + 1) + 1;
        std::uint8_t* dst = work + y * w * 4;
        for (std::size_t x = w; x-- > 0;) {
            std::uint32_t pixel;
            std::memcpy(&pixel, src + x * 3, 4);
            pixel = (pixel & kRgb) | kOpaque;
            std::memcpy(dst + x * 4, &pixel, 4);
        }
    }
    return true;
}
#else
bool inflate_plain_png(const std::uint8_t*, std::size_t, int, int, std::uint8_t*) { return false; }
#endif

bool plain_png_inflate_available() {
#if defined(ECLAT_HAVE_LIBDEFLATE)
    return true;
#else
    return false;
#endif
}

std::size_t plain_png_work_bytes(int width, int height) {
    return (static_cast<std::size_t>(width) * 4 + 1) * static_cast<std::size_t>(height);
}

}  // namespace eclat
