// The files live reload watches for a pipeline: the shipped forward.json, its includes, and the
// shaders its programs compile with their #includes (read from the files themselves).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "graph/pass_graph_parse.hpp"
#include "render/pipeline_dependencies.hpp"

namespace fs = std::filesystem;

TEST(PipelineDependencies, ForwardListsItsIncludesShadersAndShaderIncludes) {
    const fs::path root = fs::absolute(ECLAT_SOURCE_DIR).lexically_normal();
    std::vector<fs::path> deps = eclat::pipeline_dependencies(eclat::load_pass_graph(root / "scenes/pipelines/forward.json"));
    auto has = [&](const char* relative) { return std::find(deps.begin(), deps.end(), root / relative) != deps.end(); };
    EXPECT_TRUE(has("scenes/pipelines/forward.json"));
    EXPECT_TRUE(has("scenes/pipelines/parts/forward-scene.json"));
    EXPECT_TRUE(has("scenes/pipelines/parts/shadow.json"));  // included by forward-scene.json
    EXPECT_TRUE(has("scenes/pipelines/parts/tonemap.json"));
    for (const char* shader : {"phong.vert", "phong.tesc", "phong.tese", "phong.frag", "shadow.frag", "tbn.vert", "tbn.geom",
                               "tbn.frag", "fullscreen.vert", "tonemap.frag"})
        EXPECT_TRUE(has((std::string("shaders/") + shader).c_str())) << shader;
    EXPECT_TRUE(has("shaders/include/interface.glsl"));
    EXPECT_TRUE(has("shaders/include/lighting.glsl"));  // included by phong.frag
    EXPECT_TRUE(has("shaders/include/color.glsl"));     // included by tonemap.frag
    EXPECT_FALSE(has("shaders/fxaa.frag")) << "a shader no program of forward.json uses";
    std::vector<fs::path> sorted = deps;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "each file once";
}
