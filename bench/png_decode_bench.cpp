// A PNG texture's decode (issue 14: the snapshot batch decodes WaterBottle's four 2048² RGB
// textures and FlightHelmet's fifteen 512² ones): WaterBottle's base colour (1433 of its 2048 rows
// Avg, 409 Up, 169 Paeth) decoded whole by decode_png, and its rows' unfilter alone (from the inflated rows into
// a separate image, so each iteration starts from the same bytes) through unfilter_png_row and
// through its generic reference (assets/png_unfilter.hpp). ECLAT_BENCH_PNG=FILE.png (8-bit RGB
// or RGBA) times that file instead. Skipped when the sample (../shared/gltf-samples) is absent;
// the unfilter cases are built only where libdeflate's header is found (they inflate the rows
// with it).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#if __has_include(<libdeflate.h>)
#include <libdeflate.h>
#define ECLAT_BENCH_HAVE_LIBDEFLATE 1
#endif

#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "assets/png_unfilter.hpp"

namespace eclat {
namespace {

std::filesystem::path texture_file() {
    if (const char* own = std::getenv("ECLAT_BENCH_PNG")) return own;
    return std::filesystem::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples" / "WaterBottle" / "glTF" /
           "WaterBottle_baseColor.png";
}

const std::vector<std::uint8_t>& texture_bytes() {
    static const std::vector<std::uint8_t> bytes = [] {
        std::ifstream in(texture_file(), std::ios::binary);
        return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }();
    return bytes;
}

bool have_texture(benchmark::State& state) {
    if (!texture_bytes().empty()) return true;
    state.SkipWithError(("missing: " + texture_file().string()).c_str());
    return false;
}

void BM_DecodePngTexture(benchmark::State& state) {
    if (!have_texture(state)) return;
    const std::vector<std::uint8_t>& bytes = texture_bytes();
    for (auto _ : state) benchmark::DoNotOptimize(decode_png(bytes.data(), bytes.size(), "texture").pixels.data());
}

#if defined(ECLAT_BENCH_HAVE_LIBDEFLATE)
std::uint32_t be32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

struct FilteredRows {
    std::size_t width = 0, height = 0, bpp = 0;
    std::vector<std::uint8_t> rows;  // each row's filter byte, then its bytes
};

// The texture's IDATs joined and inflated (no CRC or chunk checks: a bench of a known file).
const FilteredRows& filtered_rows() {
    static const FilteredRows out = [] {
        FilteredRows f;
        const std::vector<std::uint8_t>& png = texture_bytes();
        std::vector<std::uint8_t> idat;
        for (std::size_t at = 8; at + 12 <= png.size();) {
            const std::uint32_t length = be32(png.data() + at);
            const std::uint8_t* type = png.data() + at + 4;
            if (std::memcmp(type, "IHDR", 4) == 0) {
                f.width = be32(type + 4);
                f.height = be32(type + 8);
                f.bpp = type[13] == 6 ? 4 : 3;
            } else if (std::memcmp(type, "IDAT", 4) == 0) {
                idat.insert(idat.end(), type + 4, type + 4 + length);
            }
            at += 12 + std::size_t{length};
        }
        f.rows.resize((f.width * f.bpp + 1) * f.height);
        libdeflate_decompressor* d = libdeflate_alloc_decompressor();
        if (libdeflate_zlib_decompress(d, idat.data(), idat.size(), f.rows.data(), f.rows.size(), nullptr) != LIBDEFLATE_SUCCESS)
            f.rows.clear();
        libdeflate_free_decompressor(d);
        return f;
    }();
    return out;
}

void BM_UnfilterPngTexture(benchmark::State& state, bool generic) {
    if (!have_texture(state)) return;
    const FilteredRows& f = filtered_rows();
    if (f.rows.empty()) {
        state.SkipWithError("not an 8-bit RGB/RGBA PNG libdeflate inflates");
        return;
    }
    const std::size_t stride = f.width * f.bpp;
    std::vector<std::uint8_t> image(stride * f.height);
    for (auto _ : state) {
        const std::uint8_t* prior = nullptr;
        for (std::size_t y = 0; y < f.height; ++y) {
            const std::uint8_t* src = f.rows.data() + y * (stride + 1);
            std::uint8_t* dst = image.data() + y * stride;
            const bool ok = generic ? unfilter_png_row_generic(src[0], src + 1, dst, prior, stride, f.bpp)
                                    : unfilter_png_row(src[0], src + 1, dst, prior, stride, f.bpp);
            if (!ok) state.SkipWithError("a filter type past 4");
            prior = dst;
        }
        benchmark::DoNotOptimize(image.data());
    }
    // Rows per filter type (None, Sub, Up, Avg, Paeth), what the speed depends on.
    const char* const names[] = {"none", "sub", "up", "avg", "paeth"};
    double count[5] = {};
    for (std::size_t y = 0; y < f.height; ++y) count[f.rows[y * (stride + 1)] % 5] += 1;
    for (int i = 0; i < 5; ++i) state.counters[names[i]] = count[i];
}
BENCHMARK_CAPTURE(BM_UnfilterPngTexture, vectorised, false)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_UnfilterPngTexture, generic, true)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
#endif

BENCHMARK(BM_DecodePngTexture)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace
}  // namespace eclat
