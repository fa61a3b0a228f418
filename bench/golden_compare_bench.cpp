// A snapshot's golden comparison (the finishing half of a passing case): a 1280×720 render
// against its golden PNG, as compare_rgba8 does it now (the golden decoded row by row into one
// reused row, each row compared as it comes) and as it did before (the golden read and decoded
// whole into fresh buffers, its alpha checked in a second pass, then compared). The golden is
// tests/snapshots/showcase.png (a 480×270 render) tiled to 1280×720 and written by our encoder,
// as every golden is; ECLAT_BENCH_GOLDEN=FILE.png (an opaque RGBA8 PNG) times that file instead.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "assets/image.hpp"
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

// The comparison before rows: load_image (a fresh buffer of the whole golden), the opacity
// pass, then the pixels.
void BM_GoldenCompareWhole(benchmark::State& state) {
    const Golden& g = golden();
    for (auto _ : state) {
        const ImageData decoded = load_image(g.file);
        bool opaque = true;
        for (std::size_t i = 3; i < decoded.pixels.size(); i += 4) opaque = opaque && decoded.pixels[i] == 255;
        const PixelCompareStats s = compare_rgba8_pixels(g.image.pixels.data(), decoded.pixels.data(), decoded.pixels.size() / 4,
                                                         2.0 / 255.0);
        if (!opaque || s.failing != 0) state.SkipWithError("the golden did not pass");
    }
}

BENCHMARK(BM_GoldenCompareRows)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_GoldenCompareWhole)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace
}  // namespace eclat

BENCHMARK_MAIN();
