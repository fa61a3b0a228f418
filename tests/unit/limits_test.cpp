// Resource limits (core/limits.hpp): one test per limit, each refusing an input just above a
// lowered limit with a message that names the limit, its value and how to raise it, then
// loading the same input once the limit is raised (as --limits does). The docs table is the
// code's table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "assets/gltf_asset.hpp"
#include "assets/image.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/json.hpp"
#include "core/limits.hpp"
#include "core/limits_file.hpp"
#include "graph/pass_graph_parse.hpp"

namespace fs = std::filesystem;
using eclat::Json;
using eclat::Limit;

namespace {

// 3 positions (36 bytes), 3 texture coordinates (24), 3 u16 indices (6) + 2 padding: 68 bytes.
const std::string kZeros68 = "data:application/octet-stream;base64," + std::string(91, 'A') + "=";

class Limits : public ::testing::Test {
protected:
    void SetUp() override {
        eclat::reset_limits();
        dir_ = fs::temp_directory_path() / ("eclat-limits-" + std::to_string(::getpid())) /
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        eclat::reset_limits();
        fs::remove_all(dir_);
    }

    // A textured, indexed triangle; `edit` adds what a test needs.
    fs::path write_gltf(const std::function<void(Json&)>& edit = {}) {
        Json doc = Json::parse(R"({
          "asset": {"version": "2.0"},
          "buffers": [{"byteLength": 68}],
          "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                          {"buffer": 0, "byteOffset": 60, "byteLength": 6}],
          "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 0]},
                        {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                        {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2}]}],
          "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
        doc["buffers"][0]["uri"] = kZeros68;
        if (edit) edit(doc);
        const fs::path path = dir_ / "m.gltf";
        std::ofstream(path) << doc.dump(1);
        return path;
    }

    // Refused while `limit` is `low` (message names it), loads once it is back to its default.
    template <typename Load>
    void expect_limit(Limit limit, std::uint64_t low, const std::string& pointer, Load load) {
        const std::string name = eclat::limit_row(limit).name;
        eclat::set_limit(limit, low);
        try {
            load();
            ADD_FAILURE() << name << " = " << low << " should refuse the input";
        } catch (const eclat::Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("the limit " + name + " = " + std::to_string(low) + " (--limits FILE raises it; docs/limits.md)"),
                      std::string::npos)
                << what;
            if (!pointer.empty()) {
                EXPECT_EQ(e.where().pointer, pointer) << what;
            }
        }
        eclat::set_limit(limit, eclat::limit_row(limit).default_value);
        EXPECT_NO_THROW(load()) << name << " at its default";
    }

    fs::path dir_;
};

TEST_F(Limits, TableIsInLimitOrderWithUniqueNames) {
    const auto& table = eclat::limit_table();
    std::set<std::string> names;
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_EQ(static_cast<std::size_t>(table[i].limit), i) << table[i].name;
        EXPECT_TRUE(names.insert(table[i].name).second) << table[i].name;
        EXPECT_GE(table[i].default_value, 1u);
    }
}

TEST_F(Limits, DocsHoldTheTable) {
    const std::string docs = eclat::read_text_file(fs::path(ECLAT_SOURCE_DIR) / "docs" / "limits.md");
    EXPECT_NE(docs.find(eclat::limits_markdown()), std::string::npos) << "docs/limits.md should contain, verbatim:\n"
                                                                      << eclat::limits_markdown();
}

TEST_F(Limits, FileBytes) {
    std::ofstream(dir_ / "a.json") << std::string(100, ' ') << "{}";
    expect_limit(Limit::file_bytes, 50, "", [&] { eclat::JsonDocument::load(dir_ / "a.json"); });
}

TEST_F(Limits, FileBytesOfAnImageFile) {
    eclat::save_image_rgba8(dir_ / "a.png", 4, 4, std::vector<std::uint8_t>(64, 100));
    expect_limit(Limit::file_bytes, 10, "", [&] { eclat::load_image(dir_ / "a.png"); });
}

TEST_F(Limits, JsonDepth) {
    const fs::path file = write_gltf([](Json& d) { d["nodes"][0]["extras"] = Json::parse(R"({"a": [[[[1]]]]})"); });
    expect_limit(Limit::json_depth, 4, "", [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, ImageEdge) {
    eclat::save_image_rgba8(dir_ / "a.png", 8, 4, std::vector<std::uint8_t>(128, 100));
    expect_limit(Limit::image_edge, 7, "", [&] { eclat::load_image(dir_ / "a.png"); });
}

TEST_F(Limits, ImageBytes) {
    eclat::save_image_rgba8(dir_ / "a.png", 8, 4, std::vector<std::uint8_t>(128, 100));  // 128 bytes decoded
    expect_limit(Limit::image_bytes, 127, "", [&] { eclat::load_image(dir_ / "a.png"); });
}

TEST_F(Limits, ImagesPerGltf) {
    eclat::save_image_rgba8(dir_ / "a.png", 2, 2, std::vector<std::uint8_t>(16, 100));
    const fs::path file = write_gltf([](Json& d) { d["images"] = Json::parse(R"([{"uri": "a.png"}, {"uri": "a.png"}])"); });
    expect_limit(Limit::images, 1, "/images", [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, AccessorElements) {
    const fs::path file = write_gltf();
    expect_limit(Limit::accessor_elements, 2, "/accessors/0/count", [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, Vertices) {
    const fs::path file = write_gltf();
    expect_limit(Limit::vertices, 2, "/meshes/0/primitives/0/attributes/POSITION", [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, Indices) {
    const fs::path file = write_gltf();
    expect_limit(Limit::indices, 2, "/meshes/0/primitives/0/indices", [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, Instances) {
    const fs::path file = write_gltf([](Json& d) {
        d["extensionsUsed"] = Json::array({"EXT_mesh_gpu_instancing"});
        d["nodes"][0]["extensions"] = Json::parse(R"({"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": 0}}})");
    });
    expect_limit(Limit::instances, 2, "/nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/TRANSLATION",
                 [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, Joints) {
    const fs::path file = write_gltf([](Json& d) {
        d["nodes"].push_back(Json::object());
        d["nodes"].push_back(Json::object());
        d["skins"] = Json::parse(R"([{"joints": [1, 2]}])");
    });
    expect_limit(Limit::joints, 1, "/skins/0/joints", [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, MorphTargets) {
    const fs::path file = write_gltf(
        [](Json& d) { d["meshes"][0]["primitives"][0]["targets"] = Json::parse(R"([{"POSITION": 0}, {"POSITION": 0}])"); });
    expect_limit(Limit::morph_targets, 1, "/meshes/0/primitives/0/targets", [&] { eclat::load_gltf(file); });
}

TEST_F(Limits, PassesAcrossIncludes) {
    std::ofstream(dir_ / "part.json")
        << R"({"passes": [{"name": "a", "type": "fullscreen", "program": "p", "color": ["$output"]}]})";
    std::ofstream(dir_ / "graph.json") << R"({"include": ["part.json"],
      "programs": {"p": {"vertex": "fullscreen.vert", "fragment": "tonemap.frag"}},
      "passes": [{"name": "b", "type": "fullscreen", "program": "p", "color": ["$output"]}]})";
    expect_limit(Limit::passes, 1, "/passes", [&] { eclat::load_pass_graph(dir_ / "graph.json"); });
}

TEST_F(Limits, Resources) {
    std::ofstream(dir_ / "graph.json") << R"({"resources": {"a": {"format": "rgba8"}, "b": {"format": "rgba8"}}, "passes": []})";
    expect_limit(Limit::resources, 1, "/resources", [&] { eclat::load_pass_graph(dir_ / "graph.json"); });
}

TEST_F(Limits, TessellationLevelIsTheShadersClampAndStopsAtGlsGuarantee) {
    EXPECT_EQ(eclat::limit_row(Limit::tessellation_level).default_value, 64u) << "phong.tesc's clamp before the limit";
    EXPECT_EQ(eclat::limit_ceiling(Limit::tessellation_level), 64u);
    EXPECT_EQ(eclat::limit_ceiling(Limit::vertices), UINT64_MAX) << "only the GL-bound limit has a ceiling";
    std::ofstream(dir_ / "low.json") << R"({"tessellation_level": 4})";
    eclat::load_limits(dir_ / "low.json");
    EXPECT_EQ(eclat::limit(Limit::tessellation_level), 4u);
    std::ofstream(dir_ / "max.json") << R"({"tessellation_level": 64})";
    eclat::load_limits(dir_ / "max.json");
    EXPECT_EQ(eclat::limit(Limit::tessellation_level), 64u);
    std::ofstream(dir_ / "high.json") << "{\n  \"tessellation_level\": 65\n}";
    try {
        eclat::load_limits(dir_ / "high.json");
        ADD_FAILURE() << "a level above 64 must be refused";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir_ / "high.json").string() +
                      ":2:25: /tessellation_level: expected at most 64 for tessellation_level (tessellation level of a "
                      "displaced patch edge (at most 64, GL_MAX_TESS_GEN_LEVEL)), found 65");
    }
    EXPECT_EQ(eclat::limit(Limit::tessellation_level), 64u) << "nothing changes on error";
}

TEST_F(Limits, LimitsFileSetsKnownNamesAndRefusesOthers) {
    std::ofstream(dir_ / "ok.json") << R"({"image_edge": 32768, "passes": 1000})";
    eclat::load_limits(dir_ / "ok.json");
    EXPECT_EQ(eclat::limit(Limit::image_edge), 32768u);
    EXPECT_EQ(eclat::limit(Limit::passes), 1000u);
    std::ofstream(dir_ / "typo.json") << "{\n  \"vertices\": 5,\n  \"image_edges\": 5\n}";
    try {
        eclat::load_limits(dir_ / "typo.json");
        ADD_FAILURE() << "an unknown name must be refused";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(std::string(e.what()), (dir_ / "typo.json").string() +
                                             ":3:18: /image_edges: unknown limit 'image_edges' (did you mean 'image_edge'?) "
                                             "(docs/limits.md lists them)");
    }
    EXPECT_EQ(eclat::limit(Limit::vertices), eclat::limit_row(Limit::vertices).default_value) << "nothing changes on error";
    std::ofstream(dir_ / "bad.json") << R"({"indices": -1})";
    EXPECT_THROW(eclat::load_limits(dir_ / "bad.json"), eclat::Error);
    std::ofstream(dir_ / "zero.json") << R"({"indices": 0})";
    EXPECT_THROW(eclat::load_limits(dir_ / "zero.json"), eclat::Error);
}

}  // namespace
