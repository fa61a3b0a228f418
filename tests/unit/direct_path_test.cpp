// plan_direct_path() on the shipped pass graphs and on variations, without GL: which graphs get
// a direct path, what the rewrite holds (the scene pass on $output with depth and the merged
// program's define, no HDR target, no tone-map pass, no linearOutput), that it compiles, and
// that each condition refuses with a reason naming the pass.
#include "graph/direct_path.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "graph/editor_passes.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_switches.hpp"
#include "graph/pass_through.hpp"

namespace fs = std::filesystem;
using namespace eclat;
using ::testing::HasSubstr;

namespace {

PassGraph shipped(const std::string& name) {
    return load_pass_graph(fs::path(ECLAT_SOURCE_DIR) / "scenes" / "pipelines" / (name + ".json"));
}

std::vector<std::string> order_names(const CompiledPassGraph& compiled) {
    std::vector<std::string> names;
    for (int i : compiled.order) names.push_back(compiled.pass_names[static_cast<std::size_t>(i)]);
    return names;
}

const PassDesc* find_pass(const PassGraph& graph, const std::string& name) {
    for (const PassDesc& pass : graph.passes)
        if (pass.name == name) return &pass;
    return nullptr;
}

TEST(DirectPathPlan, ForwardMergesTheToneMapIntoTheScenePass) {
    const DirectPathPlan plan = plan_direct_path(shipped("forward"));
    ASSERT_TRUE(plan.direct) << plan.reason;
    const DirectPath& d = *plan.direct;
    EXPECT_EQ(d.scene_pass, "forward");
    EXPECT_EQ(d.merged_pass, "tonemap");
    EXPECT_EQ(d.hdr, "hdr");
    EXPECT_EQ(d.dropped, std::vector<std::string>{"tbn-lines"});
    EXPECT_EQ(d.full_views, std::vector<std::string>{"tbn"});

    const PassGraph& g = d.graph;
    EXPECT_EQ(find_pass(g, "tonemap"), nullptr);
    EXPECT_EQ(find_pass(g, "tbn-lines"), nullptr);
    EXPECT_EQ(g.find_resource("hdr"), nullptr);
    EXPECT_TRUE(g.linear_output.empty());
    const PassDesc* scene = find_pass(g, "forward");
    ASSERT_NE(scene, nullptr);
    EXPECT_TRUE(scene->direct_output);
    EXPECT_EQ(scene->color, std::vector<std::string>{"$output"});
    EXPECT_EQ(scene->depth, "depth");
    ASSERT_TRUE(scene->clear_color);
    EXPECT_EQ(*scene->clear_color, glm::vec4(0, 0, 0, 1));
    const ProgramDesc* program = g.find_program(scene->program);
    ASSERT_NE(program, nullptr);
    EXPECT_EQ(program->fragment, "phong.frag");
    EXPECT_EQ(program->defines.at(kDirectOutputDefine), "1");
    EXPECT_EQ(program->defines.count(kSrgbTargetDefine), 0u);
    // Its twin for an sRGB view of the output leaves the encode to the target.
    const ProgramDesc* srgb = g.find_program(scene->srgb_target_program);
    ASSERT_NE(srgb, nullptr);
    EXPECT_NE(srgb->name, program->name);
    EXPECT_EQ(srgb->fragment, "phong.frag");
    EXPECT_EQ(srgb->defines.at(kDirectOutputDefine), "1");
    EXPECT_EQ(srgb->defines.at(kSrgbTargetDefine), "1");
    // The full graph's own program is untouched (the two-pass frames still use it).
    EXPECT_EQ(g.find_program("phong")->defines.count(kDirectOutputDefine), 0u);

    const CompiledPassGraph compiled = compile(g);
    EXPECT_EQ(order_names(compiled), (std::vector<std::string>{"shadow-map", "forward"}));
    EXPECT_THAT(describe_direct_path(plan), HasSubstr("'forward' writes $output with 'tonemap' merged in"));
}

TEST(DirectPathPlan, GraphsWithARealPostChainKeepIt) {
    struct Case {
        PassGraph graph;
        std::string reason;
    };
    PassGraph tonemap_off = shipped("forward");
    set_passes_enabled(tonemap_off, {{"tonemap", false}});
    apply_pass_throughs(tonemap_off);  // the tone map becomes a copy of hdr
    std::vector<Case> cases;
    cases.push_back({shipped("forward-fxaa"), "the pass writing $output ('fxaa') is not the plain tone map"});
    cases.push_back({shipped("deferred"), "more than one pass draws 'hdr' in every view"});
    cases.push_back({shipped("deferred-fxaa"), "the pass writing $output ('fxaa') is not the plain tone map"});
    cases.push_back({shipped("debug"), "not the plain tone map"});
    cases.push_back({with_editor_passes(shipped("forward")), "the editor's passes"});
    cases.push_back({std::move(tonemap_off), "('tonemap') is not the plain tone map"});
    for (const Case& c : cases) {
        const DirectPathPlan plan = plan_direct_path(c.graph);
        EXPECT_FALSE(plan.direct) << c.graph.file;
        EXPECT_THAT(plan.reason, HasSubstr(c.reason)) << c.graph.file;
        EXPECT_THAT(describe_direct_path(plan), HasSubstr("direct path: off ("));
    }
}

TEST(DirectPathPlan, EachConditionRefuses) {
    auto refused = [](PassGraph graph) { return plan_direct_path(graph).reason; };
    {
        PassGraph g = shipped("forward");
        for (PassDesc& p : g.passes)
            if (p.name == "forward") p.clear_color = glm::vec4(0.2f, 0.0f, 0.0f, 1.0f);
        EXPECT_THAT(refused(g), HasSubstr("does not clear 'hdr' to black"));
    }
    {
        PassGraph g = shipped("forward");
        for (ResourceDesc& r : g.resources)
            if (r.name == "hdr") r.scale = 0.5f;
        EXPECT_THAT(refused(g), HasSubstr("'hdr' is not a plain target at the output's size"));
    }
    {
        PassGraph g = shipped("forward");
        for (PassDesc& p : g.passes)
            if (p.name == "tbn-lines") p.only_in_views.clear();  // now it draws hdr in every view
        EXPECT_THAT(refused(g), HasSubstr("more than one pass draws 'hdr' in every view"));
    }
    {
        PassGraph g = shipped("forward");
        for (ProgramDesc& p : g.programs)
            if (p.name == "tonemap") p.defines["ECLAT_DATA_OUTPUT"] = "1";
        EXPECT_THAT(refused(g), HasSubstr("not the plain tone map"));
    }
    {
        // A sampler tonemap.frag lacks is an error the full graph's executor reports.
        PassGraph g = shipped("forward");
        for (PassDesc& p : g.passes)
            if (p.name == "tonemap") p.read_samplers = {"u_hrd"};
        EXPECT_THAT(refused(g), HasSubstr("to sampler 'u_hrd', which tonemap.frag does not declare"));
    }
    {
        PassGraph g = shipped("forward");
        for (PassDesc& p : g.passes)
            if (p.name == "forward") p.state.blend = Blend::alpha;
        EXPECT_THAT(refused(g), HasSubstr("pass 'forward' is not a camera scene pass"));
    }
}

// $output with depth stays refused for a pass from JSON: only the rewrite may set it.
TEST(DirectPathPlan, OutputWithDepthIsStillRefusedFromJson) {
    PassGraph g = shipped("forward");
    for (PassDesc& p : g.passes)
        if (p.name == "forward") p.color = {"$output"};
    try {
        compile(g);
        FAIL() << "a JSON pass writing $output with depth compiled";
    } catch (const Error& e) {
        EXPECT_THAT(std::string(e.what()), HasSubstr("writes $output, which has no depth buffer"));
    }
}

}  // namespace
