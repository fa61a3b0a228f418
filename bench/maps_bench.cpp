// What each material map costs per frame: all-maps.json at 1280×720 with everything on, in
// vertex and tessellated displacement, and with one map switched off at a time (the same
// switches as --no-ao / --no-normal / --no-height).
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "bench_common.hpp"

namespace eclat::bench {
namespace {

enum class Variant { all_vertex, all_tessellated, no_ao, no_normal, no_height, no_maps };

void BM_AllMaps(benchmark::State& state, Variant v) {
    EngineScene& s = engine_scene("scenes/lab/all-maps.json");
    FrameSettings settings = frame_settings(s.scene);
    settings.displacement = Displacement::vertex;
    switch (v) {
        case Variant::all_vertex: break;
        case Variant::all_tessellated: settings.displacement = Displacement::tessellated; break;
        case Variant::no_ao: settings.maps.occlusion = false; break;
        case Variant::no_normal: settings.maps.normal = false; break;
        case Variant::no_height: settings.maps.height = false; break;
        case Variant::no_maps: settings.maps = {false, false, false}; break;
    }
    s.renderer->render(s.scene, settings);  // builds the variant's program outside the timing
    glFinish();
    for (auto _ : state) {
        s.renderer->render(s.scene, settings);
        glFinish();
    }
}

#define ECLAT_MAPS_BENCH(name, variant)          \
    BENCHMARK_CAPTURE(BM_AllMaps, name, variant) \
        ->Unit(benchmark::kMillisecond)          \
        ->UseRealTime()                          \
        ->MinTime(0.5)                           \
        ->Repetitions(3)                         \
        ->ReportAggregatesOnly(true)
ECLAT_MAPS_BENCH(vertex, Variant::all_vertex);
ECLAT_MAPS_BENCH(tessellated, Variant::all_tessellated);
ECLAT_MAPS_BENCH(no_ao, Variant::no_ao);
ECLAT_MAPS_BENCH(no_normal, Variant::no_normal);
ECLAT_MAPS_BENCH(no_height, Variant::no_height);
ECLAT_MAPS_BENCH(no_maps_but_base, Variant::no_maps);

}  // namespace
}  // namespace eclat::bench
