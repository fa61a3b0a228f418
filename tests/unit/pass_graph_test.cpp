// The render pass graph: pipeline JSON parsing and the graph compiler, on JSON strings alone.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "graph/formats.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/graph_order.hpp"
#include "graph/graph_phases.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/view_mode.hpp"

namespace eclat {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A pipeline whose lines are fixed, so tests can name line:col: line 2 holds the resources,
// line 3 the programs, and the passes start on line 5, one per line, each indented 4 spaces
// (so a pass's text at offset k is at column 5 + k).
std::string pipeline(const std::vector<std::string>& passes,
                     const std::string& resources = R"("hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"})",
                     const std::string& tail = "") {
    std::string text = "{\n  \"resources\": {" + resources + "},\n";
    text += "  \"programs\": {\"p\": {\"vertex\": \"a.vert\", \"fragment\": \"a.frag\"}},\n";
    text += "  \"passes\": [\n";
    for (std::size_t k = 0; k < passes.size(); ++k) text += "    " + passes[k] + (k + 1 < passes.size() ? ",\n" : "\n");
    text += "  ]" + tail + "\n}\n";
    return text;
}

CompiledPassGraph compile_text(const std::string& text) { return compile(parse_pass_graph(text, "test.json")); }

// The full message of the Error that parsing or compiling `text` throws.
std::string error_of(const std::string& text) {
    try {
        compile_text(text);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an error for:\n" << text;
    return "";
}

std::vector<std::string> names_in_order(const CompiledPassGraph& graph) {
    std::vector<std::string> names;
    for (int pass : graph.order) names.push_back(graph.pass_names[pass]);
    return names;
}

const char* const kForwardPass = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "depth": "depth"})";
const char* const kTonemapPass =
    R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": ["hdr"], "color": ["$output"]})";

// --- parsing ---------------------------------------------------------------------------------

TEST(PassGraphParse, ReadsEveryField) {
    PassGraph desc = parse_pass_graph(R"({
  "resources": {
    "hdr":    {"format": "rgba16f", "scale": 0.5},
    "shadow": {"format": "depth32f", "size": [2048, 1024], "mips": 2, "layers": 4}
  },
  "programs": {
    "phong": {"vertex": "phong.vert", "fragment": "phong.frag", "geometry": "g.geom",
              "defines": {"USE_X": 1, "SCALE": 0.5, "FAST": true, "SLOW": false, "MODE": "hi"}}
  },
  "passes": [
    {"name": "shadow", "type": "scene", "program": "phong", "view": "light:3", "depth": "shadow",
     "clear": {"depth": 1.0}, "state": {"cull": "front"}},
    {"name": "forward", "type": "scene", "program": "phong", "read": ["shadow"], "color": ["hdr", "$output"],
     "clear": {"color": [0.1, 0.2, 0.3, 1]}, "state": {"depthTest": false, "depthWrite": false, "blend": "alpha"},
     "enabled": false}
  ],
  "linearOutput": "hdr"
})",
                                      "full.json");
    ASSERT_EQ(desc.resources.size(), 2u);
    const ResourceDesc& hdr = *desc.find_resource("hdr");
    EXPECT_EQ(hdr.format, Format::rgba16f);
    EXPECT_FLOAT_EQ(hdr.scale, 0.5f);
    EXPECT_FALSE(hdr.is_absolute());
    const ResourceDesc& shadow = *desc.find_resource("shadow");
    EXPECT_EQ(shadow.format, Format::depth32f);
    EXPECT_EQ(shadow.size, glm::ivec2(2048, 1024));
    EXPECT_EQ(shadow.mips, 2);
    EXPECT_EQ(shadow.layers, 4);
    EXPECT_EQ(shadow.where.line, 4);

    const ProgramDesc& phong = *desc.find_program("phong");
    EXPECT_EQ(phong.geometry, "g.geom");
    EXPECT_TRUE(phong.tess_control.empty());
    EXPECT_EQ(phong.defines.at("USE_X"), "1");
    EXPECT_EQ(phong.defines.at("SCALE"), "0.5");
    EXPECT_EQ(phong.defines.at("FAST"), "1");
    EXPECT_EQ(phong.defines.at("SLOW"), "0");
    EXPECT_EQ(phong.defines.at("MODE"), "hi");

    ASSERT_EQ(desc.passes.size(), 2u);
    const PassDesc& shadow_pass = desc.passes[0];
    EXPECT_EQ(shadow_pass.view.kind, ViewRef::Kind::light);
    EXPECT_EQ(shadow_pass.view.light, 3);
    EXPECT_EQ(shadow_pass.depth, "shadow");
    EXPECT_FALSE(shadow_pass.clear_color.has_value());
    EXPECT_EQ(shadow_pass.clear_depth, 1.0f);
    EXPECT_EQ(shadow_pass.state.cull, Cull::front);
    EXPECT_TRUE(shadow_pass.state.depth_test);  // scene default
    EXPECT_TRUE(shadow_pass.enabled);

    const PassDesc& forward = desc.passes[1];
    EXPECT_EQ(forward.view.kind, ViewRef::Kind::camera);
    EXPECT_THAT(forward.read, ElementsAre("shadow"));
    EXPECT_THAT(forward.color, ElementsAre("hdr", "$output"));
    EXPECT_EQ(forward.clear_color, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
    EXPECT_FALSE(forward.state.depth_test);
    EXPECT_EQ(forward.state.blend, Blend::alpha);
    EXPECT_FALSE(forward.enabled);
    EXPECT_EQ(forward.where.color[1].line, 13);
    EXPECT_EQ(desc.linear_output, "hdr");
}

TEST(PassGraphParse, StateDefaultsComeFromThePassType) {
    PassGraph desc = parse_pass_graph(pipeline({kForwardPass, kTonemapPass}), "test.json");
    EXPECT_TRUE(desc.passes[0].state.depth_test);
    EXPECT_EQ(desc.passes[0].state.cull, Cull::back);
    EXPECT_FALSE(desc.passes[1].state.depth_test);
    EXPECT_FALSE(desc.passes[1].state.depth_write);
    EXPECT_EQ(desc.passes[1].state.cull, Cull::none);
}

TEST(PassGraphParse, FormatTableKnowsDepthAndSizes) {
    EXPECT_EQ(format_names().size(), 11u);  // r32ui: the editor's entity IDs
    for (const auto& name : format_names()) EXPECT_EQ(format_name(*parse_format(name)), name);
    EXPECT_EQ(parse_format("depth24-stencil8"), Format::depth24_stencil8);
    EXPECT_TRUE(is_depth(Format::depth24_stencil8));
    EXPECT_TRUE(has_stencil(Format::depth24_stencil8));
    EXPECT_FALSE(is_depth(Format::srgba8));
    EXPECT_EQ(bytes_per_pixel(Format::rgba32f), 16);
    EXPECT_EQ(bytes_per_pixel(Format::r16f), 2);
    EXPECT_FALSE(parse_format("rgb8").has_value());
}

// --- compiling -------------------------------------------------------------------------------

TEST(PassGraphCompile, ForwardPipelineRunsInDependencyOrder) {
    CompiledPassGraph graph = compile_text(pipeline({kForwardPass, kTonemapPass}));
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "tonemap"));
    EXPECT_THAT(graph.order, ElementsAre(0, 1));
    EXPECT_TRUE(graph.culled.empty());
    ASSERT_EQ(graph.edges.size(), 1u);
    EXPECT_EQ(graph.edges[0].from, 0);
    EXPECT_EQ(graph.edges[0].to, 1);
    EXPECT_EQ(graph.edges[0].resource, "hdr");
}

TEST(PassGraphCompile, IndependentPassesKeepDeclarationOrder) {
    const char* resources = R"("a": {"format": "depth32f", "size": [512, 512]}, "b": {"format": "depth32f", "size": [512, 512]})";
    std::string shadow_a = R"({"name": "shadowA", "type": "scene", "program": "p", "depth": "a"})";
    std::string shadow_b = R"({"name": "shadowB", "type": "scene", "program": "p", "depth": "b"})";
    std::string compose =
        R"({"name": "compose", "type": "fullscreen", "program": "p", "read": ["b", "a"], "color": ["$output"]})";
    EXPECT_THAT(names_in_order(compile_text(pipeline({shadow_a, shadow_b, compose}, resources))),
                ElementsAre("shadowA", "shadowB", "compose"));
    EXPECT_THAT(names_in_order(compile_text(pipeline({shadow_b, shadow_a, compose}, resources))),
                ElementsAre("shadowB", "shadowA", "compose"));
}

TEST(PassGraphCompile, CullsPassWhoseOutputNobodyUses) {
    std::string debug = R"({"name": "debug", "type": "fullscreen", "program": "p", "read": ["hdr"], "color": ["ao"]})";
    std::string feeds_debug = R"({"name": "ssao", "type": "scene", "program": "p", "color": ["extra"]})";
    CompiledPassGraph graph = compile_text(
        pipeline({kForwardPass, feeds_debug, debug, kTonemapPass},
                 R"("hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"}, "ao": {"format": "r8"},
                    "extra": {"format": "r8"})"));
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "tonemap"));
    EXPECT_THAT(graph.culled, ElementsAre("ssao", "debug"));
    EXPECT_THAT(graph.describe(), HasSubstr("culled (no output uses them): ssao, debug"));
}

TEST(PassGraphCompile, CullingFollowsChainsBackwards) {
    // blur reads ssao, nothing reads blur: both go, though ssao has a reader.
    std::string ssao = R"({"name": "ssao", "type": "fullscreen", "program": "p", "read": ["depth"], "color": ["ao"]})";
    std::string blur = R"({"name": "blur", "type": "fullscreen", "program": "p", "read": ["ao"], "color": ["ao2"]})";
    CompiledPassGraph graph = compile_text(pipeline(
        {kForwardPass, ssao, blur, kTonemapPass},
        R"("hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"}, "ao": {"format": "r8"}, "ao2": {"format": "r8"})"));
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "tonemap"));
    EXPECT_THAT(graph.culled, ElementsAre("ssao", "blur"));
}

TEST(PassGraphCompile, LifetimesSpanFirstToLastUse) {
    std::string ssao = R"({"name": "ssao", "type": "fullscreen", "program": "p", "read": ["depth"], "color": ["ao"]})";
    std::string light = R"({"name": "light", "type": "fullscreen", "program": "p", "read": ["ao"], "color": ["lit"]})";
    std::string tonemap =
        R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": ["hdr", "lit"], "color": ["$output"]})";
    PassGraph desc = parse_pass_graph(
        pipeline(
            {kForwardPass, ssao, light, tonemap},
            R"("hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"}, "ao": {"format": "r8"}, "lit": {"format": "rgba16f"})"),
        "test.json");
    CompiledPassGraph graph = compile(desc);
    ASSERT_THAT(names_in_order(graph), ElementsAre("forward", "ssao", "light", "tonemap"));
    ASSERT_EQ(graph.lifetimes.size(), 4u);
    auto span = [&](const std::string& name) {
        for (const auto& l : graph.lifetimes)
            if (l.name == name) return std::pair(l.first, l.last);
        ADD_FAILURE() << "no lifetime for " << name;
        return std::pair(-1, -1);
    };
    EXPECT_EQ(span("depth"), std::pair(0, 1));
    EXPECT_EQ(span("hdr"), std::pair(0, 3));
    EXPECT_EQ(span("ao"), std::pair(1, 2));
    EXPECT_EQ(span("lit"), std::pair(2, 3));
    // Sorted by first use; the index refers back to the description.
    EXPECT_EQ(graph.lifetimes[0].first, 0);
    EXPECT_EQ(graph.lifetimes[3].name, "lit");
    for (const auto& l : graph.lifetimes) EXPECT_EQ(desc.resources[l.resource].name, l.name);
}

TEST(PassGraphCompile, LinearOutputIsKeptAndLivesToTheEnd) {
    // Nothing reads "hdr" but it is the linearOutput: its writer stays, and it lives to the end.
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "depth": "depth"})";
    std::string overlay = R"({"name": "overlay", "type": "fullscreen", "program": "p", "color": ["$output"]})";
    CompiledPassGraph graph = compile_text(pipeline({forward, overlay},
                                                    R"("hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"})",
                                                    ",\n  \"linearOutput\": \"hdr\""));
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "overlay"));
    ASSERT_EQ(graph.lifetimes.size(), 2u);
    EXPECT_EQ(graph.lifetimes[1].name, "hdr");
    EXPECT_EQ(graph.lifetimes[1].first, 0);
    EXPECT_EQ(graph.lifetimes[1].last, 1);
}

TEST(PassGraphCompile, ClearingWriteMakesEarlierVersionDead) {
    // "second" clears hdr, so nothing sees what "first" drew: first is culled.
    std::string first = R"({"name": "first", "type": "scene", "program": "p", "color": ["hdr"]})";
    std::string second =
        R"({"name": "second", "type": "scene", "program": "p", "color": ["hdr"], "clear": {"color": [0, 0, 0, 1]}})";
    CompiledPassGraph graph = compile_text(pipeline({first, second, kTonemapPass}));
    EXPECT_THAT(names_in_order(graph), ElementsAre("second", "tonemap"));
    EXPECT_THAT(graph.culled, ElementsAre("first"));
}

TEST(PassGraphCompile, DrawingOnTopUsesTheEarlierVersion) {
    // "decals" does not clear, so it draws over what "forward" wrote and needs it.
    std::string decals = R"({"name": "decals", "type": "scene", "program": "p", "color": ["hdr"]})";
    CompiledPassGraph graph = compile_text(pipeline({kForwardPass, decals, kTonemapPass}));
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "decals", "tonemap"));
    ASSERT_EQ(graph.edges.size(), 2u);
    EXPECT_EQ(graph.edges[0].from, 0);  // decals <- forward
    EXPECT_EQ(graph.edges[0].to, 1);
    EXPECT_EQ(graph.edges[1].from, 1);  // tonemap <- decals (the latest version)
    EXPECT_EQ(graph.edges[1].to, 2);
}

TEST(PassGraphCompile, DisabledPassIsDroppedAndReadersSeeTheEarlierVersion) {
    std::string bloom = R"({"name": "bloom", "type": "scene", "program": "p", "color": ["hdr"], "enabled": false})";
    CompiledPassGraph graph = compile_text(pipeline({kForwardPass, bloom, kTonemapPass}));
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "tonemap"));
    EXPECT_THAT(graph.disabled, ElementsAre("bloom"));
    EXPECT_TRUE(graph.culled.empty());
    EXPECT_EQ(graph.edges[0].from, 0);
}

TEST(PassGraphCompile, ImportedResourceMayBeReadFirstAndIsNotTransient) {
    std::string taa = R"({"name": "taa", "type": "fullscreen", "program": "p", "read": ["history"], "color": ["$output"]})";
    CompiledPassGraph graph = compile_text(pipeline({taa}, R"("history": {"format": "rgba16f", "imported": true})"));
    EXPECT_THAT(names_in_order(graph), ElementsAre("taa"));
    EXPECT_TRUE(graph.lifetimes.empty());
}

TEST(PassGraphCompile, DescribePrintsOrderInputsAndLifetimes) {
    std::string text = compile_text(pipeline({kForwardPass, kTonemapPass})).describe();
    EXPECT_THAT(text, HasSubstr("order (2 passes):\n  0. forward\n  1. tonemap  <- hdr from forward\n"));
    EXPECT_THAT(text, HasSubstr("transient lifetimes (steps):\n  depth  0..0\n  hdr    0..1\n"));
}

// --- errors: each names file:line:col, the JSON pointer and what is wrong --------------------

TEST(PassGraphError, UnknownResourceSuggestsTheNearestName) {
    std::string tonemap = R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": ["hdrr"], "color": ["$output"]})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, tonemap})),
                HasSubstr("test.json:6:72: /passes/1/read/0: pass 'tonemap' reads unknown resource 'hdrr' "
                          "(did you mean 'hdr'?)"));
}

TEST(PassGraphError, UnknownProgram) {
    std::string tonemap =
        R"({"name": "tonemap", "type": "fullscreen", "program": "tonemapp", "read": ["hdr"], "color": ["$output"]})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, tonemap})),
                HasSubstr("test.json:6:58: /passes/1/program: pass 'tonemap' uses unknown program 'tonemapp'"));
}

TEST(PassGraphError, UnknownKeySuggestsTheNearestKey) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "colour": ["hdr"], "depth": "depth"})";
    EXPECT_THAT(error_of(pipeline({forward, kTonemapPass})),
                HasSubstr("test.json:5:68: /passes/0/colour: unknown key 'colour' (did you mean 'color'?)"));
}

TEST(PassGraphError, UnknownKeyInResource) {
    EXPECT_THAT(error_of(pipeline({kForwardPass, kTonemapPass},
                                  R"("hdr": {"format": "rgba16f", "scal": 2}, "depth": {"format": "depth24"})")),
                HasSubstr("test.json:2:54: /resources/hdr/scal: unknown key 'scal' (did you mean 'scale'?)"));
}

TEST(PassGraphError, WrongTypeNamesExpectedAndFound) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": "hdr", "depth": "depth"})";
    EXPECT_THAT(error_of(pipeline({forward, kTonemapPass})),
                HasSubstr("test.json:5:67: /passes/0/color: expected an array of names, found string"));
    std::string enabled = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "enabled": 1})";
    EXPECT_THAT(error_of(pipeline({enabled, kTonemapPass})),
                HasSubstr("test.json:5:87: /passes/0/enabled: expected true or false, found number"));
}

TEST(PassGraphError, ReadBeforeWrite) {
    // tonemap is declared first: a read sees only writes declared before it.
    EXPECT_THAT(error_of(pipeline({kTonemapPass, kForwardPass})),
                HasSubstr("test.json:5:72: /passes/0/read/0: read before write: pass 'tonemap' reads 'hdr' before "
                          "any enabled pass writes it ('forward' writes it later"));
}

TEST(PassGraphError, ReadOfResourceOnlyADisabledPassWrites) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "enabled": false})";
    EXPECT_THAT(error_of(pipeline({forward, kTonemapPass})),
                HasSubstr("test.json:6:72: /passes/1/read/0: read before write: pass 'tonemap' reads 'hdr' before any "
                          "enabled pass writes it ('forward' writes it but is disabled)"));
}

TEST(PassGraphError, DepthFormatBoundAsColor) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["depth"]})";
    EXPECT_THAT(error_of(pipeline({forward, kTonemapPass})),
                HasSubstr("test.json:5:68: /passes/0/color/0: format mismatch: pass 'forward' binds 'depth' (depth24) "
                          "as color[0], but color slots of a 'scene' pass take color formats"));
}

TEST(PassGraphError, ColorFormatBoundAsDepth) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "depth": "hdr2"})";
    EXPECT_THAT(error_of(pipeline({forward, kTonemapPass}, R"("hdr": {"format": "rgba16f"}, "hdr2": {"format": "rgba16f"})")),
                HasSubstr("test.json:5:85: /passes/0/depth: format mismatch: pass 'forward' binds 'hdr2' (rgba16f) as "
                          "depth, but the depth slot of a 'scene' pass takes depth formats"));
}

TEST(PassGraphError, MissingOutputWriter) {
    std::string tonemap = R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": ["hdr"], "color": ["hdr2"]})";
    EXPECT_THAT(error_of(
                    pipeline({kForwardPass, tonemap},
                             R"("hdr": {"format": "rgba16f"}, "hdr2": {"format": "rgba8"}, "depth": {"format": "depth24"})")),
                HasSubstr("test.json:4:13: /passes: no enabled pass writes '$output', the final image"));
}

TEST(PassGraphError, UnknownPassType) {
    std::string forward = R"({"name": "forward", "type": "scen", "program": "p", "color": ["hdr"], "depth": "depth"})";
    EXPECT_THAT(error_of(pipeline({forward, kTonemapPass})),
                HasSubstr("test.json:5:33: /passes/0/type: unknown pass type 'scen' (did you mean 'scene'?); "
                          "expected one of: scene, fullscreen, blit, debug"));
}

TEST(PassGraphError, UnknownPassTypeInACodeBuiltDescription) {
    // Code can build descriptions the parser never saw; the compiler checks the type again.
    PassGraph desc = parse_pass_graph(pipeline({kForwardPass, kTonemapPass}), "test.json");
    desc.passes[1].type = "fulscreen";
    try {
        compile(desc);
        ADD_FAILURE() << "expected an unknown type error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("test.json:6:33: /passes/1/type: pass 'tonemap' has unknown type 'fulscreen' "
                                        "(did you mean 'fullscreen'?)"));
    }
}

TEST(PassGraphError, DependencyCyclePrintsTheCycle) {
    // Pipeline files cannot make a cycle today (a read sees only earlier writes, so every hazard
    // points forwards); the phase that orders passes still refuses one, naming its path.
    PassGraph desc = parse_pass_graph(pipeline({kForwardPass, kTonemapPass}), "test.json");
    graph_detail::VersionedGraph graph;
    graph.hazards = {{0, 1}, {1, 0}};
    try {
        graph_detail::execution_order(desc, graph, {true, true});
        ADD_FAILURE() << "expected a dependency cycle";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("test.json:5:5: /passes/0: dependency cycle: 'forward' -> 'tonemap' -> 'forward'"));
    }
}

TEST(PassGraphError, UnorderedWritersOfOneVersion) {
    // Two slots of one pass writing one resource would write one version with no order between
    // them; writes in different passes are ordered by declaration instead (next test).
    std::string mrt = R"({"name": "gbuffer", "type": "scene", "program": "p", "color": ["hdr", "hdr"]})";
    EXPECT_THAT(error_of(pipeline({mrt, kTonemapPass})),
                HasSubstr("test.json:5:75: /passes/0/color/1: unordered writers: pass 'gbuffer' writes 'hdr' through "
                          "color[0] and color[1], two writes of one version with no order between them"));
}

TEST(PassGraphCompile, WritersInTwoPassesAreOrderedByDeclaration) {
    // Neither pass reads the other, but each write makes a new version: "second" draws on top of
    // "first" (no clear), so it runs after it and tonemap sees second's version.
    std::string first = R"({"name": "first", "type": "scene", "program": "p", "color": ["hdr"]})";
    std::string second = R"({"name": "second", "type": "scene", "program": "p", "color": ["hdr"]})";
    CompiledPassGraph graph = compile_text(pipeline({first, second, kTonemapPass}));
    EXPECT_THAT(names_in_order(graph), ElementsAre("first", "second", "tonemap"));
    ASSERT_EQ(graph.edges.size(), 2u);
    EXPECT_EQ(graph.edges[1].from, 1);
    EXPECT_EQ(graph.edges[1].to, 2);
}

TEST(PassGraphError, DuplicatePassName) {
    std::string again = R"({"name": "forward", "type": "fullscreen", "program": "p", "color": ["$output"]})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, again})),
                HasSubstr("test.json:6:14: /passes/1/name: duplicate pass name 'forward' (first declared at "
                          "test.json:5:14)"));
}

TEST(PassGraphError, ScaleAndSizeBothGiven) {
    EXPECT_THAT(error_of(
                    pipeline({kForwardPass, kTonemapPass},
                             R"("hdr": {"format": "rgba16f", "scale": 1.0, "size": [64, 64]}, "depth": {"format": "depth24"})")),
                HasSubstr("test.json:2:68: /resources/hdr/size: give either 'scale' (relative to the output) or "
                          "'size' (pixels), not both"));
}

TEST(PassGraphError, ScaleOutOfRange) {
    EXPECT_THAT(error_of(pipeline({kForwardPass, kTonemapPass},
                                  R"("hdr": {"format": "rgba16f", "scale": 0}, "depth": {"format": "depth24"})")),
                HasSubstr("test.json:2:55: /resources/hdr/scale: scale must be greater than 0"));
}

TEST(PassGraphError, UnknownFormat) {
    EXPECT_THAT(error_of(
                    pipeline({kForwardPass, kTonemapPass}, R"("hdr": {"format": "rgba16"}, "depth": {"format": "depth24"})")),
                HasSubstr("test.json:2:35: /resources/hdr/format: unknown format 'rgba16' (did you mean 'rgba16f'?); expected "
                          "one of: rgba8, srgba8,"));
}

TEST(PassGraphError, OutputCannotBeDeclaredOrRead) {
    EXPECT_THAT(error_of(pipeline({kForwardPass, kTonemapPass}, R"("$output": {"format": "rgba8"})")),
                HasSubstr("test.json:2:28: /resources/$output: '$output' is the final image"));
    std::string reads_output = R"({"name": "post", "type": "fullscreen", "program": "p", "read": ["$output"], "color": ["hdr"]})";
    EXPECT_THAT(error_of(pipeline({kTonemapPass, reads_output})),
                HasSubstr("test.json:6:69: /passes/1/read/0: pass 'post' reads '$output', the final image"));
}

TEST(PassGraphError, ReadingWhileWritingIsRefused) {
    std::string feedback = R"({"name": "blur", "type": "fullscreen", "program": "p", "read": ["hdr"], "color": ["hdr"]})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, feedback, kTonemapPass})),
                HasSubstr("test.json:6:69: /passes/1/read/0: pass 'blur' reads 'hdr' while writing it (color[0])"));
}

TEST(PassGraphError, FullscreenPassHasNoDepthSlot) {
    std::string tonemap = R"({"name": "tonemap", "type": "fullscreen", "program": "p", "color": ["$output"], "depth": "depth"})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, tonemap})),
                HasSubstr("test.json:6:94: /passes/1/depth: a 'fullscreen' pass has no depth slot"));
}

TEST(PassGraphError, AttachmentsMustBeTheSameSize) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["$output"], "depth": "shadow"})";
    EXPECT_THAT(error_of(pipeline({forward}, R"("shadow": {"format": "depth32f", "size": [2048, 2048]})")),
                HasSubstr("test.json:5:89: /passes/0/depth: pass 'forward' attaches 'shadow' (2048x2048) with "
                          "'$output' (scale 1.0); attachments of a pass must be the same size"));
}

TEST(PassGraphError, ScenePassNeedsAProgram) {
    std::string forward = R"({"name": "forward", "type": "scene", "color": ["$output"]})";
    EXPECT_THAT(error_of(pipeline({forward})),
                HasSubstr("test.json:5:5: /passes/0: pass 'forward' (type 'scene') needs a 'program'"));
}

TEST(PassGraphError, TooManyColorAttachments) {
    std::string forward =
        R"({"name": "f", "type": "scene", "program": "p", "color": ["a", "a", "a", "a", "a", "a", "a", "a", "a"]})";
    EXPECT_THAT(error_of(pipeline({forward})),
                HasSubstr("test.json:5:61: /passes/0/color: at most 8 color attachments, found 9"));
}

TEST(PassGraphError, FirstErrorInAnEarlierPhaseWins) {
    // The unknown program (names phase) is reported, not the later pass's format mismatch.
    std::string bad_format = R"({"name": "forward", "type": "scene", "program": "p", "color": ["depth"]})";
    std::string bad_program =
        R"({"name": "tonemap", "type": "fullscreen", "program": "q", "read": ["hdr"], "color": ["$output"]})";
    EXPECT_THAT(error_of(pipeline({bad_format, bad_program})), HasSubstr("unknown program 'q'"));
}

// --- errors the renderer used to find: views, $output, light-view passes ------------------------

TEST(PassGraphError, UnknownViewInAPassSuggestsTheNearestName) {
    std::string lines = R"({"name": "lines", "type": "debug", "program": "p", "views": ["lit", "tbnn"], "color": ["hdr"]})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, lines, kTonemapPass})),
                HasSubstr("test.json:6:73: /passes/1/views/1: pass 'lines': unknown view 'tbnn' (did you mean 'tbn'?)"));
}

TEST(PassGraphError, UnknownViewInADisabledPassIsRefusedToo) {
    // Switching the pass on must not reveal the typo.
    std::string lines =
        R"({"name": "lines", "type": "debug", "program": "p", "views": ["normals"], "color": ["hdr"], "enabled": false})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, lines, kTonemapPass})),
                HasSubstr("test.json:6:66: /passes/1/views/0: pass 'lines': unknown view 'normals' (did you mean 'normal'?)"));
}

TEST(PassGraphError, UnknownViewOfTheGraphSuggestsTheNearestName) {
    EXPECT_THAT(error_of(pipeline({kForwardPass, kTonemapPass}, R"("hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"})",
                                  ",\n  \"views\": [\"lit\", \"base-colour\"]")),
                HasSubstr("test.json:8:20: /views/1: unknown view 'base-colour' (did you mean 'base-color'?)"));
}

TEST(PassGraphCompile, EveryViewNameIsAccepted) {
    std::string lines = R"({"name": "lines", "type": "debug", "program": "p", "views": [)";
    for (const auto& name : view_mode_names()) lines += (lines.back() == '[' ? "\"" : ", \"") + name + "\"";
    lines += R"(], "color": ["hdr"]})";
    EXPECT_NO_THROW(compile_text(pipeline({kForwardPass, lines, kTonemapPass},
                                          R"("hdr": {"format": "rgba16f"}, "depth": {"format": "depth24"})",
                                          ",\n  \"views\": [\"lit\", \"tbn\"]")));
}

TEST(PassGraphError, OutputHasNoDepthBuffer) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["$output"], "depth": "depth"})";
    EXPECT_THAT(error_of(pipeline({forward})),
                HasSubstr("test.json:5:89: /passes/0/depth: pass 'forward' writes $output, which has no depth buffer; "
                          "draw into a resource and copy it to $output in a fullscreen pass"));
}

TEST(PassGraphError, OutputMustBeThePassOnlyAttachment) {
    // $output is the default framebuffer: no framebuffer object can hold it beside a texture.
    std::string after = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr", "$output"]})";
    EXPECT_THAT(error_of(pipeline({after})),
                HasSubstr("test.json:5:75: /passes/0/color/1: pass 'forward' writes $output together with 'hdr'; "
                          "$output is the final image, not a texture, so it must be a pass's only attachment: draw "
                          "into resources and copy one to $output in a fullscreen pass"));
    std::string before = R"({"name": "forward", "type": "scene", "program": "p", "color": ["$output", "hdr"]})";
    EXPECT_THAT(error_of(pipeline({before})),
                HasSubstr("test.json:5:68: /passes/0/color/0: pass 'forward' writes $output together with 'hdr';"));
}

TEST(PassGraphError, LightViewPassNeedsADepthAttachment) {
    std::string shadow = R"({"name": "shadow", "type": "scene", "program": "p", "view": "light:0", "color": ["hdr"]})";
    EXPECT_THAT(error_of(pipeline({shadow, kTonemapPass})),
                HasSubstr("test.json:5:5: /passes/0: pass 'shadow' renders from a light (a shadow map) but has no "
                          "\"depth\" attachment to render into"));
    std::string disabled =
        R"({"name": "shadow", "type": "scene", "program": "p", "view": "light:0", "color": ["hdr"], "enabled": false})";
    EXPECT_THAT(error_of(pipeline({kForwardPass, disabled, kTonemapPass})),
                HasSubstr("test.json:6:5: /passes/1: pass 'shadow' renders from a light"));
}

// "lights" is every shadow-casting light (ViewRef::light = -1); a view that is neither is refused
// with the three forms it may take.
TEST(PassGraphError, LightsViewIsEveryShadowCaster) {
    std::string all = R"({"name": "shadow", "type": "scene", "program": "p", "view": "lights", "depth": "d"})";
    PassGraph desc = parse_pass_graph(pipeline({all, kTonemapPass}), "test.json");
    EXPECT_EQ(desc.passes[0].view.kind, ViewRef::Kind::light);
    EXPECT_EQ(desc.passes[0].view.light, -1);
    std::string bad = R"({"name": "shadow", "type": "scene", "program": "p", "view": "light", "depth": "hdr"})";
    EXPECT_THAT(error_of(pipeline({bad, kTonemapPass})),
                HasSubstr("expected \"camera\", \"lights\" or \"light:N\" (N = a light's index), found \"light\""));
}

const char* const kShadowResources =
    R"("s0": {"format": "depth32f", "size": [256, 256]}, "s1": {"format": "depth32f", "size": [256, 256]})";

std::string shadow_pass(const std::string& name, int light, const std::string& depth, const std::string& extra = "") {
    return R"({"name": ")" + name + R"(", "type": "scene", "program": "p", "view": "light:)" + std::to_string(light) +
           R"(", "depth": ")" + depth + "\"" + extra + "}";
}

TEST(PassGraphError, OneLightViewPassRunsAtATime) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "read": ["s0", "s1"], "color": ["$output"]})";
    EXPECT_THAT(error_of(pipeline({shadow_pass("sun", 0, "s0"), shadow_pass("spot", 1, "s1"), forward}, kShadowResources)),
                HasSubstr("test.json:6:5: /passes/1: pass 'spot': a pipeline has one shadow-map pass for now, and 'sun' "
                          "already renders from a light"));
}

TEST(PassGraphCompile, ASecondLightViewPassThatDoesNotRunIsFine) {
    // The limit is on what runs: a disabled or culled second shadow pass renders nothing.
    std::string reads_s0 = R"({"name": "forward", "type": "scene", "program": "p", "read": ["s0"], "color": ["$output"]})";
    CompiledPassGraph disabled = compile_text(
        pipeline({shadow_pass("sun", 0, "s0"), shadow_pass("spot", 1, "s1", R"(, "enabled": false)"), reads_s0},
                 kShadowResources));
    EXPECT_THAT(disabled.disabled, ElementsAre("spot"));
    CompiledPassGraph culled = compile_text(
        pipeline({shadow_pass("sun", 0, "s0"), shadow_pass("spot", 1, "s1"), reads_s0}, kShadowResources));
    EXPECT_THAT(culled.culled, ElementsAre("spot"));
    EXPECT_THAT(names_in_order(culled), ElementsAre("sun", "forward"));
}

// --- ordering primitive ----------------------------------------------------------------------

TEST(PassGraphOrder, TiesGoToTheLowerIndex) {
    TopologicalOrder sorted = stable_topological_order(5, {{3, 1}, {4, 0}});
    EXPECT_THAT(sorted.order, ElementsAre(2, 3, 1, 4, 0));
    EXPECT_TRUE(sorted.cycle.empty());
}

TEST(PassGraphOrder, ReportsACycleInEdgeOrder) {
    // 0 -> 1 -> 3 -> 2 -> 1 : the cycle is 1 -> 3 -> 2 (-> 1); 0 and 4 are not on it.
    TopologicalOrder sorted = stable_topological_order(5, {{0, 1}, {1, 3}, {3, 2}, {2, 1}, {2, 4}});
    EXPECT_TRUE(sorted.order.empty());
    EXPECT_THAT(sorted.cycle, ElementsAre(1, 3, 2));
    EXPECT_THAT(stable_topological_order(2, {{1, 1}}).cycle, ElementsAre(1));
}

// --- files -----------------------------------------------------------------------------------

const std::filesystem::path kDataDir = std::filesystem::path(ECLAT_SOURCE_DIR) / "tests/data/pipelines";

TEST(PassGraphInclude, IncludedFilesAreMergedFirst) {
    PassGraph desc = load_pass_graph(kDataDir / "with_include.json");
    ASSERT_EQ(desc.passes.size(), 2u);
    EXPECT_EQ(desc.passes[0].name, "forward");  // from common.json
    EXPECT_EQ(desc.passes[0].where.pass.file, (kDataDir / "common.json").string());
    EXPECT_NE(desc.find_program("tonemap"), nullptr);
    EXPECT_THAT(names_in_order(compile(desc)), ElementsAre("forward", "tonemap"));
}

TEST(PassGraphInclude, IncludeCycleIsAnError) {
    try {
        load_pass_graph(kDataDir / "cycle_a.json");
        ADD_FAILURE() << "expected an include cycle error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("cycle_b.json:2:15: /include/0: include cycle: "));
        EXPECT_THAT(e.what(), HasSubstr("cycle_a.json -> "));
    }
}

TEST(PassGraphInclude, RedefiningAnIncludedResourceIsAnError) {
    try {
        load_pass_graph(kDataDir / "redefines.json");
        ADD_FAILURE() << "expected a duplicate definition error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("redefines.json:3:24: /resources/hdr: resource 'hdr' is already defined at "));
        EXPECT_THAT(e.what(), HasSubstr("common.json:3:12"));
    }
}

TEST(PassGraphInclude, MissingIncludeNamesTheEntry) {
    EXPECT_THAT(error_of("{\n  \"include\": [\"nowhere.json\"],\n  \"passes\": []\n}"),
                HasSubstr("test.json:2:15: /include/0: included file not found: nowhere.json"));
}

TEST(PassGraphFile, ShippedForwardPipelineCompiles) {
    std::filesystem::path path = std::filesystem::path(ECLAT_SOURCE_DIR) / "scenes/pipelines/forward.json";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    CompiledPassGraph graph = compile(load_pass_graph(path));
    EXPECT_FALSE(graph.order.empty());
    EXPECT_TRUE(graph.culled.empty()) << graph.describe();
}

TEST(PassGraphParse, DisplaySettingsAreOptionalTopLevelKeys) {
    const std::string passes = R"("passes": [{"name": "p", "type": "fullscreen", "program": "x", "color": ["$output"]}],
        "programs": {"x": {"vertex": "a.vert", "fragment": "a.frag"}})";
    PassGraph none = parse_pass_graph("{" + passes + "}", "test.json");
    EXPECT_FALSE(none.display.exposure.has_value());
    EXPECT_FALSE(none.display.tonemap.has_value());
    PassGraph set = parse_pass_graph(R"({"exposure": 0.5, "tonemap": "neutral", )" + passes + "}", "test.json");
    EXPECT_FLOAT_EQ(set.display.exposure.value_or(0.0f), 0.5f);
    EXPECT_EQ(set.display.tonemap, ToneMapper::neutral);
    // A physical camera instead: f/4, 1/8 s, ISO 200 is EV100 log2(16·8) − 1 = 6, 9.1526 − 6 stops.
    PassGraph camera = parse_pass_graph(
        R"({"exposure_camera": {"aperture": 4, "shutter": 0.125, "iso": 200}, "tonemap": "filmic", )" + passes + "}",
        "test.json");
    EXPECT_NEAR(camera.display.exposure.value_or(0.0f), std::log2(683.0 / 1.2) - 6.0, 1e-5);
    EXPECT_EQ(camera.display.tonemap, ToneMapper::filmic);
    try {
        parse_pass_graph(R"({"exposure": 1, "exposure_camera": {"aperture": 4, "shutter": 0.125, "iso": 200}, )" + passes + "}",
                         "test.json");
        FAIL() << "exposure beside exposure_camera must be refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/exposure_camera"), std::string::npos) << e.what();
    }
    try {
        parse_pass_graph(R"({"tonemap": "filmick", )" + passes + "}", "test.json");
        FAIL() << "an unknown curve must be refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/tonemap"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace eclat
