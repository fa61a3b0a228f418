// `eclat check` without the process: what the verb does for scenes/showcase.json (scene load in
// check mode, texture headers only, then the scene's pipeline parsed and compiled), against the
// issue's editor-save-hook target of 20 ms. No GL.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "graph/graph_compiler.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_through.hpp"
#include "scene/scene_loader.hpp"

namespace {

void BM_CheckShowcase(benchmark::State& state) {
    const std::filesystem::path file = std::filesystem::path(ECLAT_SOURCE_DIR) / "scenes" / "showcase.json";
    for (auto _ : state) {
        std::vector<eclat::Error> errors;
        eclat::SceneLoadOptions options;
        options.errors = &errors;
        options.decode_images = false;
        eclat::Scene scene = eclat::load_scene(file, options);
        eclat::PassGraph graph = eclat::load_pass_graph(scene.pipeline);
        eclat::apply_pass_throughs(graph);
        benchmark::DoNotOptimize(eclat::compile(graph));
        if (!errors.empty()) state.SkipWithError(errors.front().what());
    }
}
BENCHMARK(BM_CheckShowcase)->Unit(benchmark::kMillisecond);

// The same load decoding the textures, as a render does: what reading headers saves.
void BM_LoadShowcaseDecoding(benchmark::State& state) {
    const std::filesystem::path file = std::filesystem::path(ECLAT_SOURCE_DIR) / "scenes" / "showcase.json";
    for (auto _ : state) benchmark::DoNotOptimize(eclat::load_scene(file));
}
BENCHMARK(BM_LoadShowcaseDecoding)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
