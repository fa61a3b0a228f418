// Pass types (blit, debug), draw filters and named read samplers, on JSON strings alone.
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_types.hpp"
#include "graph/pass_graph_parse.hpp"

namespace eclat {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Line 2 holds the resources, line 3 the program, and the passes start on line 5, one per
// line, each indented 4 spaces (so a pass's text at offset k is at column 5 + k).
std::string pipeline(const std::vector<std::string>& passes) {
    std::string text =
        "{\n  \"resources\": {\"hdr\": {\"format\": \"rgba16f\"}, \"depth\": {\"format\": \"depth24\"}, "
        "\"ldr\": {\"format\": \"rgba8\"}},\n";
    text += "  \"programs\": {\"p\": {\"vertex\": \"a.vert\", \"fragment\": \"a.frag\"}},\n";
    text += "  \"passes\": [\n";
    for (std::size_t k = 0; k < passes.size(); ++k) text += "    " + passes[k] + (k + 1 < passes.size() ? ",\n" : "\n");
    text += "  ]\n}\n";
    return text;
}

PassGraph parse(const std::vector<std::string>& passes) { return parse_pass_graph(pipeline(passes), "test.json"); }

std::string error_of(const std::vector<std::string>& passes) {
    try {
        compile(parse(passes));
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an error for:\n" << pipeline(passes);
    return "";
}

std::vector<std::string> names_in_order(const CompiledPassGraph& graph) {
    std::vector<std::string> names;
    for (int pass : graph.order) names.push_back(graph.pass_names[pass]);
    return names;
}

const char* const kForward =
    R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "depth": "depth", "clear": {"depth": 1}})";
const char* const kTonemap =
    R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": ["hdr"], "color": ["$output"]})";

// --- blit ------------------------------------------------------------------------------------

TEST(PassGraphBlit, CopiesOneColorImageWithoutAProgram) {
    std::string blit = R"({"name": "copy", "type": "blit", "read": ["hdr"], "color": ["ldr"]})";
    std::string show = R"({"name": "show", "type": "blit", "read": ["ldr"], "color": ["$output"]})";
    CompiledPassGraph graph = compile(parse({kForward, blit, show}));
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "copy", "show"));
    const PassType* type = find_pass_type("blit");
    ASSERT_NE(type, nullptr);
    EXPECT_FALSE(type->needs_program);
    EXPECT_FALSE(type->has_depth_slot);
}

TEST(PassGraphBlit, TakesNoProgram) {
    std::string blit = R"({"name": "copy", "type": "blit", "program": "p", "read": ["hdr"], "color": ["$output"]})";
    EXPECT_THAT(error_of({kForward, blit}), HasSubstr("test.json:6:49: /passes/1/program: a 'blit' pass takes no 'program'"));
}

TEST(PassGraphBlit, ReadsExactlyOneResource) {
    std::string two = R"({"name": "copy", "type": "blit", "read": ["hdr", "ldr"], "color": ["$output"]})";
    std::string none = R"({"name": "copy", "type": "blit", "color": ["$output"]})";
    std::string ldr = R"({"name": "fill", "type": "fullscreen", "program": "p", "color": ["ldr"]})";
    EXPECT_THAT(error_of({kForward, ldr, two}),
                HasSubstr("test.json:7:54: /passes/2/read/1: a 'blit' pass reads exactly 1 resource, found 2"));
    EXPECT_THAT(error_of({kForward, none}),
                HasSubstr("test.json:6:5: /passes/1: a 'blit' pass reads exactly 1 resource, found 0"));
}

TEST(PassGraphBlit, WritesExactlyOneColorAttachment) {
    std::string two = R"({"name": "copy", "type": "blit", "read": ["hdr"], "color": ["ldr", "$output"]})";
    std::string depth_only = R"({"name": "copy", "type": "blit", "read": ["hdr"], "depth": "depth"})";
    EXPECT_THAT(error_of({kForward, two}),
                HasSubstr("test.json:6:72: /passes/1/color/1: a 'blit' pass takes exactly 1 color attachment, found 2"));
    EXPECT_THAT(error_of({kForward, depth_only}),
                HasSubstr("test.json:6:5: /passes/1: a 'blit' pass takes exactly 1 color attachment, found 0"));
}

TEST(PassGraphBlit, BothEndsMustBeColor) {
    std::string from_depth = R"({"name": "copy", "type": "blit", "read": ["depth"], "color": ["$output"]})";
    EXPECT_THAT(error_of({kForward, from_depth}),
                HasSubstr("test.json:6:47: /passes/1/read/0: format mismatch: pass 'copy' binds 'depth' (depth24) as "
                          "read[0], but reads of a 'blit' pass take color formats"));
    std::string to_depth = R"({"name": "copy", "type": "blit", "read": ["hdr"], "color": ["depth"]})";
    EXPECT_THAT(error_of({kForward, to_depth, kTonemap}),
                HasSubstr("test.json:6:65: /passes/1/color/0: format mismatch: pass 'copy' binds 'depth' (depth24) as "
                          "color[0], but color slots of a 'blit' pass take color formats"));
}

// --- debug -----------------------------------------------------------------------------------

TEST(PassGraphDebug, DrawsPointsOverTheSceneByDefault) {
    std::string lines = R"({"name": "tbn", "type": "debug", "program": "p", "color": ["hdr"], "depth": "depth"})";
    PassGraph desc = parse({kForward, lines, kTonemap});
    const PassDesc& debug = desc.passes[1];
    EXPECT_EQ(debug.draw, DrawMode::points);
    EXPECT_TRUE(debug.state.depth_test);
    EXPECT_FALSE(debug.state.depth_write);  // tested against the scene's depth, never hiding it
    EXPECT_EQ(debug.state.cull, Cull::none);
    CompiledPassGraph graph = compile(desc);
    EXPECT_THAT(names_in_order(graph), ElementsAre("forward", "tbn", "tonemap"));
    std::string triangles = R"({"name": "tbn", "type": "debug", "program": "p", "color": ["hdr"], "draw": "triangles"})";
    EXPECT_EQ(parse({kForward, triangles, kTonemap}).passes[1].draw, DrawMode::triangles);
}

TEST(PassGraphDebug, NeedsAProgram) {
    std::string lines = R"({"name": "tbn", "type": "debug", "color": ["hdr"]})";
    EXPECT_THAT(error_of({kForward, lines, kTonemap}),
                HasSubstr("test.json:6:5: /passes/1: pass 'tbn' (type 'debug') needs a 'program'"));
}

TEST(PassGraphDebug, NeedsAColorAttachment) {
    std::string depth_only = R"({"name": "tbn", "type": "debug", "program": "p", "depth": "depth"})";
    EXPECT_THAT(error_of({kForward, depth_only, kTonemap}),
                HasSubstr("test.json:6:5: /passes/1: a 'debug' pass takes 1 to 8 color attachments, found 0"));
}

// --- filters ---------------------------------------------------------------------------------

TEST(PassGraphFilter, ReadsEveryFilterName) {
    const std::vector<std::pair<const char*, DrawFilter>> cases = {{"all", DrawFilter::all},
                                                                   {"opaque", DrawFilter::opaque},
                                                                   {"masked", DrawFilter::masked},
                                                                   {"blended", DrawFilter::blended},
                                                                   {"opaqueAndMasked", DrawFilter::opaque_and_masked},
                                                                   {"shadowCasters", DrawFilter::shadow_casters}};
    for (const auto& [name, filter] : cases) {
        std::string forward = std::string(
                                  R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "filter": ")") +
                              name + "\"}";
        EXPECT_EQ(parse({forward, kTonemap}).passes[0].filter, filter) << name;
        EXPECT_EQ(draw_filter_name(filter), name);
    }
    EXPECT_EQ(parse({kForward, kTonemap}).passes[0].filter, DrawFilter::all);
    std::string debug = R"({"name": "d", "type": "debug", "program": "p", "color": ["hdr"], "filter": "blended"})";
    EXPECT_EQ(parse({kForward, debug, kTonemap}).passes[1].filter, DrawFilter::blended);
}

TEST(PassGraphError, UnknownFilterSuggestsTheNearestName) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "filter": "opaqe"})";
    EXPECT_THAT(error_of({forward, kTonemap}),
                HasSubstr("test.json:5:86: /passes/0/filter: unknown value 'opaqe' (did you mean 'opaque'?); expected "
                          "one of: all, opaque, masked, blended, opaqueAndMasked, shadowCasters"));
}

TEST(PassGraphError, FilterAndDrawOnlyOnMeshPasses) {
    std::string filter =
        R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": ["hdr"], "color": ["$output"], "filter": "all"})";
    EXPECT_THAT(error_of({kForward, filter}),
                HasSubstr("test.json:6:112: /passes/1/filter: only 'scene' and 'debug' passes draw meshes, so only "
                          "they take 'filter'"));
    std::string draw = R"({"name": "copy", "type": "blit", "read": ["hdr"], "color": ["$output"], "draw": "points"})";
    EXPECT_THAT(error_of({kForward, draw}),
                HasSubstr("test.json:6:85: /passes/1/draw: only 'scene' and 'debug' passes draw meshes, so only they "
                          "take 'draw'"));
}

// --- read samplers ---------------------------------------------------------------------------

TEST(PassGraphSampler, ReadEntriesAreNamesOrObjectsWithASampler) {
    std::string tonemap =
        R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": [{"resource": "hdr", "sampler": "uHdr"}, "depth"], "color": ["$output"]})";
    PassGraph desc = parse({kForward, tonemap});
    const PassDesc& pass = desc.passes[1];
    EXPECT_THAT(pass.read, ElementsAre("hdr", "depth"));
    EXPECT_THAT(pass.read_samplers, ElementsAre("uHdr", ""));
    ASSERT_EQ(pass.where.read.size(), 2u);
    EXPECT_EQ(pass.where.read[0].pointer, "/passes/1/read/0/resource");
    EXPECT_EQ(pass.where.read_samplers[0].pointer, "/passes/1/read/0/sampler");
    EXPECT_EQ(pass.where.read[1].pointer, "/passes/1/read/1");
    EXPECT_TRUE(pass.where.read_samplers[1].pointer.empty());
    EXPECT_THAT(compile(desc).edges.size(), 2u);
    EXPECT_THAT(parse({kForward, kTonemap}).passes[1].read_samplers, ElementsAre(""));
}

TEST(PassGraphError, UnknownResourceInAReadObjectPointsAtTheResource) {
    std::string tonemap =
        R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": [{"resource": "hdrr", "sampler": "uHdr"}], "color": ["$output"]})";
    EXPECT_THAT(error_of({kForward, tonemap}),
                HasSubstr("test.json:6:85: /passes/1/read/0/resource: pass 'tonemap' reads unknown resource 'hdrr' "
                          "(did you mean 'hdr'?)"));
}

TEST(PassGraphError, SamplerMustBeAGlslIdentifier) {
    auto with_sampler = [](const std::string& sampler) {
        return R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": [{"resource": "hdr", "sampler": ")" +
               sampler + R"("}], "color": ["$output"]})";
    };
    for (const char* bad : {"2hdr", "u-hdr", "gl_Hdr", "u__hdr", ""})
        EXPECT_THAT(error_of({kForward, with_sampler(bad)}),
                    HasSubstr("test.json:6:103: /passes/1/read/0/sampler: sampler '" + std::string(bad) +
                              "' is not a GLSL identifier (letters, digits and '_', not starting with a digit; 'gl_' "
                              "and '__' are reserved)"))
            << bad;
}

TEST(PassGraphError, SamplerUsedTwiceInOnePass) {
    std::string tonemap =
        R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": [{"resource": "hdr", "sampler": "u"}, {"resource": "depth", "sampler": "u"}], "color": ["$output"]})";
    EXPECT_THAT(error_of({kForward, tonemap}),
                HasSubstr("test.json:6:142: /passes/1/read/1/sampler: sampler 'u' is already bound to read[0]; each "
                          "input needs its own uniform"));
}

TEST(PassGraphError, ReadObjectKeysAndTypes) {
    std::string typo =
        R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": [{"resource": "hdr", "samplr": "u"}], "color": ["$output"]})";
    EXPECT_THAT(error_of({kForward, typo}),
                HasSubstr("test.json:6:102: /passes/1/read/0/samplr: unknown key 'samplr' (did you mean 'sampler'?)"));
    std::string number = R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": [3], "color": ["$output"]})";
    EXPECT_THAT(error_of({kForward, number}),
                HasSubstr("test.json:6:72: /passes/1/read/0: expected a name (string) or {\"resource\": ..., "
                          "\"sampler\": ...}, found number"));
    std::string no_sampler =
        R"({"name": "tonemap", "type": "fullscreen", "program": "p", "read": [{"resource": "hdr"}], "color": ["$output"]})";
    EXPECT_THAT(error_of({kForward, no_sampler}), HasSubstr("test.json:6:72: /passes/1/read/0: missing required key 'sampler'"));
}

}  // namespace
}  // namespace eclat
