// The PNG (libspng) and JPEG (TurboJPEG) hot path against OpenImageIO's decode, the reference
// it replaced: same size, component type, source_channels and every byte of RGBA, for PNGs of
// every colour type and bit depth (palette, tRNS, grey, 16-bit, interlaced), JPEGs of every
// subsampling, the repository's images and, when ../shared is present, the sample textures;
// and that every decoder and the mip chain write every byte of the buffer they are given.
#include <gtest/gtest.h>
#include <spng.h>
#include <turbojpeg.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "assets/buffer_memory.hpp"
#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "assets/mipmaps.hpp"
#include "core/error.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using eclat::ImageData;
using eclat::PixelType;

namespace {

fs::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(::testing::TempDir()) / (std::string("eclat_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write_file(const fs::path& path, const void* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

std::vector<std::uint8_t> read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Our decode (file and memory) equals OpenImageIO's (through its module), field by field and
// byte by byte.
void expect_same_as_oiio(const fs::path& path) {
    SCOPED_TRACE(path.string());
    const ImageData reference = eclat::oiio_decode_file(path.string());
    const std::vector<std::uint8_t> bytes = read_file(path);
    for (const ImageData& ours : {eclat::load_image(path), eclat::load_image_from_memory(bytes, path.string())}) {
        EXPECT_EQ(ours.width, reference.width);
        EXPECT_EQ(ours.height, reference.height);
        EXPECT_EQ(ours.source_channels, reference.source_channels);
        EXPECT_EQ(ours.type, reference.type);
        ASSERT_EQ(ours.pixels.size(), reference.pixels.size());
        std::size_t first_difference = 0;
        while (first_difference < ours.pixels.size() && ours.pixels[first_difference] == reference.pixels[first_difference])
            ++first_difference;
        EXPECT_EQ(first_difference, ours.pixels.size()) << "first differing byte";
    }
    // The header-only read (eclat check) goes through the same libraries: it says what
    // OpenImageIO's header says.
    const ImageData header = eclat::load_image_header(path), oiio_header = eclat::oiio_read_header(path.string());
    EXPECT_EQ(header.width, oiio_header.width);
    EXPECT_EQ(header.height, oiio_header.height);
    EXPECT_EQ(header.source_channels, oiio_header.source_channels);
    EXPECT_EQ(header.type, oiio_header.type);
    EXPECT_TRUE(header.pixels.empty());
}

// A PNG of the given colour type and depth whose samples cover the whole range, written by
// libspng (OpenImageIO writes no palette, tRNS or sub-byte depths).
struct PngSpec {
    const char* name;
    int color_type;
    int bit_depth;
    bool trns = false;
    bool interlaced = false;
};

void write_png(const fs::path& path, const PngSpec& s, int width, int height) {
    spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    ASSERT_TRUE(ctx);
    spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
    spng_ihdr ihdr{};
    ihdr.width = static_cast<std::uint32_t>(width);
    ihdr.height = static_cast<std::uint32_t>(height);
    ihdr.bit_depth = static_cast<std::uint8_t>(s.bit_depth);
    ihdr.color_type = static_cast<std::uint8_t>(s.color_type);
    ihdr.interlace_method = s.interlaced ? SPNG_INTERLACE_ADAM7 : SPNG_INTERLACE_NONE;
    ASSERT_EQ(spng_set_ihdr(ctx, &ihdr), 0);
    const int samples = s.color_type == SPNG_COLOR_TYPE_GRAYSCALE         ? 1
                        : s.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ? 2
                        : s.color_type == SPNG_COLOR_TYPE_TRUECOLOR       ? 3
                        : s.color_type == SPNG_COLOR_TYPE_INDEXED         ? 1
                                                                          : 4;
    if (s.color_type == SPNG_COLOR_TYPE_INDEXED) {
        spng_plte plte{};
        plte.n_entries = 1u << s.bit_depth;
        for (std::uint32_t i = 0; i < plte.n_entries; ++i)
            plte.entries[i] = {static_cast<std::uint8_t>(i * 53), static_cast<std::uint8_t>(255 - i * 7),
                               static_cast<std::uint8_t>(i * 131), 0};
        ASSERT_EQ(spng_set_plte(ctx, &plte), 0);
    }
    if (s.trns) {
        spng_trns trns{};
        if (s.color_type == SPNG_COLOR_TYPE_INDEXED) {
            trns.n_type3_entries = 3;
            trns.type3_alpha[0] = 0;
            trns.type3_alpha[1] = 128;
            trns.type3_alpha[2] = 200;
        } else {
            // The first texel of row 1 (samples 7, 10, 13 below) becomes transparent.
            trns.gray = 7;
            trns.red = 7;
            trns.green = 10;
            trns.blue = 13;
        }
        ASSERT_EQ(spng_set_trns(ctx, &trns), 0);
    }
    // Packed rows: samples cycle through every value the depth holds (0 and 1 included).
    const std::size_t row_bits = static_cast<std::size_t>(width) * samples * s.bit_depth;
    const std::size_t row_bytes = (row_bits + 7) / 8;
    std::vector<std::uint8_t> data(row_bytes * height);
    const std::uint32_t max = s.bit_depth == 16 ? 65535u : (1u << s.bit_depth) - 1;
    for (int y = 0; y < height; ++y)
        for (int i = 0; i < width * samples; ++i) {
            std::uint32_t v = static_cast<std::uint32_t>(y * 7 + i * (s.bit_depth == 16 ? 4099 : 3)) % (max + 1);
            if (s.color_type == SPNG_COLOR_TYPE_INDEXED) v %= 1u << s.bit_depth;
            std::uint8_t* row = data.data() + y * row_bytes;
            if (s.bit_depth == 16) {
                // SPNG_FMT_PNG takes 16-bit samples in host byte order (libspng swaps them).
                const auto sample = static_cast<std::uint16_t>(v);
                std::memcpy(row + i * 2, &sample, 2);
            } else if (s.bit_depth == 8) {
                row[i] = static_cast<std::uint8_t>(v);
            } else {
                const int bit = i * s.bit_depth;
                row[bit / 8] |= static_cast<std::uint8_t>(v << (8 - s.bit_depth - bit % 8));
            }
        }
    ASSERT_EQ(spng_encode_image(ctx, data.data(), data.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE), 0);
    std::size_t size = 0;
    int rc = 0;
    void* png = spng_get_png_buffer(ctx, &size, &rc);
    ASSERT_TRUE(png) << spng_strerror(rc);
    write_file(path, png, size);
    std::free(png);
    spng_ctx_free(ctx);
}

// A JPEG from a varied RGB (or grey) pattern: TurboJPEG writes every subsampling libjpeg reads.
void write_jpeg(const fs::path& path, int width, int height, int pixel_format, int subsampling, int flags) {
    const int channels = tjPixelSize[pixel_format];
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * channels);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>((i * 29 + (i / 97) * 13) % 256);
    tjhandle tj = tjInitCompress();
    unsigned char* jpeg = nullptr;
    unsigned long size = 0;
    ASSERT_EQ(tjCompress2(tj, pixels.data(), width, 0, height, pixel_format, &jpeg, &size, subsampling, 90, flags), 0)
        << tjGetErrorStr2(tj);
    write_file(path, jpeg, size);
    tjFree(jpeg);
    tjDestroy(tj);
}

std::vector<fs::path> images_under(const fs::path& dir) {
    std::vector<fs::path> found;
    if (!fs::exists(dir)) return found;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        const std::vector<std::uint8_t> head = [&] {
            std::ifstream in(entry.path(), std::ios::binary);
            std::vector<std::uint8_t> h(8);
            in.read(reinterpret_cast<char*>(h.data()), 8);
            h.resize(static_cast<std::size_t>(in.gcount()));
            return h;
        }();
        if (eclat::has_png_signature(head.data(), head.size()) || eclat::has_jpeg_signature(head.data(), head.size()))
            found.push_back(entry.path());
    }
    std::sort(found.begin(), found.end());
    return found;
}

// Decoded pixels and mip levels are not zeroed before a decoder writes them (ByteBuffer), so a
// byte it skipped would hold whatever the memory held. Under set_unwritten_byte_fill every such
// buffer starts as one byte value; two values must give the same pixels from every path.
struct Decoded {
    ImageData file, memory, oiio;
    std::vector<ImageData> linear_mips, srgb_mips;
};

Decoded decode_with_fill(const fs::path& path, std::uint8_t fill, bool with_oiio) {
    struct Reset {
        ~Reset() { eclat::set_unwritten_byte_fill(std::nullopt); }
    } reset;
    eclat::set_unwritten_byte_fill(fill);
    Decoded d;
    d.file = eclat::load_image(path);
    d.memory = eclat::load_image_from_memory(read_file(path), path.string());
    if (with_oiio) d.oiio = eclat::oiio_decode_file(path.string());
    d.linear_mips = eclat::build_mip_chain(d.file, false);
    d.srgb_mips = eclat::build_mip_chain(d.file, true);
    return d;
}

// The index of the first byte where `a` and `b` differ (their common size if none).
std::size_t first_difference(const eclat::ByteBuffer& a, const eclat::ByteBuffer& b) {
    const std::size_t n = std::min(a.size(), b.size());
    return static_cast<std::size_t>(std::mismatch(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n), b.begin()).first -
                                    a.begin());
}

void expect_same_bytes(const ImageData& a, const ImageData& b, const std::string& what) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size()) << what;
    EXPECT_EQ(first_difference(a.pixels, b.pixels), a.pixels.size()) << what << ": first byte that depends on the fill";
}

void expect_every_byte_written(const fs::path& path, bool with_oiio = true) {
    SCOPED_TRACE(path.string());
    const Decoded zeros = decode_with_fill(path, 0x00, with_oiio), ones = decode_with_fill(path, 0xff, with_oiio);
    ASSERT_FALSE(zeros.file.pixels.empty());
    expect_same_bytes(zeros.file, ones.file, "load_image");
    expect_same_bytes(zeros.memory, ones.memory, "load_image_from_memory");
    if (with_oiio) expect_same_bytes(zeros.oiio, ones.oiio, "oiio_decode_file");
    ASSERT_EQ(zeros.linear_mips.size(), ones.linear_mips.size());
    ASSERT_EQ(zeros.srgb_mips.size(), ones.srgb_mips.size());
    for (std::size_t level = 0; level < zeros.linear_mips.size(); ++level) {
        expect_same_bytes(zeros.linear_mips[level], ones.linear_mips[level], "linear mip " + std::to_string(level + 1));
        expect_same_bytes(zeros.srgb_mips[level], ones.srgb_mips[level], "sRGB mip " + std::to_string(level + 1));
    }
}

}  // namespace

TEST(ImageCodec, EveryPngColourTypeAndDepthMatchesOpenImageIO) {
    const fs::path dir = fresh_dir();
    const PngSpec specs[] = {
        {"grey1", SPNG_COLOR_TYPE_GRAYSCALE, 1},
        {"grey2", SPNG_COLOR_TYPE_GRAYSCALE, 2},
        {"grey4", SPNG_COLOR_TYPE_GRAYSCALE, 4},
        {"grey8", SPNG_COLOR_TYPE_GRAYSCALE, 8},
        {"grey16", SPNG_COLOR_TYPE_GRAYSCALE, 16},
        {"grey8_trns", SPNG_COLOR_TYPE_GRAYSCALE, 8, true},
        {"grey16_trns", SPNG_COLOR_TYPE_GRAYSCALE, 16, true},
        {"grey_alpha8", SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, 8},
        {"grey_alpha16", SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, 16},
        {"rgb8", SPNG_COLOR_TYPE_TRUECOLOR, 8},
        {"rgb16", SPNG_COLOR_TYPE_TRUECOLOR, 16},
        {"rgb8_trns", SPNG_COLOR_TYPE_TRUECOLOR, 8, true},
        {"rgba8", SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 8},
        {"rgba16", SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 16},
        {"palette1", SPNG_COLOR_TYPE_INDEXED, 1},
        {"palette2", SPNG_COLOR_TYPE_INDEXED, 2},
        {"palette4", SPNG_COLOR_TYPE_INDEXED, 4},
        {"palette8", SPNG_COLOR_TYPE_INDEXED, 8},
        {"palette8_trns", SPNG_COLOR_TYPE_INDEXED, 8, true},
        {"palette2_trns", SPNG_COLOR_TYPE_INDEXED, 2, true},
        {"rgba8_interlaced", SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 8, false, true},
        {"grey2_interlaced", SPNG_COLOR_TYPE_GRAYSCALE, 2, false, true},
    };
    for (const PngSpec& s : specs) {
        const fs::path file = dir / (std::string(s.name) + ".png");
        write_png(file, s, 37, 11);  // odd width: sub-byte rows end mid-byte
        expect_same_as_oiio(file);
    }
}

TEST(ImageCodec, TransparencyAndDepthAreKeptNotFlattened) {
    // Not only equal to OpenImageIO: the properties it is equal in are the ones we expect.
    const fs::path dir = fresh_dir();
    write_png(dir / "p.png", {"p", SPNG_COLOR_TYPE_INDEXED, 8, true}, 4, 1);
    const ImageData palette = eclat::load_image(dir / "p.png");
    EXPECT_EQ(palette.source_channels, 4);
    // Row 0 holds indices 0, 3, 6, 9: alpha 0 for index 0, opaque for those past the tRNS entries.
    EXPECT_EQ(palette.pixels[3], 0);
    EXPECT_EQ(palette.pixels[4 + 3], 255);
    EXPECT_EQ(palette.pixels[4], 3 * 53);
    // Grey tRNS: the texel of value 7 (row 1, column 0) is transparent, the others opaque.
    write_png(dir / "t.png", {"t", SPNG_COLOR_TYPE_GRAYSCALE, 8, true}, 2, 2);
    const ImageData keyed = eclat::load_image(dir / "t.png");
    EXPECT_EQ(keyed.source_channels, 2);
    EXPECT_EQ(keyed.pixels[3], 255);
    EXPECT_EQ(keyed.pixels[2 * 4 + 3], 0);
    EXPECT_EQ(keyed.pixels[2 * 4], 7);
    write_png(dir / "g.png", {"g", SPNG_COLOR_TYPE_GRAYSCALE, 16}, 2, 1);
    const ImageData grey = eclat::load_image(dir / "g.png");
    EXPECT_EQ(grey.type, PixelType::u16);
    EXPECT_EQ(grey.source_channels, 1);
    std::uint16_t texel[4];
    std::memcpy(texel, grey.pixels.data() + 8, 8);  // second sample: value 4099, grey → RGB
    EXPECT_EQ(texel[0], 4099);
    EXPECT_EQ(texel[2], 4099);
    EXPECT_EQ(texel[3], 65535);
}

TEST(ImageCodec, EveryJpegSubsamplingMatchesOpenImageIO) {
    const fs::path dir = fresh_dir();
    struct Case {
        const char* name;
        int format, subsampling, flags;
    } cases[] = {
        {"s444", TJPF_RGB, TJSAMP_444, 0},
        {"s422", TJPF_RGB, TJSAMP_422, 0},
        {"s420", TJPF_RGB, TJSAMP_420, 0},
        {"s440", TJPF_RGB, TJSAMP_440, 0},
        {"s411", TJPF_RGB, TJSAMP_411, 0},
        {"grey", TJPF_GRAY, TJSAMP_GRAY, 0},
        {"progressive", TJPF_RGB, TJSAMP_420, TJFLAG_PROGRESSIVE},
        // CMYK (written as YCCK) is not on the hot path: it must still decode as OpenImageIO does.
        {"cmyk", TJPF_CMYK, TJSAMP_444, 0},
    };
    for (const Case& c : cases) {
        const fs::path file = dir / (std::string(c.name) + ".jpg");
        write_jpeg(file, 45, 29, c.format, c.subsampling, c.flags);  // sizes that are no block multiple
        expect_same_as_oiio(file);
    }
}

TEST(ImageCodec, RepositoryImagesMatchOpenImageIO) {
    const fs::path root = ECLAT_SOURCE_DIR;
    std::vector<fs::path> files = images_under(root / "assets");
    // Not tests/data/gltf-corpus: its image files are validator cases, some deliberately no image
    // (bytes of no format under a .png name, a PNG signature with garbage after it).
    for (const fs::path& f : images_under(root / "tests" / "data"))
        if (f.parent_path().filename() != "gltf-corpus") files.push_back(f);
    ASSERT_GE(files.size(), 5u);  // the rock textures and the test PNGs at least
    for (const fs::path& f : files) expect_same_as_oiio(f);
}

TEST(ImageCodec, SampleModelTexturesMatchOpenImageIO) {
    const fs::path samples = fs::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples";
    if (!fs::exists(samples)) GTEST_SKIP() << samples << " is absent";
    const std::vector<fs::path> files = images_under(samples);
    ASSERT_FALSE(files.empty());
    for (const fs::path& f : files) expect_same_as_oiio(f);
}

TEST(ImageCodec, DecoderIsPickedByMagicBytesNotName) {
    const fs::path dir = fresh_dir();
    write_png(dir / "really-a-png.jpg", {"x", SPNG_COLOR_TYPE_TRUECOLOR, 8}, 3, 2);
    EXPECT_EQ(eclat::load_image(dir / "really-a-png.jpg").source_channels, 3);
    write_jpeg(dir / "really-a-jpeg.png", 8, 8, TJPF_GRAY, TJSAMP_GRAY, 0);
    const std::vector<std::uint8_t> bytes = read_file(dir / "really-a-jpeg.png");
    EXPECT_EQ(eclat::load_image_from_memory(bytes, "embedded.png").source_channels, 1);
}

TEST(ImageCodec, OversizedHeadersAreRefusedBeforeDecoding) {
    // A valid 1x1 PNG whose IHDR is rewritten to claim 16384² at 16 bits (2 GiB of RGBA16),
    // with its CRC fixed so that only the size check can refuse it.
    const fs::path dir = fresh_dir();
    write_png(dir / "big.png", {"big", SPNG_COLOR_TYPE_GRAYSCALE, 16}, 1, 1);
    std::vector<std::uint8_t> png = read_file(dir / "big.png");
    for (int i : {16, 20}) {  // IHDR width, height: big-endian 16384
        png[i] = 0;
        png[i + 1] = 0;
        png[i + 2] = 0x40;
        png[i + 3] = 0;
    }
    std::uint32_t crc = 0xffffffffu;  // over "IHDR" and its 13 data bytes (12..28)
    for (int i = 12; i < 29; ++i) {
        crc ^= png[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    crc ^= 0xffffffffu;
    for (int k = 0; k < 4; ++k) png[29 + k] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
    try {
        eclat::load_image_from_memory(png, "big.png");
        ADD_FAILURE() << "no error";
    } catch (const eclat::Error& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "big.png: image 16384x16384 would decode to 2147483648 bytes, more than the limit image_bytes"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ImageCodec, TruncatedPngIsRefusedByName) {
    const fs::path dir = fresh_dir();
    write_png(dir / "t.png", {"t", SPNG_COLOR_TYPE_TRUECOLOR, 8}, 64, 64);
    std::vector<std::uint8_t> bytes = read_file(dir / "t.png");
    bytes.resize(bytes.size() / 2);
    try {
        eclat::load_image_from_memory(bytes, "t.png");
        ADD_FAILURE() << "no error";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("t.png: cannot decode image", 0), 0u) << e.what();
    }
}

TEST(ImageCodec, EncodedPngAndJpegAreReadBackByOpenImageIO) {
    const fs::path dir = fresh_dir();
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(33) * 17 * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>((i * 37 + i / 4 * 11) % 256);
    eclat::save_image_rgba8(dir / "a.png", 33, 17, rgba);
    const ImageData png = eclat::oiio_decode_file((dir / "a.png").string());
    EXPECT_EQ(png.source_channels, 4);
    EXPECT_EQ(png.pixels, rgba);
    // Deterministic: the same pixels give the same bytes.
    eclat::save_image_rgba8(dir / "b.png", 33, 17, rgba);
    EXPECT_EQ(read_file(dir / "a.png"), read_file(dir / "b.png"));
    // JPEG: lossy, so smooth pixels must come back close; alpha is dropped (opaque).
    for (std::size_t p = 0; p < rgba.size() / 4; ++p) {
        rgba[p * 4] = static_cast<std::uint8_t>(p % 33 * 7);
        rgba[p * 4 + 1] = static_cast<std::uint8_t>(p / 33 * 15);
        rgba[p * 4 + 2] = 128;
    }
    eclat::save_image_rgba8(dir / "c.jpg", 33, 17, rgba);
    const ImageData jpeg = eclat::oiio_decode_file((dir / "c.jpg").string());
    ASSERT_EQ(jpeg.source_channels, 3);
    int worst = 0;
    for (std::size_t i = 0; i < rgba.size(); ++i)
        worst = std::max(worst, i % 4 == 3 ? 255 - jpeg.pixels[i] : std::abs(jpeg.pixels[i] - rgba[i]));
    EXPECT_LE(worst, 6);
}

TEST(ImageCodec, EveryDecoderAndMipLevelWritesEveryByte) {
    const fs::path dir = fresh_dir();
    // libspng (every colour type, depth, tRNS, interlacing) and the plain libdeflate path (RGB8,
    // RGBA8); sizes odd, so rows end mid-byte and mip levels have an unpaired last row/column.
    const PngSpec pngs[] = {
        {"grey2", SPNG_COLOR_TYPE_GRAYSCALE, 2},
        {"grey16_trns", SPNG_COLOR_TYPE_GRAYSCALE, 16, true},
        {"grey_alpha8", SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, 8},
        {"rgb8", SPNG_COLOR_TYPE_TRUECOLOR, 8},
        {"rgb8_trns", SPNG_COLOR_TYPE_TRUECOLOR, 8, true},
        {"rgba8", SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 8},
        {"rgba16", SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 16},
        {"palette4_trns", SPNG_COLOR_TYPE_INDEXED, 4, true},
        {"rgba8_interlaced", SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 8, false, true},
    };
    for (const PngSpec& s : pngs) {
        write_png(dir / (std::string(s.name) + ".png"), s, 37, 11);
        expect_every_byte_written(dir / (std::string(s.name) + ".png"));
    }
    // TurboJPEG into RGBA (alpha included) for colour and grey; CMYK through OpenImageIO.
    write_jpeg(dir / "s420.jpg", 45, 29, TJPF_RGB, TJSAMP_420, 0);
    write_jpeg(dir / "grey.jpg", 45, 29, TJPF_GRAY, TJSAMP_GRAY, 0);
    write_jpeg(dir / "cmyk.jpg", 45, 29, TJPF_CMYK, TJSAMP_444, 0);
    for (const char* name : {"s420.jpg", "grey.jpg", "cmyk.jpg"}) expect_every_byte_written(dir / name);
    // A truncated JPEG still decodes (a warning): the rows past the data must be written too.
    std::vector<std::uint8_t> jpeg = read_file(dir / "s420.jpg");
    jpeg.resize(jpeg.size() / 2);
    write_file(dir / "truncated.jpg", jpeg.data(), jpeg.size());
    expect_every_byte_written(dir / "truncated.jpg", false);
    // OpenImageIO's other paths: 8-bit RGB spread to RGBA in bands, grey + alpha at 16 bits,
    // float grey read straight into the RGBA buffer and filled out.
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(21) * 13 * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 41 % 251);
    eclat_test::write_oiio_image(dir / "rgb.tga", 21, 13, 3, OIIO_NAMESPACE::TypeDesc::UINT8, rgb.data());
    std::vector<std::uint16_t> grey_alpha(static_cast<std::size_t>(21) * 13 * 2);
    for (std::size_t i = 0; i < grey_alpha.size(); ++i) grey_alpha[i] = static_cast<std::uint16_t>(i * 2311 % 65521);
    eclat_test::write_oiio_image(dir / "ga16.tif", 21, 13, 2, OIIO_NAMESPACE::TypeDesc::UINT16, grey_alpha.data());
    std::vector<float> grey(static_cast<std::size_t>(21) * 13);
    for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<float>(i) / 97.0f;
    eclat_test::write_oiio_image(dir / "grey.exr", 21, 13, 1, OIIO_NAMESPACE::TypeDesc::FLOAT, grey.data());
    for (const char* name : {"rgb.tga", "ga16.tif", "grey.exr"}) expect_every_byte_written(dir / name);
}

TEST(ImageCodec, UnwrittenByteFillShowsInBytesNobodyWrites) {
    // The seam the test above relies on: a buffer nobody writes holds the fill.
    struct Reset {
        ~Reset() { eclat::set_unwritten_byte_fill(std::nullopt); }
    } reset;
    eclat::ByteBuffer bytes;
    for (std::size_t size : {std::size_t{100}, std::size_t{3} << 20}) {
        eclat::set_unwritten_byte_fill(0xa5);
        eclat::allocate_bytes(bytes, size);
        ASSERT_EQ(bytes.size(), size);
        EXPECT_EQ(std::count(bytes.begin(), bytes.end(), 0xa5), static_cast<std::ptrdiff_t>(size));
    }
    // A std::vector (tinygltf's buffers) still comes back zeroed, whatever the fill.
    std::vector<std::uint8_t> zeroed;
    eclat::allocate_bytes(zeroed, std::size_t{3} << 20);
    EXPECT_EQ(std::count(zeroed.begin(), zeroed.end(), 0), static_cast<std::ptrdiff_t>(zeroed.size()));
}
