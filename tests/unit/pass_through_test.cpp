// Disabled passes: post effects become copies of their input, overlays are dropped.
#include <gtest/gtest.h>

#include "graph/graph_compiler.hpp"
#include "graph/pass_switches.hpp"
#include "graph/pass_through.hpp"
#include "graph/pass_graph_parse.hpp"

namespace {

const char* kPipeline = R"({
  "resources": {"hdr": {"format": "rgba16f"}, "ldr": {"format": "rgba8"}, "depth": {"format": "depth24"}},
  "programs": {"p": {"vertex": "a.vert", "fragment": "a.frag"}},
  "passes": [
    {"name": "scene", "type": "scene", "program": "p", "color": ["hdr"], "depth": "depth", "clear": {"color": [0,0,0,1], "depth": 1}},
    {"name": "overlay", "type": "debug", "program": "p", "color": ["hdr"], "depth": "depth", "enabled": false},
    {"name": "tonemap", "type": "fullscreen", "program": "p", "read": ["hdr"], "color": ["ldr"]},
    {"name": "fxaa", "type": "fullscreen", "program": "p", "read": ["ldr"], "color": ["$output"], "enabled": false}
  ]
})";

TEST(PassThrough, DisabledPostEffectBecomesACopyOfItsInput) {
    eclat::PassGraph desc = eclat::parse_pass_graph(kPipeline, "test.json");
    EXPECT_EQ(eclat::apply_pass_throughs(desc), std::vector<std::string>{"fxaa"});
    const eclat::PassDesc& fxaa = desc.passes[3];
    EXPECT_TRUE(fxaa.enabled);
    EXPECT_TRUE(fxaa.pass_through);
    EXPECT_EQ(fxaa.type, "blit");
    EXPECT_TRUE(fxaa.program.empty());
    eclat::CompiledPassGraph graph = eclat::compile(desc);
    EXPECT_EQ(graph.order, (std::vector<int>{0, 2, 3}));  // scene, tonemap, fxaa (as a copy)
    EXPECT_EQ(graph.passed_through, std::vector<std::string>{"fxaa"});
    EXPECT_EQ(graph.disabled, std::vector<std::string>{"overlay"});
    EXPECT_NE(graph.describe().find("copying their input to their output: fxaa"), std::string::npos);
}

TEST(PassThrough, WithoutTheFallbackTheOutputWouldBeUnwritten) {
    eclat::PassGraph desc = eclat::parse_pass_graph(kPipeline, "test.json");
    // compile() alone keeps the rule "disabled = dropped": nothing writes $output then.
    EXPECT_THROW(eclat::compile(desc), eclat::Error);
}

TEST(PassThrough, OverlaysAndInPlacePassesAreNotCopies) {
    eclat::PassGraph desc = eclat::parse_pass_graph(kPipeline, "test.json");
    eclat::apply_pass_throughs(desc);
    EXPECT_FALSE(desc.passes[1].enabled);  // draws on top of hdr: dropped, hdr passes through as it is
    EXPECT_FALSE(desc.passes[1].pass_through);
}

}  // namespace

namespace {

// relativeTo chains are bounded (found by the fuzzer: 2000 chained resources took 7 s).
std::string chain_pipeline(int length) {
    std::string resources = R"("r0": {"format": "rgba8", "scale": 1.0})";
    for (int i = 1; i < length; ++i)
        resources += ",\n\"r" + std::to_string(i) + R"(": {"format": "rgba8", "scale": 1.0, "relativeTo": "r)" +
                     std::to_string(i - 1) + "\"}";
    return R"({"resources": {)" + resources + R"(}, "programs": {"p": {"vertex": "a.vert", "fragment": "a.frag"}},
      "passes": [{"name": "out", "type": "fullscreen", "program": "p", "color": ["$output"]}]})";
}

TEST(RelativeToChains, ThirtyTwoStepsAreFineThirtyThreeAreRefused) {
    EXPECT_NO_THROW(eclat::compile(eclat::parse_pass_graph(chain_pipeline(33), "chain.json")));  // r32 is 32 steps from r0
    try {
        eclat::compile(eclat::parse_pass_graph(chain_pipeline(34), "chain.json"));
        FAIL() << "expected an error";
    } catch (const eclat::Error& e) {
        EXPECT_NE(std::string(e.what()).find("chain.json:34:56: /resources/r33/relativeTo: resource 'r33' is more than 32 "
                                             "relativeTo steps from an absolute or output-sized resource"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace

namespace eclat {
namespace {

TEST(PassSwitches, SetsEnabledAndRefusesUnknownNamesWithASuggestion) {
    PassGraph graph;
    graph.file = "p.json";
    graph.passes.resize(2);
    graph.passes[0].name = "shadow";
    graph.passes[1].name = "fxaa";
    set_passes_enabled(graph, {{"fxaa", false}, {"shadow", true}});
    EXPECT_TRUE(graph.passes[0].enabled);
    EXPECT_FALSE(graph.passes[1].enabled);
    try {
        set_passes_enabled(graph, {{"fxa", true}});
        FAIL() << "an unknown pass name was accepted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "p.json: --pass: the pipeline has no pass 'fxa' (did you mean 'fxaa'?)");
    }
    EXPECT_FALSE(graph.passes[1].enabled);
}

}  // namespace
}  // namespace eclat
