// Resource sizes ("relativeTo", resolved_size) and transient aliasing (plan_aliases), on JSON
// strings alone.
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "graph/graph_alias.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/graph_dot.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/resource_size.hpp"

namespace eclat {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

// Line 2 holds the resources (their text starts at column 17), line 3 the program, and the
// passes start on line 5, one per line.
std::string pipeline(const std::string& resources, const std::vector<std::string>& passes, const std::string& tail = "") {
    std::string text = "{\n  \"resources\": {" + resources + "},\n";
    text += "  \"programs\": {\"p\": {\"vertex\": \"a.vert\", \"fragment\": \"a.frag\"}},\n";
    text += "  \"passes\": [\n";
    for (std::size_t k = 0; k < passes.size(); ++k) text += "    " + passes[k] + (k + 1 < passes.size() ? ",\n" : "\n");
    text += "  ]" + tail + "\n}\n";
    return text;
}

std::string error_of(const std::string& text) {
    try {
        compile(parse_pass_graph(text, "test.json"));
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an error for:\n" << text;
    return "";
}

// A fullscreen pass reading `reads` and writing `color`.
std::string pass(const std::string& name, const std::string& reads, const std::string& color) {
    return R"({"name": ")" + name + R"(", "type": "fullscreen", "program": "p", "read": [)" + reads + R"(], "color": [)" + color +
           "]}";
}

int index_of(const PassGraph& desc, const std::string& name) {
    for (std::size_t r = 0; r < desc.resources.size(); ++r)
        if (desc.resources[r].name == name) return static_cast<int>(r);
    ADD_FAILURE() << "no resource " << name;
    return -1;
}

// --- sizes -----------------------------------------------------------------------------------

const char* const kSizedResources =
    R"("half": {"format": "rgba8", "scale": 0.5}, "quarter": {"format": "rgba8", "relativeTo": "half", "scale": 0.5},
       "shadow": {"format": "depth32f", "size": [2048, 1024]},
       "shadowSmall": {"format": "depth32f", "relativeTo": "shadow", "scale": 0.25},
       "same": {"format": "rgba8", "relativeTo": "half"}, "tiny": {"format": "r8", "scale": 0.0001},
       "explicitOutput": {"format": "rgba8", "relativeTo": "$output", "scale": 2})";

TEST(PassGraphSize, ResolvedSizeFollowsRelativeToChains) {
    PassGraph desc = parse_pass_graph(pipeline(kSizedResources, {pass("out", "", R"("$output")")}), "test.json");
    const glm::ivec2 output{1281, 721};
    auto size = [&](const char* name) { return resolved_size(desc, index_of(desc, name), output); };
    EXPECT_EQ(size("half"), glm::ivec2(641, 361));     // 640.5 and 360.5 round half up
    EXPECT_EQ(size("quarter"), glm::ivec2(321, 181));  // 0.5 of 641x361, not 0.25 of the output (320)
    EXPECT_EQ(size("same"), glm::ivec2(641, 361));     // scale defaults to 1
    EXPECT_EQ(size("shadow"), glm::ivec2(2048, 1024));
    EXPECT_EQ(size("shadowSmall"), glm::ivec2(512, 256));
    EXPECT_EQ(size("tiny"), glm::ivec2(1, 1));         // never below 1x1
    EXPECT_EQ(size("explicitOutput"), glm::ivec2(2562, 1442));
    EXPECT_TRUE(desc.resources[static_cast<std::size_t>(index_of(desc, "explicitOutput"))].relative_to.empty());
    EXPECT_EQ(resolved_size(desc, static_cast<int>(desc.resources.size()), output), output);  // $output
    EXPECT_THROW(resolved_size(desc, 99, output), Error);
}

TEST(PassGraphSize, AttachmentsRelativeToTheSameSizeMatch) {
    // "d" has hdr's size through relativeTo, so hdr and d make one framebuffer.
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "depth": "d"})";
    CompiledPassGraph graph = compile(
        parse_pass_graph(pipeline(R"("hdr": {"format": "rgba16f"}, "d": {"format": "depth24", "relativeTo": "hdr"})",
                                  {forward, pass("tonemap", R"("hdr")", R"("$output")")}),
                         "test.json"));
    EXPECT_EQ(graph.order.size(), 2u);
}

TEST(PassGraphSize, AttachmentSizeMismatchNamesTheChain) {
    std::string forward = R"({"name": "forward", "type": "scene", "program": "p", "color": ["hdr"], "depth": "d"})";
    EXPECT_THAT(error_of(pipeline(R"("half": {"format": "rgba8", "scale": 0.5}, "hdr": {"format": "rgba16f", "scale": 0.25},
                                     "d": {"format": "depth24", "relativeTo": "half", "scale": 0.5})",
                                  {forward, pass("tonemap", R"("hdr")", R"("$output")")})),
                HasSubstr("test.json:6:85: /passes/0/depth: pass 'forward' attaches 'd' (scale 0.5 * 0.5) with 'hdr' "
                          "(scale 0.25); attachments of a pass must be the same size"));
    EXPECT_THAT(error_of(
                    pipeline(R"("shadow": {"format": "depth32f", "size": [2048, 2048]},
                                     "d": {"format": "depth24", "relativeTo": "shadow", "scale": 0.5})",
                             {R"({"name": "forward", "type": "scene", "program": "p", "color": ["$output"], "depth": "d"})"})),
                HasSubstr("/passes/0/depth: pass 'forward' attaches 'd' (1024x1024) with '$output' (scale 1.0)"));
}

TEST(PassGraphError, RelativeToUnknownResourceSuggestsTheNearestName) {
    EXPECT_THAT(error_of(pipeline(R"("half": {"format": "rgba8", "scale": 0.5}, "q": {"format": "rgba8", "relativeTo": "hafl"})",
                                  {pass("out", "", R"("$output")")})),
                HasSubstr("test.json:2:99: /resources/q/relativeTo: resource 'q' is sized relative to unknown resource "
                          "'hafl' (did you mean 'half'?)"));
}

TEST(PassGraphError, RelativeToCyclePrintsTheCycle) {
    EXPECT_THAT(error_of(pipeline(R"("a": {"format": "rgba8", "relativeTo": "c"}, "b": {"format": "rgba8", "relativeTo": "a"},
                                     "c": {"format": "rgba8", "relativeTo": "b"})",
                                  {pass("out", "", R"("$output")")})),
                HasSubstr("test.json:2:56: /resources/a/relativeTo: relativeTo cycle: 'a' -> 'c' -> 'b' -> 'a'"));
    EXPECT_THAT(error_of(pipeline(R"("self": {"format": "rgba8", "relativeTo": "self"})", {pass("out", "", R"("$output")")})),
                HasSubstr("test.json:2:59: /resources/self/relativeTo: relativeTo cycle: 'self' -> 'self'"));
}

TEST(PassGraphError, RelativeToWithAbsoluteSize) {
    EXPECT_THAT(error_of(pipeline(R"("a": {"format": "rgba8"}, "b": {"format": "rgba8", "size": [64, 64], "relativeTo": "a"})",
                                  {pass("out", "", R"("$output")")})),
                HasSubstr("test.json:2:100: /resources/b/relativeTo: 'relativeTo' gives the size that 'scale' multiplies; "
                          "a resource with an absolute 'size' takes neither"));
}

TEST(PassGraphError, TextureAboveTheLimitAtThisOutputSize) {
    // Sizes grow with the output, so plan_aliases (which the renderer runs per output size, before
    // allocating) refuses a texture above 16384, at the resource.
    const std::string resources = R"("big": {"format": "rgba8", "scale": 4})";
    PassGraph desc = parse_pass_graph(pipeline(resources, {pass("A", "", R"("big")"), pass("B", R"("big")", R"("$output")")}),
                                      "test.json");
    CompiledPassGraph graph = compile(desc);
    EXPECT_NO_THROW(plan_aliases(desc, graph, {4096, 4096}));  // 16384 is the largest edge allowed
    try {
        plan_aliases(desc, graph, {4097, 64});
        ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("test.json:2:24: /resources/big: resource 'big' is 16388x256 at output size "
                                        "4097x64, above the largest texture edge, 16384"));
    }
}

TEST(PassGraphError, ImportedTextureAboveTheLimitIsRefusedToo) {
    // The renderer allocates every imported resource, used or not; unused transients get nothing.
    const std::string resources =
        R"("env": {"format": "rgba8", "scale": 8, "imported": true}, "unused": {"format": "rgba8", "scale": 16})";
    PassGraph desc = parse_pass_graph(pipeline(resources, {pass("out", "", R"("$output")")}), "test.json");
    CompiledPassGraph graph = compile(desc);
    try {
        plan_aliases(desc, graph, {4096, 1024});
        ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("/resources/env: resource 'env' is 32768x8192 at output size 4096x1024"));
    }
    EXPECT_NO_THROW(plan_aliases(desc, graph, {2048, 1024}));  // env 16384 wide; unused (32768) is not allocated
}

// --- aliasing --------------------------------------------------------------------------------

// a → b → c → $output, each written by one pass and read by the next: lifetimes a 0..1,
// b 1..2, c 2..3. a and c never live at once; b overlaps both (at steps 1 and 2).
std::vector<std::string> chain_passes() {
    return {pass("A", "", R"("a")"), pass("B", R"("a")", R"("b")"), pass("C", R"("b")", R"("c")"),
            pass("D", R"("c")", R"("$output")")};
}

AliasPlan plan_for(const std::string& resources, const std::vector<std::string>& passes, const std::string& tail = "",
                   glm::ivec2 output = {64, 32}) {
    PassGraph desc = parse_pass_graph(pipeline(resources, passes, tail), "test.json");
    return plan_aliases(desc, compile(desc), output);
}

constexpr std::size_t kRgba16fAt64x32 = 8 * 64 * 32;

TEST(PassGraphAlias, NonOverlappingSameShapeShareASlot) {
    AliasPlan plan = plan_for(R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f"})",
                              chain_passes());
    EXPECT_THAT(plan.slot_of_resource, ElementsAre(0, 1, 0));  // a, b, c
    EXPECT_EQ(plan.slot_count, 2);
    ASSERT_EQ(plan.slots.size(), 2u);
    EXPECT_THAT(plan.slots[0], ElementsAre(0, 2));
    EXPECT_THAT(plan.slots[1], ElementsAre(1));
    EXPECT_EQ(plan.bytes_unaliased, 3 * kRgba16fAt64x32);
    EXPECT_EQ(plan.bytes_aliased, 2 * kRgba16fAt64x32);
}

TEST(PassGraphAlias, LifetimesTouchingAtOnePassOverlap) {
    // a ends at step 1 where b starts: both are bound in pass B, so they must not share.
    AliasPlan plan = plan_for(R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f"})",
                              chain_passes());
    EXPECT_NE(plan.slot_of_resource[0], plan.slot_of_resource[1]);
    EXPECT_NE(plan.slot_of_resource[1], plan.slot_of_resource[2]);
}

TEST(PassGraphAlias, OverlappingLifetimesDoNotShare) {
    // D also reads a, so a lives 0..3 and overlaps c.
    std::vector<std::string> passes = chain_passes();
    passes[3] = pass("D", R"("c", "a")", R"("$output")");
    AliasPlan plan = plan_for(R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f"})", passes);
    EXPECT_THAT(plan.slot_of_resource, ElementsAre(0, 1, 2));
    EXPECT_EQ(plan.bytes_aliased, plan.bytes_unaliased);
}

TEST(PassGraphAlias, DifferentFormatSizeMipsOrLayersDoNotShare) {
    for (const char* c : {R"("c": {"format": "r8"})", R"("c": {"format": "rgba16f", "scale": 0.5})",
                          R"("c": {"format": "rgba16f", "mips": 2})", R"("c": {"format": "rgba16f", "layers": 2})"}) {
        AliasPlan plan = plan_for(std::string(R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, )") + c, chain_passes());
        EXPECT_THAT(plan.slot_of_resource, ElementsAre(0, 1, 2)) << c;
    }
    // r8 c: two rgba16f textures and one r8, nothing saved.
    AliasPlan plan = plan_for(R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "r8"})", chain_passes());
    EXPECT_EQ(plan.bytes_unaliased, 2 * kRgba16fAt64x32 + 64 * 32);
    EXPECT_EQ(plan.bytes_aliased, plan.bytes_unaliased);
}

TEST(PassGraphAlias, SizesAreComparedAfterResolving) {
    // c is declared relative to a, a relative to the output: the same 64x32, so they share.
    AliasPlan plan = plan_for(R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"},
                                 "c": {"format": "rgba16f", "relativeTo": "a"})",
                              chain_passes());
    EXPECT_THAT(plan.slot_of_resource, ElementsAre(0, 1, 0));
    // Absolute 64x32 equals the output-relative size at a 64x32 output, and not at another.
    std::string abs = R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f", "size": [64, 32]})";
    EXPECT_THAT(plan_for(abs, chain_passes()).slot_of_resource, ElementsAre(0, 1, 0));
    EXPECT_THAT(plan_for(abs, chain_passes(), "", {128, 64}).slot_of_resource, ElementsAre(0, 1, 2));
}

TEST(PassGraphAlias, LinearOutputIsNeverShared) {
    // c would fit a's slot, but it is read back after the frame.
    const char* resources = R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f"})";
    PassGraph desc = parse_pass_graph(pipeline(resources, chain_passes(), ",\n  \"linearOutput\": \"c\""), "test.json");
    AliasPlan plan = plan_aliases(desc, compile(desc), {64, 32});
    EXPECT_THAT(plan.slot_of_resource, ElementsAre(0, 1, 2));
    EXPECT_EQ(plan.bytes_aliased, 3 * kRgba16fAt64x32);
    EXPECT_THAT(describe_aliases(desc, plan, {64, 32}), HasSubstr("c (linearOutput, never shared)"));
}

TEST(PassGraphAlias, ImportedAndUnusedResourcesAreNotAllocated) {
    // h is imported, u is written only by a culled pass, o is never used at all.
    std::vector<std::string> passes = chain_passes();
    passes[1] = pass("B", R"("a", "h")", R"("b")");
    passes.insert(passes.begin() + 2, pass("unused", R"("a")", R"("u")"));
    AliasPlan plan = plan_for(R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f"},
                                 "h": {"format": "rgba16f", "imported": true}, "o": {"format": "rgba16f"},
                                 "u": {"format": "rgba16f"})",
                              passes);
    EXPECT_THAT(plan.slot_of_resource, ElementsAre(0, 1, 0, -1, -1, -1));  // a b c h o u
    EXPECT_EQ(plan.bytes_unaliased, 3 * kRgba16fAt64x32);
}

TEST(PassGraphAlias, GreedyTakesTheLowestFreeSlot) {
    // Five same-shape transients; x0 and x1 overlap, later ones reuse slots 0 then 1 in turn.
    // x0 0..1, x1 1..2, x2 2..3, x3 3..4: x2 → slot 0 (x0 ended at 1), x3 → slot 1 (x1 ended at 2).
    std::vector<std::string> passes = {pass("A", "", R"("x0")"), pass("B", R"("x0")", R"("x1")"), pass("C", R"("x1")", R"("x2")"),
                                       pass("D", R"("x2")", R"("x3")"), pass("E", R"("x3")", R"("$output")")};
    AliasPlan plan = plan_for(R"("x0": {"format": "rgba8"}, "x1": {"format": "rgba8"}, "x2": {"format": "rgba8"},
                                 "x3": {"format": "rgba8"})",
                              passes);
    EXPECT_THAT(plan.slot_of_resource, ElementsAre(0, 1, 0, 1));
    EXPECT_THAT(plan.slots[0], ElementsAre(0, 2));
    EXPECT_THAT(plan.slots[1], ElementsAre(1, 3));
    EXPECT_EQ(plan.bytes_unaliased, 4u * 4 * 64 * 32);
    EXPECT_EQ(plan.bytes_aliased, 2u * 4 * 64 * 32);
}

TEST(PassGraphAlias, TextureBytesSumMipsAndLayers) {
    EXPECT_EQ(texture_bytes(Format::rgba8, {64, 32}, 1, 1), 8192u);
    EXPECT_EQ(texture_bytes(Format::rgba8, {64, 32}, 3, 2), 4u * (2048 + 512 + 128) * 2);
    EXPECT_EQ(texture_bytes(Format::r8, {4, 2}, 4, 1), 8u + 2 + 1 + 1);  // levels stop shrinking at 1x1
    EXPECT_EQ(texture_bytes(Format::depth24, {1280, 720}, 1, 1), 4u * 1280 * 720);  // padded to 4 bytes
    EXPECT_EQ(texture_bytes(Format::rgba32f, {1280, 720}, 1, 6), 16u * 1280 * 720 * 6);
}

TEST(PassGraphAlias, DescribeListsSlotsAndBytes) {
    const char* resources = R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f"})";
    PassGraph desc = parse_pass_graph(pipeline(resources, chain_passes()), "test.json");
    AliasPlan plan = plan_aliases(desc, compile(desc), {64, 32});
    EXPECT_EQ(describe_aliases(desc, plan, {64, 32}),
              "aliasing at 64x32 (3 transients in 2 slots):\n"
              "  slot 0  rgba16f 64x32  0.02 MiB  a, c\n"
              "  slot 1  rgba16f 64x32  0.02 MiB  b\n"
              "bytes: 49152 unaliased, 32768 aliased, 16384 saved (33.3%)\n");
}

TEST(PassGraphDot, PassesBoxesResourcesEllipsesCulledGreyAliasesNoted) {
    std::vector<std::string> passes = chain_passes();
    passes.push_back(pass("unused", R"("a")", R"("u")"));
    const char* resources = R"("a": {"format": "rgba16f"}, "b": {"format": "rgba16f"}, "c": {"format": "rgba16f"},
                               "u": {"format": "rgba8"})";
    PassGraph desc = parse_pass_graph(pipeline(resources, passes), "test.json");
    CompiledPassGraph graph = compile(desc);
    std::string dot = graph_to_dot(desc, graph, plan_aliases(desc, graph, {64, 32}), {64, 32});
    EXPECT_THAT(dot, HasSubstr("digraph pipeline {\n"));
    EXPECT_THAT(dot, HasSubstr("  p0 [shape=box, label=\"0. A\\n(fullscreen)\"];\n"));
    EXPECT_THAT(dot, HasSubstr("  p4 [shape=box, label=\"unused\\n(fullscreen, culled)\", style=dashed, color=grey, "
                               "fontcolor=grey];\n"));
    EXPECT_THAT(dot, HasSubstr("  r0 [shape=ellipse, label=\"a\\nrgba16f 64x32\\nslot 0, aliases c\", style=filled, "
                               "fillcolor=lightblue];\n"));
    EXPECT_THAT(dot, HasSubstr("  r1 [shape=ellipse, label=\"b\\nrgba16f 64x32\\nslot 1\"];\n"));
    EXPECT_THAT(dot, HasSubstr("  r3 [shape=ellipse, label=\"u\\nrgba8 64x32\\nnot allocated\", style=dashed"));
    EXPECT_THAT(dot, HasSubstr("  r0 -> p1 [label=\"read[0]\"];\n"));
    EXPECT_THAT(dot, HasSubstr("  p3 -> output [label=\"color[0]\"];\n"));
    EXPECT_THAT(dot, HasSubstr("  p4 -> r3 [label=\"color[0]\", style=dashed, color=grey, fontcolor=grey];\n"));
    EXPECT_THAT(dot, HasSubstr("32768 bytes aliased, 49152 unaliased, 2 slots"));
    EXPECT_THAT(dot, Not(HasSubstr("p4 [shape=box, label=\"4.")));
}

TEST(PassGraphDot, NamesAreEscaped) {
    std::string weird = R"({"name": "say \"hi\"", "type": "fullscreen", "program": "p", "color": ["$output"]})";
    PassGraph desc = parse_pass_graph(pipeline("", {weird}), "test.json");
    CompiledPassGraph graph = compile(desc);
    EXPECT_THAT(graph_to_dot(desc, graph, plan_aliases(desc, graph, {8, 8}), {8, 8}),
                HasSubstr("label=\"0. say \\\"hi\\\"\\n(fullscreen)\""));
}

}  // namespace
}  // namespace eclat
