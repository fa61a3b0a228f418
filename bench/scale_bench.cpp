// Scale (issue 15 item 4): what 10k / 100k / 1M entities cost per frame on the CPU, and the
// generated 100k-rock field (bench/scenes/gen_rocks.py) rendered on llvmpipe.
//
// CPU part (no GL): a field of rocks built straight into a World, 1000 rocks per group entity
// (so every world matrix is a group's times a rock's), four meshes and materials. Each benchmark
// reports ns per entity (CPU time, one thread): transform propagation, cull + draw list, and
// both together, the per-frame work the 50 ns target covers.
//
// GL part: the 100k scene's steady frame with the draw-list stages on and off (draw calls per
// frame as a counter), and its load time and resident memory per entity.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "assets/shapes.hpp"
#include "bench_common.hpp"
#include "core/transform.hpp"
#include "graph/pass_graph_parse.hpp"
#include "render/frame/draw_list.hpp"
#include "render/passes/mesh_draw.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::bench {

namespace {

constexpr int kRocksPerGroup = 1000;

struct Field {
    Scene scene;
    glm::mat4 view{1.0f}, projection{1.0f};
    std::size_t rocks = 0;
    std::vector<Entity> groups;
    std::vector<glm::quat> group_rotations;  // as made
};

// `rocks` rocks in groups of kRocksPerGroup on a square grid 12 m apart, the camera low over one
// edge looking across (about half the field in view, the rest culled).
Field make_field(std::size_t rocks) {
    Field f;
    f.rocks = rocks;
    Scene& s = f.scene;
    for (int k = 0; k < 4; ++k) {
        s.meshes.push_back(make_uv_sphere(8, 6, 0.5f));
        Material m;
        m.base_color = glm::vec4(0.4f + 0.05f * static_cast<float>(k), 0.4f, 0.38f, 1.0f);
        s.materials.push_back(m);
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const std::size_t groups = (rocks + kRocksPerGroup - 1) / kRocksPerGroup;
    const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(groups))));
    const float spacing = 12.0f, half = 5.0f;
    for (std::size_t g = 0, placed = 0; g < groups; ++g) {
        Entity group = s.world.create();
        Transform& gt = s.world.emplace<Transform>(group);
        gt.translation = glm::vec3((static_cast<float>(g % side) - 0.5f * static_cast<float>(side)) * spacing, 0.0f,
                                   (static_cast<float>(g / side) - 0.5f * static_cast<float>(side)) * spacing);
        gt.rotation = glm::angleAxis(6.2831853f * unit(rng), glm::vec3(0, 1, 0));
        f.groups.push_back(group);
        f.group_rotations.push_back(gt.rotation);
        s.world.emplace<WorldTransform>(group);
        for (int r = 0; r < kRocksPerGroup && placed < rocks; ++r, ++placed) {
            Entity rock = s.world.create();
            Transform& t = s.world.emplace<Transform>(rock);
            t.translation = glm::vec3(half * (2 * unit(rng) - 1), 0.0f, half * (2 * unit(rng) - 1));
            t.rotation = glm::angleAxis(6.2831853f * unit(rng), glm::vec3(0, 1, 0));
            t.scale = glm::vec3(0.3f + 0.7f * unit(rng));
            s.world.emplace<WorldTransform>(rock);
            const auto kind = static_cast<std::uint32_t>(rng() % 4);
            s.world.emplace<MeshRenderer>(rock, MeshRenderer{kind, kind});
            set_parent(s.world, rock, group);
        }
    }
    const float extent = static_cast<float>(side) * spacing;
    f.view = glm::lookAt(glm::vec3(0.0f, 0.35f * extent, -0.45f * extent), glm::vec3(0.0f, 0.0f, 0.1f * extent),
                         glm::vec3(0, 1, 0));
    f.projection = glm::perspective(glm::radians(50.0f), 16.0f / 9.0f, 0.5f, 2.0f * extent);
    update_world_transforms(s.world);
    return f;
}

Field& field(std::size_t rocks) {
    static std::map<std::size_t, std::unique_ptr<Field>> fields;
    auto& slot = fields[rocks];
    if (!slot) slot = std::make_unique<Field>(make_field(rocks));
    return *slot;
}

void per_entity(benchmark::State& state, std::size_t n) {
    state.counters["ns_per_entity"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                                                     benchmark::Counter::kInvert);
}

DrawListOptions all_stages(const glm::mat4& projection) {
    DrawListOptions o;
    o.projection = &projection;
    o.instance = o.sort = true;
    return o;
}

void BM_TransformPropagation(benchmark::State& state) {
    Field& f = field(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) update_world_transforms(f.scene.world);
    per_entity(state, f.rocks);
}

void BM_CullAndDrawList(benchmark::State& state) {
    Field& f = field(static_cast<std::size_t>(state.range(0)));
    DrawList list;
    const DrawListOptions options = all_stages(f.projection);
    // One build before timing: the list's vectors grow to the scene once, as in a viewer.
    build_draw_list(f.scene, DrawFilter::all, f.view, f.scene.meshes.size(), options, list);
    for (auto _ : state) {
        build_draw_list(f.scene, DrawFilter::all, f.view, f.scene.meshes.size(), options, list);
        benchmark::DoNotOptimize(list.items.data());
    }
    per_entity(state, f.rocks);
    state.counters["visible"] = static_cast<double>(list.considered - list.culled);
    state.counters["draws"] = static_cast<double>(list.items.size());
}

// The target: transform, frustum cull and draw list, per entity per frame.
void BM_FrameCpu(benchmark::State& state) {
    Field& f = field(static_cast<std::size_t>(state.range(0)));
    DrawList list;
    const DrawListOptions options = all_stages(f.projection);
    build_draw_list(f.scene, DrawFilter::all, f.view, f.scene.meshes.size(), options, list);
    for (auto _ : state) {
        update_world_transforms(f.scene.world);
        build_draw_list(f.scene, DrawFilter::all, f.view, f.scene.meshes.size(), options, list);
        benchmark::DoNotOptimize(list.items.data());
    }
    per_entity(state, f.rocks);
}

// The same with every group entity turned a little each frame, so every rock's world matrix is
// recomputed (an animated field; BM_TransformPropagation is the settled one, which dirty flags
// reduce to a compare per entity).
void turn_groups(Field& f, int frame) {
    for (std::size_t g = 0; g < f.groups.size(); ++g)
        f.scene.world.get<Transform>(f.groups[g]).rotation = f.group_rotations[g] *
                                                             glm::angleAxis(0.01f * static_cast<float>(frame % 600 + 1),
                                                                            glm::vec3(0, 1, 0));
}

// Puts the field back as make_field left it, for the benchmarks that run after.
void settle_groups(Field& f) {
    for (std::size_t g = 0; g < f.groups.size(); ++g) f.scene.world.get<Transform>(f.groups[g]).rotation = f.group_rotations[g];
    update_world_transforms(f.scene.world);
}

void BM_TransformAnimated(benchmark::State& state) {
    Field& f = field(static_cast<std::size_t>(state.range(0)));
    int frame = 0;
    for (auto _ : state) {
        turn_groups(f, ++frame);
        benchmark::DoNotOptimize(update_world_transforms(f.scene.world));
    }
    settle_groups(f);
    per_entity(state, f.rocks);
}

BENCHMARK(BM_TransformPropagation)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TransformAnimated)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CullAndDrawList)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
// BM_FrameCpu with the groups turning: every world matrix recomputed each frame.
void BM_FrameCpuAnimated(benchmark::State& state) {
    Field& f = field(static_cast<std::size_t>(state.range(0)));
    DrawList list;
    const DrawListOptions options = all_stages(f.projection);
    build_draw_list(f.scene, DrawFilter::all, f.view, f.scene.meshes.size(), options, list);
    int frame = 0;
    for (auto _ : state) {
        turn_groups(f, ++frame);
        update_world_transforms(f.scene.world);
        build_draw_list(f.scene, DrawFilter::all, f.view, f.scene.meshes.size(), options, list);
        benchmark::DoNotOptimize(list.items.data());
    }
    settle_groups(f);
    per_entity(state, f.rocks);
}

BENCHMARK(BM_FrameCpu)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrameCpuAnimated)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// ---- The generated scene on llvmpipe ----

std::filesystem::path rocks_scene() {
    static std::filesystem::path path;
    if (path.empty()) {
        const std::filesystem::path dir = std::filesystem::path(ECLAT_BINARY_DIR) / "bench-scenes" / "rocks-100k";
        path = dir / "rocks.json";
        if (!std::filesystem::exists(path)) {
            const std::string command = "python3 " + source_path("bench/scenes/gen_rocks.py").string() + " --out " +
                                        dir.string() + " --groups 100 --per-group 1000";
            if (std::system(command.c_str()) != 0) throw Error("scale_bench: '" + command + "' failed");
        }
    }
    return path;
}

long resident_kib() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return 0;
}

struct RocksGl {
    Scene scene;
    std::unique_ptr<Renderer> renderer;
};

std::unique_ptr<HeadlessContext> g_context;
std::unique_ptr<RocksGl> g_rocks;  // freed by main before the context

RocksGl& rocks_gl() {
    std::unique_ptr<RocksGl>& r = g_rocks;
    if (!r) {
        r = std::make_unique<RocksGl>();
        r->scene = load_scene(rocks_scene());
        r->renderer = std::make_unique<Renderer>(context(), load_pass_graph(r->scene.pipeline));
        r->renderer->upload(r->scene);
        r->renderer->render(r->scene, frame_settings(r->scene));
        glFinish();
    }
    return *r;
}

// Arguments: culling, automatic instancing, state sorting (1 = on).
void BM_RocksFrame(benchmark::State& state) {
    RocksGl& r = rocks_gl();
    FrameSettings settings = frame_settings(r.scene);
    settings.cull = state.range(0) != 0;
    settings.auto_instance = state.range(1) != 0;
    settings.sort_draws = state.range(2) != 0;
    r.renderer->render(r.scene, settings);  // the stream buffer grows at the first frame
    glFinish();
    const std::uint64_t before = mesh_draw_calls();
    for (auto _ : state) {
        r.renderer->render(r.scene, settings);
        glFinish();
    }
    state.counters["draw_calls"] = static_cast<double>(mesh_draw_calls() - before) /
                                   static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}
BENCHMARK(BM_RocksFrame)
    ->ArgNames({"cull", "instance", "sort"})
    ->Args({1, 1, 1})
    ->Args({1, 1, 0})
    ->Args({1, 0, 1})
    ->Args({1, 0, 0})
    ->Args({0, 1, 1})
    ->Args({0, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// One load of the 100k scene (JSON parse, glTF placements, world transforms) and what it keeps
// resident, per entity of its World.
void BM_RocksLoad(benchmark::State& state) {
    const std::filesystem::path path = rocks_scene();
    double kib = 0, entities = 0;
    for (auto _ : state) {
        const long before = resident_kib();
        Scene scene = load_scene(path);
        kib = static_cast<double>(resident_kib() - before);
        entities = static_cast<double>(scene.world.alive());
        state.PauseTiming();
        { Scene gone = std::move(scene); }
        state.ResumeTiming();
    }
    state.counters["entities"] = entities;
    state.counters["s_per_entity"] = benchmark::Counter(entities, benchmark::Counter::kIsIterationInvariantRate |
                                                                      benchmark::Counter::kInvert);
    state.counters["rss_bytes_per_entity"] = kib * 1024.0 / std::max(1.0, entities);
}
BENCHMARK(BM_RocksLoad)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

// ---- 40k `shape` cubes (bench/scenes/gen_cube_grid.py): shared meshes or one each ----

std::filesystem::path cube_grid_scene() {
    static std::filesystem::path path;
    if (path.empty()) {
        const std::filesystem::path dir = std::filesystem::path(ECLAT_BINARY_DIR) / "bench-scenes" / "cubes-40k";
        path = dir / "cubes.json";
        if (!std::filesystem::exists(path)) {
            const std::string command = "python3 " + source_path("bench/scenes/gen_cube_grid.py").string() + " --out " +
                                        dir.string() + " --side 200";
            if (std::system(command.c_str()) != 0) throw Error("scale_bench: '" + command + "' failed");
        }
    }
    return path;
}

SceneLoadOptions sharing(bool share) {
    SceneLoadOptions o;
    o.share_shapes = share;
    return o;
}

// load_scene() of the grid: CPU µs and resident bytes per cube entity, and the meshes it made.
void BM_CubeGridLoad(benchmark::State& state) {
    const std::filesystem::path path = cube_grid_scene();
    double kib = 0, entities = 0, meshes = 0;
    for (auto _ : state) {
        const long before = resident_kib();
        Scene scene = load_scene(path, sharing(state.range(0) != 0));
        kib = static_cast<double>(resident_kib() - before);
        entities = static_cast<double>(scene.world.size<MeshRenderer>());
        meshes = static_cast<double>(scene.meshes.size());
        state.PauseTiming();
        { Scene gone = std::move(scene); }
        state.ResumeTiming();
    }
    state.counters["meshes"] = meshes;
    state.counters["s_per_entity"] = benchmark::Counter(entities, benchmark::Counter::kIsIterationInvariantRate |
                                                                      benchmark::Counter::kInvert);
    state.counters["rss_bytes_per_entity"] = kib * 1024.0 / std::max(1.0, entities);
}
BENCHMARK(BM_CubeGridLoad)->ArgName("share")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

// A steady 1280×720 frame of the grid (cull, instance, sort on): draw calls and main-thread CPU.
// Upload included once before timing; the shared build uploads one cube, the other 40k.
void BM_CubeGridFrame(benchmark::State& state) {
    Scene scene = load_scene(cube_grid_scene(), sharing(state.range(0) != 0));
    Renderer renderer(context(), load_pass_graph(scene.pipeline));
    renderer.upload(scene);
    const FrameSettings settings = frame_settings(scene);
    renderer.render(scene, settings);
    glFinish();
    const std::uint64_t before = mesh_draw_calls();
    for (auto _ : state) {
        renderer.render(scene, settings);
        glFinish();
    }
    state.counters["draw_calls"] = static_cast<double>(mesh_draw_calls() - before) /
                                   static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
    state.counters["ns_per_entity"] = benchmark::Counter(static_cast<double>(scene.world.size<MeshRenderer>()),
                                                         benchmark::Counter::kIsIterationInvariantRate |
                                                             benchmark::Counter::kInvert);
}
BENCHMARK(BM_CubeGridFrame)->ArgName("share")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

HeadlessContext& context() {
    if (!g_context) g_context = create_headless_context({kFrameSize, false});
    return *g_context;
}

void release_gl() {
    g_rocks.reset();
    g_context.reset();
}

}  // namespace eclat::bench

int main(int argc, char** argv) {
    eclat::bench::force_llvmpipe();  // before anything touches EGL
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    eclat::bench::release_gl();  // while GL is still usable
    benchmark::Shutdown();
    return 0;
}
