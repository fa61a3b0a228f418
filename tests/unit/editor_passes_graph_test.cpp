// with_editor_passes() on the shipped pass graphs, without GL: the two passes compile into every
// graph, run after the graph's last writer of $output, keep the ID pass alive without the
// outline, never become a pass-through copy, and the names cannot be taken twice.
#include "graph/editor_passes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "graph/graph_alias.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_switches.hpp"
#include "graph/pass_through.hpp"

namespace fs = std::filesystem;
using namespace eclat;

namespace {

PassGraph shipped(const std::string& name) {
    return load_pass_graph(fs::path(ECLAT_SOURCE_DIR) / "scenes" / "pipelines" / (name + ".json"));
}

std::vector<std::string> order_names(const CompiledPassGraph& compiled) {
    std::vector<std::string> names;
    for (int i : compiled.order) names.push_back(compiled.pass_names[static_cast<std::size_t>(i)]);
    return names;
}

std::ptrdiff_t position(const std::vector<std::string>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) - names.begin();
}

class EditorGraph : public ::testing::TestWithParam<std::string> {};

TEST_P(EditorGraph, BothPassesRunAfterTheLastWriterOfTheOutput) {
    PassGraph graph = with_editor_passes(shipped(GetParam()));
    apply_pass_throughs(graph);
    const CompiledPassGraph compiled = compile(graph);
    const auto names = order_names(compiled);
    ASSERT_LT(position(names, kEditorIdPass), static_cast<std::ptrdiff_t>(names.size()));
    ASSERT_EQ(names.back(), kEditorOutlinePass);
    // Every other pass writing $output comes before the outline that draws on top of it.
    for (int i : compiled.order) {
        const PassDesc& pass = graph.passes[static_cast<std::size_t>(i)];
        if (pass.name == kEditorOutlinePass) continue;
        if (std::find(pass.color.begin(), pass.color.end(), kOutputResource) != pass.color.end()) {
            EXPECT_LT(position(names, pass.name), position(names, kEditorOutlinePass)) << pass.name;
        }
    }
    // The ID target is imported: no transient shares its texture, so pick() reads this frame's IDs.
    const AliasPlan plan = plan_aliases(graph, compiled, {640, 480});
    for (std::size_t i = 0; i < graph.resources.size(); ++i)
        if (graph.resources[i].name == kEditorIdResource) {
            EXPECT_EQ(plan.slot_of_resource[i], -1);
        }
}

INSTANTIATE_TEST_SUITE_P(Shipped, EditorGraph, ::testing::Values("forward", "deferred", "forward-fxaa", "deferred-fxaa", "debug"),
                         [](const auto& test_info) {
                             std::string name = test_info.param;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(EditorGraph, OutlineSwitchedOffIsDroppedNotCopiedAndTheIdPassStillRuns) {
    PassGraph graph = with_editor_passes(shipped("forward"));
    set_passes_enabled(graph, {{std::string(kEditorOutlinePass), false}});
    // A copy of the r32ui IDs onto $output would paint numbers over the picture.
    EXPECT_TRUE(apply_pass_throughs(graph).empty());
    const CompiledPassGraph compiled = compile(graph);
    const auto names = order_names(compiled);
    EXPECT_EQ(position(names, kEditorOutlinePass), static_cast<std::ptrdiff_t>(names.size()));
    EXPECT_LT(position(names, kEditorIdPass), static_cast<std::ptrdiff_t>(names.size())) << "culled without its reader";
    EXPECT_EQ(compiled.disabled, std::vector<std::string>{std::string(kEditorOutlinePass)});
}

TEST(EditorGraph, AddingThemTwiceIsRefusedNamingTheGraphFile) {
    const PassGraph once = with_editor_passes(shipped("forward"));
    try {
        (void)with_editor_passes(once);
        FAIL() << "added twice";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("forward.json"), std::string::npos) << message;
        EXPECT_NE(message.find("already has a resource named 'editor-id'"), std::string::npos) << message;
    }
}

TEST(EditorGraph, R32uiIsAnIntegerColourFormat) {
    EXPECT_EQ(parse_format("r32ui"), Format::r32ui);
    EXPECT_EQ(format_name(Format::r32ui), "r32ui");
    EXPECT_TRUE(is_integer(Format::r32ui));
    EXPECT_FALSE(is_depth(Format::r32ui));
    EXPECT_EQ(bytes_per_pixel(Format::r32ui), 4);
    for (Format f : {Format::rgba8, Format::rgba16f, Format::r8, Format::depth24}) EXPECT_FALSE(is_integer(f));
}

}  // namespace
