// glTF load time against its floor: decoding the file's images alone, on all cores. The target
// is load ≤ 1.15 × that floor; "to first frame" adds context-independent GL upload and one
// frame. Samples come from ../shared/gltf-samples (skipped when absent).
#include <benchmark/benchmark.h>

#include <epoxy/gl.h>

#include <future>

#include "assets/gltf_asset.hpp"
#include "assets/image.hpp"
#include "bench_common.hpp"
#include "render/graph/pipeline_parse.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::bench {
namespace {

std::filesystem::path sample(const std::string& relative) {
    return std::filesystem::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples" / relative;
}

const char* const kWaterBottle = "WaterBottle/glTF/WaterBottle.gltf";
const char* const kFlightHelmet = "FlightHelmet/glTF/FlightHelmet.gltf";
const char* const kDamagedHelmet = "DamagedHelmet/glTF-Binary/DamagedHelmet.glb";

bool have(benchmark::State& state, const std::filesystem::path& file) {
    if (std::filesystem::exists(file)) return true;
    state.SkipWithError(("sample missing: " + file.string()).c_str());
    return false;
}

void BM_GltfLoad(benchmark::State& state, const char* relative) {
    auto file = sample(relative);
    if (!have(state, file)) return;
    std::size_t images = 0;
    for (auto _ : state) {
        GltfAsset asset = load_gltf(file);
        images = asset.images.size();
        benchmark::DoNotOptimize(asset);
    }
    state.counters["images"] = double(images);
}

// The floor: the same image files decoded by OpenImageIO, one task per image, all at once.
void BM_GltfImagesOnly(benchmark::State& state, const char* relative) {
    auto file = sample(relative);
    if (!have(state, file)) return;
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(file.parent_path())) {
        std::string ext = e.path().extension().string();
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") paths.push_back(e.path());
    }
    for (auto _ : state) {
        std::vector<std::future<ImageData>> jobs;
        for (const auto& p : paths) jobs.push_back(std::async(std::launch::async, [p] { return load_image(p); }));
        for (auto& j : jobs) benchmark::DoNotOptimize(j.get());
    }
    state.counters["images"] = double(paths.size());
}

void BM_GltfLoadToFirstFrame(benchmark::State& state, const char* relative) {
    auto file = sample(relative);
    if (!have(state, file)) return;
    HeadlessContext& ctx = context();
    ctx.resize(kFrameSize);
    for (auto _ : state) {
        Scene scene = scene_from_gltf(file);
        Renderer renderer(ctx, load_pipeline(scene.pipeline));
        renderer.upload(scene);
        renderer.render(scene, frame_settings(scene));
        glFinish();
    }
}

BENCHMARK_CAPTURE(BM_GltfLoad, WaterBottle, kWaterBottle)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_GltfImagesOnly, WaterBottle, kWaterBottle)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_GltfLoadToFirstFrame, WaterBottle, kWaterBottle)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_GltfLoad, FlightHelmet, kFlightHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_GltfImagesOnly, FlightHelmet, kFlightHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_GltfLoadToFirstFrame, FlightHelmet, kFlightHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK_CAPTURE(BM_GltfLoad, DamagedHelmet, kDamagedHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace
}  // namespace eclat::bench
