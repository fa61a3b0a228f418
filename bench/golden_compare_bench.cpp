// A snapshot's golden comparison (the finishing half of a passing case): a 1280×720 render
// against its golden PNG, as compare_rgba8 does it (a plain PNG inflated by libdeflate into a
// buffer kept between goldens, assets/png_inflate.hpp, where the build has it) and through
// libspng row by row into one reused row (the path without libdeflate; before session 10 the
// golden was decoded whole into fresh memory, 2 % slower than that on this machine). The golden is
// tests/snapshots/showcase.png (a 480×270 render) tiled to 1280×720 and written by our encoder,
// as every golden is; ECLAT_BENCH_GOLDEN=FILE.png (an opaque RGBA8 PNG) times that file instead.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "assets/image_compare.hpp"
#include "assets/pixel_compare.hpp"

namespace eclat {
namespace {

struct Golden {
    std::filesystem::path file;
    ImageData image;
};

const Golden& golden() {
    static const Golden g = [] {
        Golden out;
        if (const char* own = std::getenv("ECLAT_BENCH_GOLDEN")) {
            out.file = own;
            out.image = load_image(out.file);
            return out;
        }
        const ImageData tile = load_image(std::filesystem::path(ECLAT_SOURCE_DIR) / "tests/snapshots/showcase.png");
        out.image.width = 1280;
        out.image.height = 720;
        out.image.source_channels = 4;
        out.image.pixels.resize(1280u * 720u * 4u);
        for (std::size_t y = 0; y < 720; ++y)
            for (std::size_t x = 0; x < 1280; ++x)
                for (std::size_t k = 0; k < 4; ++k)
                    out.image.pixels[(y * 1280 + x) * 4 + k] =
                        tile.pixels[((y % static_cast<std::size_t>(tile.height)) * static_cast<std::size_t>(tile.width) +
                                     x % static_cast<std::size_t>(tile.width)) *
                                        4 +
                                    k];
        out.file = std::filesystem::temp_directory_path() / "eclat_bench_golden.png";
        save_image_rgba8(out.file, 1280, 720, out.image.pixels);
        return out;
    }();
    return g;
}

void BM_GoldenCompareRows(benchmark::State& state) {
    const Golden& g = golden();
    for (auto _ : state) {
        const CompareResult r = compare_rgba8(g.image.pixels, g.image.width, g.image.height, g.file, {});
        if (!r.passed || r.backend != CompareBackend::in_process) state.SkipWithError("the golden did not pass in process");
    }
}

// libspng's rows, each compared as it comes, the alpha checked on the way.
void BM_GoldenCompareLibspngRows(benchmark::State& state) {
    const Golden& g = golden();
    const std::vector<std::uint8_t> bytes = [&] {
        std::ifstream in(g.file, std::ios::binary);
        return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }();
    const std::size_t row_bytes = static_cast<std::size_t>(g.image.width) * 4;
    std::vector<std::uint8_t> row(row_bytes);
    for (auto _ : state) {
        // As compare_rgba8 reads it: the file's bytes each time.
        std::ifstream in(g.file, std::ios::binary);
        std::vector<std::uint8_t> file(bytes.size());
        in.read(reinterpret_cast<char*>(file.data()), static_cast<std::streamsize>(file.size()));
        PngRows rows(file.data(), file.size(), g.file.string());
        PixelCompareAccumulator accumulator(2.0 / 255.0);
        bool opaque = true;
        for (int y = 0; y < g.image.height; ++y) {
            rows.next_rgba8(row.data());
            for (std::size_t i = 3; i < row_bytes; i += 4) opaque = opaque && row[i] == 255;
            accumulator.add(g.image.pixels.data() + static_cast<std::size_t>(y) * row_bytes, row.data(),
                            static_cast<std::size_t>(g.image.width));
        }
        if (!opaque || accumulator.stats().failing != 0) state.SkipWithError("the golden did not pass");
    }
}

BENCHMARK(BM_GoldenCompareRows)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_GoldenCompareLibspngRows)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace
}  // namespace eclat

BENCHMARK_MAIN();
