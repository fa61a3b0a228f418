// assets/png_inflate.hpp, the libdeflate decode of plain PNGs, against libspng's rows (PngRows,
// the decoder it stands in for): the same bytes for every file it takes, RGB and RGBA, from our
// encoder (SUB filter, one IDAT) and from OpenImageIO's libpng (all five filters, many IDATs),
// odd sizes included; and files it must leave to libspng (tRNS, grey, 16-bit, a bad CRC, a
// truncated stream, bytes after IEND) declined, with decode_png still giving libspng's answer.
// And the unfilter (assets/png_unfilter.hpp) on files made here from chosen filter bytes: every
// filter, RGB and RGBA, widths at and around its vector loops' tails, random and flat data (the
// flat rows tie Paeth's distances), through inflate_plain_png and through both unfilter entry
// points, in place and moving down, each equal to libspng.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <fstream>
#include <string>
#include <vector>

#include "assets/buffer_memory.hpp"
#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "assets/png_inflate.hpp"
#include "assets/png_unfilter.hpp"

#include "test_files.hpp"

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

using eclat_test::fresh_dir;
using eclat_test::write_oiio_image;

namespace {
std::vector<std::uint8_t> read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Smooth gradients with noise and flat patches, so libpng picks every filter somewhere.
std::vector<std::uint8_t> pixels(int width, int height, int channels, std::uint32_t seed) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height * channels);
    std::uint32_t state = seed;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) {
                state = state * 1664525u + 1013904223u;
                const int noise = (x / 8 + y / 8) % 3 == 0 ? 0 : static_cast<int>(state >> 28) - 8;
                const int base = c == 3 ? 255 : (x * (c + 1) + y * (3 - c)) % 256;
                out[(static_cast<std::size_t>(y) * width + x) * channels + c] = static_cast<std::uint8_t>(
                    std::clamp(base + (c == 3 ? 0 : noise), 0, 255));
            }
    return out;
}

// PNG's CRC-32 (bit by bit), for chunks made here.
std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size) {
    std::uint32_t crc = 0xffffffffu;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

// libspng's RGBA8 rows, the reference.
std::vector<std::uint8_t> libspng_rgba8(const std::vector<std::uint8_t>& png) {
    eclat::PngRows rows(png.data(), png.size(), "reference");
    const int w = rows.header().width, h = rows.header().height;
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y) rows.next_rgba8(out.data() + static_cast<std::size_t>(y) * w * 4);
    return out;
}

// Whether inflate_plain_png takes `png`; when it does, its bytes must be libspng's.
bool takes_and_matches(const std::vector<std::uint8_t>& png, const std::string& what) {
    SCOPED_TRACE(what);
    const eclat::ImageData header = eclat::read_png_header(png.data(), png.size(), what);
    std::vector<std::uint8_t> work(eclat::plain_png_work_bytes(header.width, header.height), 0xcd);
    if (!eclat::inflate_plain_png(png.data(), png.size(), header.width, header.height, work.data())) return false;
    work.resize(static_cast<std::size_t>(header.width) * header.height * 4);
    EXPECT_EQ(work, libspng_rgba8(png));
    // decode_png goes through it too: the same bytes.
    EXPECT_EQ(eclat::decode_png(png.data(), png.size(), what).pixels, work);
    return true;
}

// A PNG of `channels`-channel 8-bit rows given filtered (filter byte first): one IDAT holding
// a zlib stream of stored (uncompressed) blocks, so the filters are exactly the ones chosen.
std::vector<std::uint8_t> png_of_filtered_rows(int width, int height, int channels, const std::vector<std::uint8_t>& rows) {
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    auto put32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (24 - 8 * i)));
    };
    auto chunk = [&](const char* type, const std::vector<std::uint8_t>& body) {
        put32(png, static_cast<std::uint32_t>(body.size()));
        const std::size_t start = png.size();
        png.insert(png.end(), type, type + 4);
        png.insert(png.end(), body.begin(), body.end());
        put32(png, crc32_of(png.data() + start, png.size() - start));
    };
    std::vector<std::uint8_t> header;
    put32(header, static_cast<std::uint32_t>(width));
    put32(header, static_cast<std::uint32_t>(height));
    header.insert(header.end(), {8, static_cast<std::uint8_t>(channels == 4 ? 6 : 2), 0, 0, 0});
    chunk("IHDR", header);
    std::vector<std::uint8_t> zlib = {0x78, 0x01};
    std::size_t at = 0;
    do {
        const std::size_t n = std::min<std::size_t>(rows.size() - at, 65535);
        zlib.push_back(at + n == rows.size() ? 1 : 0);  // BFINAL, BTYPE 00 (stored)
        zlib.insert(zlib.end(), {static_cast<std::uint8_t>(n), static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(~n),
                                 static_cast<std::uint8_t>(~n >> 8)});
        zlib.insert(zlib.end(), rows.begin() + static_cast<std::ptrdiff_t>(at),
                    rows.begin() + static_cast<std::ptrdiff_t>(at + n));
        at += n;
    } while (at < rows.size());
    std::uint32_t s1 = 1, s2 = 0;  // Adler-32
    for (std::uint8_t byte : rows) {
        s1 = (s1 + byte) % 65521;
        s2 = (s2 + s1) % 65521;
    }
    put32(zlib, (s2 << 16) | s1);
    chunk("IDAT", zlib);
    chunk("IEND", {});
    return png;
}

// Rows with the filter bytes `filters` (cycled) and, after each, random bytes, or (flat) mostly
// zeros with a rare small value.
std::vector<std::uint8_t> filtered_rows(int width, int height, int channels, const std::vector<int>& filters, bool flat,
                                        std::uint32_t seed) {
    const std::size_t stride = static_cast<std::size_t>(width) * channels;
    std::vector<std::uint8_t> rows((stride + 1) * height);
    std::uint32_t state = seed;
    for (int y = 0; y < height; ++y) {
        std::uint8_t* row = rows.data() + y * (stride + 1);
        row[0] = static_cast<std::uint8_t>(filters[static_cast<std::size_t>(y) % filters.size()]);
        for (std::size_t i = 1; i <= stride; ++i) {
            state = state * 1664525u + 1013904223u;
            row[i] = static_cast<std::uint8_t>(flat ? ((state >> 24) < 16 ? (state >> 20) & 3 : 0) : state >> 24);
        }
    }
    return rows;
}

using UnfilterRow = bool (*)(int, const std::uint8_t*, std::uint8_t*, const std::uint8_t*, std::size_t, std::size_t);

// The RGBA8 image of filtered `rows` through `unfilter`, each row undone where it lies or
// moved down by `shift` bytes per row (row y to y · stride, as inflate_plain_png does for RGBA).
std::vector<std::uint8_t> unfiltered_rgba8(std::vector<std::uint8_t> rows, int width, int height, int channels,
                                           UnfilterRow unfilter, bool move_down) {
    const std::size_t stride = static_cast<std::size_t>(width) * channels, w = static_cast<std::size_t>(width);
    const std::uint8_t* prior = nullptr;
    for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
        const std::uint8_t* src = rows.data() + y * (stride + 1) + 1;
        std::uint8_t* dst = move_down ? rows.data() + y * stride : rows.data() + y * (stride + 1) + 1;
        EXPECT_TRUE(unfilter(src[-1], src, dst, prior, stride, static_cast<std::size_t>(channels)));
        prior = dst;
    }
    std::vector<std::uint8_t> out(w * height * 4, 255);
    for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
        const std::uint8_t* row = rows.data() + (move_down ? y * stride : y * (stride + 1) + 1);
        for (std::size_t x = 0; x < w; ++x)
            std::copy_n(row + x * channels, channels, out.begin() + static_cast<std::ptrdiff_t>((y * w + x) * 4));
    }
    return out;
}
}  // namespace

TEST(PngInflate, PlainFilesDecodeToLibspngsBytes) {
    if (!eclat::plain_png_inflate_available()) GTEST_SKIP() << "built without libdeflate: libspng decodes every PNG";
    const fs::path dir = fresh_dir();
    for (auto [w, h] : {std::pair{1, 1}, std::pair{3, 7}, std::pair{97, 61}, std::pair{1280, 72}}) {
        const std::string size = std::to_string(w) + "x" + std::to_string(h);
        // Ours: RGBA, SUB filter, one IDAT.
        const fs::path ours = dir / ("ours-" + size + ".png");
        eclat::save_image_rgba8(ours, w, h, pixels(w, h, 4, 1));
        EXPECT_TRUE(takes_and_matches(read_file(ours), "ours " + size));
        // libpng through OpenImageIO: adaptive filters and 8 KiB IDATs, RGB and RGBA. Several
        // IDATs are joined into a buffer nobody zeroes first, so each file is decoded with that
        // buffer pre-filled two ways: a byte the copies missed breaks the stream's checksum, and
        // the plain path would decline the file.
        for (int channels : {3, 4}) {
            const fs::path theirs = dir / ("libpng-" + std::to_string(channels) + "-" + size + ".png");
            const std::vector<std::uint8_t> p = pixels(w, h, channels, 2);
            write_oiio_image(theirs, w, h, channels, OIIO::TypeDesc::UINT8, p.data());
            struct Reset {
                ~Reset() { eclat::set_unwritten_byte_fill(std::nullopt); }
            } reset;
            for (std::uint8_t fill : {std::uint8_t{0x00}, std::uint8_t{0xff}}) {
                eclat::set_unwritten_byte_fill(fill);
                EXPECT_TRUE(takes_and_matches(read_file(theirs), "libpng " + std::to_string(channels) + " channels " + size +
                                                                     " fill " + std::to_string(fill)));
            }
        }
    }
}

TEST(PngInflate, LeavesOtherFilesToLibspng) {
    const fs::path dir = fresh_dir();
    constexpr int w = 64, h = 48;
    auto declined = [&](const std::vector<std::uint8_t>& png, const std::string& what) {
        SCOPED_TRACE(what);
        std::vector<std::uint8_t> work(eclat::plain_png_work_bytes(w, h));
        EXPECT_FALSE(eclat::inflate_plain_png(png.data(), png.size(), w, h, work.data()));
    };
    const std::vector<std::uint8_t> grey = pixels(w, h, 1, 3);
    write_oiio_image(dir / "grey.png", w, h, 1, OIIO::TypeDesc::UINT8, grey.data());
    declined(read_file(dir / "grey.png"), "grey");
    std::vector<std::uint16_t> wide(static_cast<std::size_t>(w) * h * 4, 40000);
    write_oiio_image(dir / "sixteen.png", w, h, 4, OIIO::TypeDesc::UINT16, wide.data());
    declined(read_file(dir / "sixteen.png"), "16-bit");

    eclat::save_image_rgba8(dir / "plain.png", w, h, pixels(w, h, 4, 4));
    const std::vector<std::uint8_t> plain = read_file(dir / "plain.png");
    // A tRNS chunk (colour key) after IHDR: 33 bytes of IHDR chunk after the 8-byte signature.
    std::vector<std::uint8_t> trns = plain;
    std::uint8_t chunk[] = {0, 0, 0, 6, 't', 'R', 'N', 'S', 0, 1, 0, 2, 0, 3, 0, 0, 0, 0};
    const std::uint32_t crc = crc32_of(chunk + 4, 10);
    for (int i = 0; i < 4; ++i) chunk[14 + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
    trns.insert(trns.begin() + 33, std::begin(chunk), std::end(chunk));
    declined(trns, "tRNS");
    EXPECT_EQ(eclat::decode_png(trns.data(), trns.size(), "trns.png").source_channels, 4);  // libspng read it
    // The image data's CRC broken: declined, and decode_png gives what libspng makes of it (it
    // does not check the CRC of the IDAT whose stream ends the image).
    std::vector<std::uint8_t> bad_crc = plain;
    bad_crc[bad_crc.size() - 12 - 1] ^= 0x55;  // the last byte of IDAT's CRC (IEND is the last 12 bytes)
    declined(bad_crc, "bad CRC");
    EXPECT_EQ(eclat::decode_png(bad_crc.data(), bad_crc.size(), "bad.png").pixels, libspng_rgba8(bad_crc));
    // Bytes after IEND.
    std::vector<std::uint8_t> trailing = plain;
    trailing.push_back(0);
    declined(trailing, "trailing byte");
    // Cut inside IDAT.
    declined(std::vector<std::uint8_t>(plain.begin(), plain.begin() + static_cast<std::ptrdiff_t>(plain.size() / 2)),
             "truncated");
    // The same file whole is taken (or this test would prove nothing about the cases above).
    if (eclat::plain_png_inflate_available()) {
        std::vector<std::uint8_t> work(eclat::plain_png_work_bytes(w, h));
        EXPECT_TRUE(eclat::inflate_plain_png(plain.data(), plain.size(), w, h, work.data()));
    }
}

TEST(PngInflate, EveryFilterAtEveryWidthUnfiltersToLibspngsBytes) {
    // Widths 1-5: a row shorter than one vector; 16, 17: one RGBA block of four pixels and the
    // tail after it; 1281: many blocks and a tail, as a 1280 golden one pixel wider.
    const std::vector<std::vector<int>> patterns = {{0}, {1}, {2}, {3}, {4}, {3, 4, 1, 2, 0, 4, 3}, {4, 3, 2, 4, 1, 3, 0}};
    for (int channels : {3, 4})
        for (int width : {1, 2, 3, 5, 16, 17, 1281})
            for (std::size_t p = 0; p < patterns.size(); ++p)
                for (bool flat : {false, true}) {
                    const int height = 7;
                    const std::string what = std::to_string(channels) + " channels, width " + std::to_string(width) +
                                             ", filters #" + std::to_string(p) + (flat ? ", flat" : ", random");
                    SCOPED_TRACE(what);
                    const std::vector<std::uint8_t> rows = filtered_rows(width, height, channels, patterns[p], flat,
                                                                         static_cast<std::uint32_t>(width * 31 + p));
                    const std::vector<std::uint8_t> png = png_of_filtered_rows(width, height, channels, rows);
                    const std::vector<std::uint8_t> reference = libspng_rgba8(png);
                    if (eclat::plain_png_inflate_available()) {
                        EXPECT_TRUE(takes_and_matches(png, what));
                    }
                    for (bool move_down : {false, true}) {
                        EXPECT_EQ(unfiltered_rgba8(rows, width, height, channels, eclat::unfilter_png_row, move_down), reference)
                            << "unfilter_png_row, " << (move_down ? "moving down" : "in place");
                        EXPECT_EQ(unfiltered_rgba8(rows, width, height, channels, eclat::unfilter_png_row_generic, move_down),
                                  reference)
                            << "unfilter_png_row_generic, " << (move_down ? "moving down" : "in place");
                    }
                }
}

TEST(PngInflate, UnfilterRejectsFilterTypesPastFour) {
    std::vector<std::uint8_t> row(12, 7);
    for (UnfilterRow unfilter : {UnfilterRow{eclat::unfilter_png_row}, UnfilterRow{eclat::unfilter_png_row_generic}}) {
        EXPECT_FALSE(unfilter(5, row.data(), row.data(), nullptr, row.size(), 4));
        EXPECT_FALSE(unfilter(255, row.data(), row.data(), nullptr, row.size(), 3));
        EXPECT_EQ(row, std::vector<std::uint8_t>(12, 7));
    }
}
