// The pass-graph compiler alone (no GL): how long parse + compile + alias planning takes for a
// generated 50-pass graph, and compile alone on a parsed description. The renderer compiles once
// per pipeline file, so this bounds what a snapshot batch pays per distinct pipeline.
#include <string>

#include <benchmark/benchmark.h>

#include "graph/graph_alias.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph_parse.hpp"

namespace {

constexpr int kPasses = 50;

// A chain r0 → r1 → ... → $output of fullscreen passes after one scene pass, where every fifth
// pass also reads the resource from two live steps back (a branch joining the chain) and every
// seventh writes a resource nobody reads (culled). Every third resource is half size, so the
// alias planner sees two shapes.
std::string generated_pipeline() {
    std::string resources = R"("depth": {"format": "depth24"})";
    std::string passes = R"({"name": "scene", "type": "scene", "program": "p", "color": ["r0"], "depth": "depth",)"
                         R"( "clear": {"color": [0, 0, 0, 1], "depth": 1}})";
    for (int i = 0; i < kPasses - 1; ++i) {
        resources += ", \"r" + std::to_string(i) + "\": {\"format\": \"rgba16f\"" + (i % 3 == 2 ? ", \"scale\": 0.5" : "") + "}";
    }
    int previous = 0, before_previous = -1;
    for (int i = 1; i < kPasses - 1; ++i) {
        std::string reads = "\"r" + std::to_string(previous) + "\"";
        if (i % 5 == 0 && before_previous >= 0) reads += ", \"r" + std::to_string(before_previous) + "\"";
        passes += ",\n{\"name\": \"p" + std::to_string(i) + "\", \"type\": \"fullscreen\", \"program\": \"p\", \"read\": [" +
                  reads + "], \"color\": [\"r" + std::to_string(i) + "\"]}";
        if (i % 7 == 0) continue;  // nobody reads r_i: culled
        before_previous = previous;
        previous = i;
    }
    passes += ",\n{\"name\": \"present\", \"type\": \"fullscreen\", \"program\": \"p\", \"read\": [\"r" +
              std::to_string(previous) + "\"], \"color\": [\"$output\"]}";
    return "{\"resources\": {" + resources + "},\n\"programs\": {\"p\": {\"vertex\": \"a.vert\", \"fragment\": \"a.frag\"}},\n" +
           "\"passes\": [\n" + passes + "\n]}\n";
}

void BM_ParseCompileAlias(benchmark::State& state) {
    const std::string text = generated_pipeline();
    for (auto _ : state) {
        eclat::PassGraph desc = eclat::parse_pass_graph(text, "generated.json");
        eclat::CompiledPassGraph graph = eclat::compile(desc);
        eclat::AliasPlan plan = eclat::plan_aliases(desc, graph, {1280, 720});
        benchmark::DoNotOptimize(plan.bytes_aliased);
    }
}
BENCHMARK(BM_ParseCompileAlias)->Unit(benchmark::kMicrosecond);

void BM_Compile(benchmark::State& state) {
    const eclat::PassGraph desc = eclat::parse_pass_graph(generated_pipeline(), "generated.json");
    eclat::CompiledPassGraph graph;
    for (auto _ : state) {
        graph = eclat::compile(desc);
        benchmark::DoNotOptimize(graph.order.data());
    }
    state.counters["live"] = static_cast<double>(graph.order.size());
    state.counters["culled"] = static_cast<double>(graph.culled.size());
}
BENCHMARK(BM_Compile)->Unit(benchmark::kMicrosecond);

void BM_PlanAliases(benchmark::State& state) {
    const eclat::PassGraph desc = eclat::parse_pass_graph(generated_pipeline(), "generated.json");
    const eclat::CompiledPassGraph graph = eclat::compile(desc);
    eclat::AliasPlan plan;
    for (auto _ : state) {
        plan = eclat::plan_aliases(desc, graph, {1280, 720});
        benchmark::DoNotOptimize(plan.slot_count);
    }
    state.counters["transients"] = static_cast<double>(graph.lifetimes.size());
    state.counters["slots"] = plan.slot_count;
}
BENCHMARK(BM_PlanAliases)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
