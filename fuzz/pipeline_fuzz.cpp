// Fuzz harness for the pipeline parser and the pass-graph compiler (eclat_graph, no GL):
// parse_pass_graph(bytes) → compile() → describe(), then plan_aliases() → describe_aliases() at
// 1280x720 where the library has them (graph_alias.hpp). The input is named input.json in a
// per-process scratch folder (under /dev/shm when it exists) that holds files to include, so
// "include" is fuzzed too, the same way on every run: a valid fragment (common.json), one that
// includes itself (cycle.json), one with a syntax error (broken.json), and a copy, taken when
// the process starts, of the shipped fragments in scenes/pipelines/parts/ (parts/*.json), so the
// shipped pipelines (scenes/pipelines/*.json) compile here as they do in the engine.
//
// Expected: a compiled graph or an eclat::Error. A compiled graph must also be consistent (every
// index it holds is in range, lifetimes lie inside the order) since the renderer indexes with it
// unchecked; an inconsistent one aborts with the broken rule. Every other exception escapes and
// crashes (a finding).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/error.hpp"
#include "fuzz_targets.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph_parse.hpp"
#if __has_include("graph/graph_alias.hpp")
#include "graph/graph_alias.hpp"
#define ECLAT_FUZZ_ALIASES 1
#endif

namespace eclat::fuzz {

namespace {

namespace fs = std::filesystem;

const char* const kCommon = R"({
  "resources": {"hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"}, "shadow": {"format": "depth32f", "size": [512, 512]}},
  "programs": {"phong": {"vertex": "phong.vert", "fragment": "phong.frag"}},
  "passes": [
    {"name": "forward", "type": "scene", "program": "phong", "color": ["hdr"], "depth": "depth",
     "clear": {"color": [0, 0, 0, 1], "depth": 1.0}}
  ]
}
)";

class Scratch {
public:
    Scratch() {
        std::error_code ec;
        fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        dir_ = base / ("eclat-fuzz-pipeline-" + std::to_string(::getpid()));
        fs::create_directories(dir_, ec);
        if (ec) {
            std::fprintf(stderr, "eclat fuzz: cannot create %s: %s\n", dir_.c_str(), ec.message().c_str());
            std::exit(1);
        }
        write("common.json", kCommon);
        write("cycle.json", R"({"include": ["cycle.json"]})");
        write("broken.json", R"({"resources": {"hdr": )");
#ifdef ECLAT_FUZZ_PIPELINE_PARTS
        fs::create_directories(dir_ / "parts", ec);
        for (auto it = fs::directory_iterator(ECLAT_FUZZ_PIPELINE_PARTS, ec); !ec && it != fs::directory_iterator();
             it.increment(ec))
            if (it->path().extension() == ".json") fs::copy_file(it->path(), dir_ / "parts" / it->path().filename(), ec);
#endif
        input_ = (dir_ / "input.json").string();
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;

    const std::string& input_name() const { return input_; }

private:
    void write(const char* name, const std::string& text) const {
        std::ofstream out(dir_ / name, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out) {
            std::fprintf(stderr, "eclat fuzz: cannot write %s\n", (dir_ / name).c_str());
            std::exit(1);
        }
    }

    fs::path dir_;
    std::string input_;
};

Scratch& scratch() {
    static Scratch s;
    return s;
}

[[noreturn]] void broken(const std::string& what) {
    std::fprintf(stderr, "eclat fuzz: compile() returned an inconsistent graph: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

void check_graph(const PassGraph& desc, const CompiledPassGraph& g) {
    const std::size_t passes = desc.passes.size();
    if (g.pass_names.size() != passes)
        broken(std::to_string(g.pass_names.size()) + " pass names for " + std::to_string(passes) + " passes");
    std::set<int> seen;
    for (int p : g.order) {
        if (p < 0 || static_cast<std::size_t>(p) >= passes) broken("order holds pass " + std::to_string(p));
        if (!seen.insert(p).second) broken("order holds pass " + std::to_string(p) + " twice");
        if (!desc.passes[static_cast<std::size_t>(p)].enabled) broken("disabled pass " + std::to_string(p) + " is in the order");
    }
    for (const ResourceLifetime& l : g.lifetimes) {
        if (l.resource < 0 || static_cast<std::size_t>(l.resource) >= desc.resources.size())
            broken("lifetime of resource " + std::to_string(l.resource));
        if (l.first < 0 || l.first > l.last || static_cast<std::size_t>(l.last) >= g.order.size())
            broken("lifetime of '" + l.name + "' is " + std::to_string(l.first) + ".." + std::to_string(l.last) +
                   " in an order of " + std::to_string(g.order.size()));
    }
    for (const GraphEdge& e : g.edges) {
        if (!seen.count(e.from) || !seen.count(e.to))
            broken("edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) + " joins a pass that does not run");
    }
    if (g.culled.size() + g.disabled.size() + g.order.size() != passes)
        broken(std::to_string(g.order.size()) + " live + " + std::to_string(g.culled.size()) + " culled + " +
               std::to_string(g.disabled.size()) + " disabled passes for " + std::to_string(passes));
}

#ifdef ECLAT_FUZZ_ALIASES
void check_aliases(const PassGraph& desc, const CompiledPassGraph& g, const AliasPlan& plan) {
    if (plan.slot_of_resource.size() != desc.resources.size())
        broken(std::to_string(plan.slot_of_resource.size()) + " alias slots for " + std::to_string(desc.resources.size()) +
               " resources");
    if (plan.slot_count < 0 || static_cast<std::size_t>(plan.slot_count) != plan.slots.size())
        broken("slot_count " + std::to_string(plan.slot_count) + " for " + std::to_string(plan.slots.size()) + " slots");
    std::size_t members = 0;
    for (std::size_t s = 0; s < plan.slots.size(); ++s) {
        if (plan.slots[s].empty()) broken("alias slot " + std::to_string(s) + " is empty");
        for (int r : plan.slots[s]) {
            if (r < 0 || static_cast<std::size_t>(r) >= desc.resources.size())
                broken("alias slot holds resource " + std::to_string(r));
            if (plan.slot_of_resource[static_cast<std::size_t>(r)] != static_cast<int>(s))
                broken("resource " + std::to_string(r) + " is in slot " + std::to_string(s) + " but maps to another");
            ++members;
        }
    }
    if (members != g.lifetimes.size())
        broken(std::to_string(members) + " aliased resources for " + std::to_string(g.lifetimes.size()) + " live transients");
    if (plan.bytes_aliased > plan.bytes_unaliased)
        broken("aliasing needs more bytes (" + std::to_string(plan.bytes_aliased) + ") than none (" +
               std::to_string(plan.bytes_unaliased) + ")");
}
#endif

}  // namespace

Outcome pipeline_one_input(const std::uint8_t* data, std::size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        PassGraph desc = parse_pass_graph(std::move(text), scratch().input_name());
        CompiledPassGraph graph = compile(desc);
        check_graph(desc, graph);
        (void)graph.describe();
#ifdef ECLAT_FUZZ_ALIASES
        const glm::ivec2 output_size{1280, 720};
        AliasPlan plan = plan_aliases(desc, graph, output_size);
        check_aliases(desc, graph, plan);
        (void)describe_aliases(desc, plan, output_size);
#endif
        return Outcome::loaded;
    } catch (const Error&) {
        return Outcome::refused;  // the expected answer to most inputs
    }
}

}  // namespace eclat::fuzz

#ifdef ECLAT_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    eclat::fuzz::pipeline_one_input(data, size);
    return 0;
}
#endif
