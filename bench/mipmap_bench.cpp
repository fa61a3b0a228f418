// Mip chains on the CPU (issue 15 item 2): build_mip_chain of a 2048² RGBA8 image, sRGB and
// linear, against the generic per-component loop it must equal byte for byte. The image is a
// smooth gradient with a little noise, as photographed textures are (pure noise would favour
// no path: every path reads the same bytes, but the sRGB search's branches predict worse).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "assets/mipmaps.hpp"

namespace eclat {
namespace {

const ImageData& texture_2048() {
    static const ImageData image = [] {
        ImageData img;
        img.width = img.height = 2048;
        img.source_channels = 4;
        img.pixels.resize(2048u * 2048u * 4u);
        std::mt19937 rng(15);
        std::uniform_int_distribution<int> noise(-6, 6);
        for (int y = 0; y < 2048; ++y)
            for (int x = 0; x < 2048; ++x)
                for (int k = 0; k < 4; ++k) {
                    const int base = k == 3 ? 255 - x / 16 : (x * (k + 1) / 8 + y / (k + 2)) % 256;
                    img.pixels[(static_cast<std::size_t>(y) * 2048 + static_cast<std::size_t>(x)) * 4 +
                               static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(std::clamp(base + noise(rng), 0, 255));
                }
        return img;
    }();
    return image;
}

void BM_MipChain(benchmark::State& state, bool srgb) {
    const ImageData& image = texture_2048();
    for (auto _ : state) benchmark::DoNotOptimize(build_mip_chain(image, srgb));
}

// The same chain through one named 8-bit path (mipmaps.hpp's MipPath), whatever the CPU picks.
void BM_MipChainSse2(benchmark::State& state, bool srgb) {
    const ImageData& image = texture_2048();
    for (auto _ : state) benchmark::DoNotOptimize(build_mip_chain(image, srgb, MipPath::sse2));
}

void BM_MipChainAvx2(benchmark::State& state, bool srgb) {
    const ImageData& image = texture_2048();
    if (!mip_path_available(MipPath::avx2)) {
        state.SkipWithError("this CPU has no AVX2");
        return;
    }
    for (auto _ : state) benchmark::DoNotOptimize(build_mip_chain(image, srgb, MipPath::avx2));
}

void BM_MipChainGeneric(benchmark::State& state, bool srgb) {
    const ImageData& image = texture_2048();
    for (auto _ : state) benchmark::DoNotOptimize(build_mip_chain_generic(image, srgb));
}

BENCHMARK_CAPTURE(BM_MipChain, srgb_2048, true)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_MipChain, linear_2048, false)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_MipChainSse2, srgb_2048, true)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_MipChainSse2, linear_2048, false)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_MipChainAvx2, srgb_2048, true)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_MipChainAvx2, linear_2048, false)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_MipChainGeneric, srgb_2048, true)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_MipChainGeneric, linear_2048, false)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace eclat

BENCHMARK_MAIN();
