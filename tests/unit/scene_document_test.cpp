// load_scene(const JsonDocument&): the editor's unsaved text becomes the same Scene the file
// would (entities by path, transforms, materials, lights, cameras, images, dependencies); the
// text wins over what is on disk; paths resolve relative to the document's file; errors name
// that file with line:col and the JSON pointer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/file_io.hpp"
#include "core/json.hpp"
#include "core/transform.hpp"
#include "scene/node_paths.hpp"
#include "scene/scene_loader.hpp"

namespace fs = std::filesystem;
using eclat::Entity;
using eclat::JsonDocument;
using eclat::Scene;

namespace {

// Every named entity by its scoped path, with what the renderer would draw for it.
struct EntitySummary {
    glm::mat4 world{1.0f};
    int material = -1;
    int mesh = -1;
    bool light = false;
};

std::map<std::string, EntitySummary> summary(const Scene& scene) {
    std::map<std::string, EntitySummary> out;
    scene.world.view<eclat::Name>().each([&](Entity e, const eclat::Name&) {
        EntitySummary s;
        if (const auto* w = scene.world.try_get<eclat::WorldTransform>(e)) s.world = w->matrix;
        if (const auto* r = scene.world.try_get<eclat::MeshRenderer>(e)) {
            s.material = static_cast<int>(r->material);
            s.mesh = static_cast<int>(r->mesh);
        }
        s.light = scene.world.has<eclat::Light>(e);
        out[eclat::entity_path(scene.world, e)] = s;
    });
    return out;
}

void expect_same_scene(const Scene& a, const Scene& b, const std::string& what) {
    EXPECT_EQ(a.world.alive(), b.world.alive()) << what;
    const auto sa = summary(a), sb = summary(b);
    ASSERT_EQ(sa.size(), sb.size()) << what;
    for (const auto& [path, s] : sa) {
        auto found = sb.find(path);
        ASSERT_NE(found, sb.end()) << what << ": " << path;
        EXPECT_EQ(s.world, found->second.world) << what << ": " << path;
        EXPECT_EQ(s.material, found->second.material) << what << ": " << path;
        EXPECT_EQ(s.mesh, found->second.mesh) << what << ": " << path;
        EXPECT_EQ(s.light, found->second.light) << what << ": " << path;
    }
    ASSERT_EQ(a.materials.size(), b.materials.size()) << what;
    for (std::size_t i = 0; i < a.materials.size(); ++i) {
        EXPECT_EQ(a.materials[i].name, b.materials[i].name) << what << ": material " << i;
        EXPECT_EQ(a.materials[i].base_color, b.materials[i].base_color) << what << ": " << a.materials[i].name;
        EXPECT_EQ(a.materials[i].phong.ks, b.materials[i].phong.ks) << what << ": " << a.materials[i].name;
        EXPECT_EQ(a.materials[i].phong.shininess, b.materials[i].phong.shininess) << what << ": " << a.materials[i].name;
    }
    EXPECT_EQ(a.meshes.size(), b.meshes.size()) << what;
    EXPECT_EQ(a.images.size(), b.images.size()) << what;
    EXPECT_EQ(a.pipeline, b.pipeline) << what;
    EXPECT_EQ(a.camera.position, b.camera.position) << what;
    EXPECT_EQ(a.file, b.file) << what;
    EXPECT_EQ(a.dependencies, b.dependencies) << what;
}

class SceneFromDocument : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneFromDocument, ShippedSceneLoadsTheSameFromItsTextAsFromTheFile) {
    const fs::path file = fs::path(ECLAT_SOURCE_DIR) / "scenes" / GetParam();
    const Scene from_file = eclat::load_scene(file);
    const Scene from_text = eclat::load_scene(JsonDocument::parse(eclat::read_text_file(file), file.string()));
    EXPECT_GT(from_file.world.alive(), 0u);
    expect_same_scene(from_file, from_text, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneFromDocument,
                         ::testing::Values("showcase.json", "lab/phong.json", "lab/all-maps.json", "lab/shadows.json",
                                           "gltf/blender-lab.json"),
                         [](const auto& test_info) {
                             std::string name = test_info.param;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

class SceneDocumentFiles : public ::testing::Test {
protected:
    SceneDocumentFiles() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / (std::string("eclat_scene_document_") + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "parts");
    }
    fs::path write(const std::string& name, const std::string& text) {
        fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    fs::path dir_;
};

constexpr const char* kOnDisk = R"({
  "include": ["parts/materials.json"],
  "entities": [
    {"name": "ball", "mesh": {"shape": "uvsphere"}, "material": "jade"}
  ]
})";

TEST_F(SceneDocumentFiles, UnsavedTextWinsOverTheFileAndIncludesResolveBesideTheDocument) {
    write("parts/materials.json", R"({"materials": {"jade": {"phong": {"ks": 0.1}}}})");
    const fs::path scene = write("scene.json", kOnDisk);
    // The editor's buffer: one value changed and one entity added, neither saved.
    const std::string edited = R"({
  "include": ["parts/materials.json"],
  "materials": {"jade": {"phong": {"ks": 0.05}}},
  "entities": [
    {"name": "ball", "mesh": {"shape": "uvsphere"}, "material": "jade"},
    {"name": "box", "mesh": {"shape": "cube"}, "material": "jade", "transform": {"translation": [2, 0, 0]}}
  ]
})";
    const Scene s = eclat::load_scene(JsonDocument::parse(edited, scene.string()));
    const auto entities = summary(s);
    ASSERT_EQ(entities.size(), 2u);
    ASSERT_TRUE(entities.count("box"));
    EXPECT_EQ(glm::vec3(entities.at("box").world[3]), glm::vec3(2, 0, 0));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_FLOAT_EQ(s.materials[0].phong.ks, 0.05f);
    EXPECT_EQ(s.file, scene);
    // The include was found beside scene.json and is watched like any include.
    ASSERT_EQ(s.dependencies.size(), 1u);
    EXPECT_EQ(s.dependencies[0].filename(), "materials.json");

    // The file on disk is untouched and still says what it said.
    const Scene disk = eclat::load_scene(scene);
    EXPECT_EQ(summary(disk).size(), 1u);
    EXPECT_FLOAT_EQ(disk.materials[0].phong.ks, 0.1f);
}

TEST_F(SceneDocumentFiles, ErrorsNameTheDocumentsFileWithLineColumnAndPointer) {
    const fs::path scene = dir_ / "unsaved.json";  // need not exist: nothing reads it
    const std::string text = "{\n  \"entities\": [\n    {\"name\": \"ball\", \"mesh\": {\"shape\": \"uvspere\"}}\n  ]\n}\n";
    try {
        (void)eclat::load_scene(JsonDocument::parse(text, scene.string()));
        FAIL() << "an unknown shape loaded";
    } catch (const eclat::Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(scene.string() + ":3:", 0), 0u) << message;
        EXPECT_NE(message.find("/entities/0/mesh/shape"), std::string::npos) << message;
        EXPECT_NE(message.find("uvsphere"), std::string::npos) << "did you mean: " << message;
    }
    // A missing include is named relative to the document's folder.
    try {
        (void)eclat::load_scene(JsonDocument::parse(R"({"include": ["parts/nope.json"]})", scene.string()));
        FAIL() << "a missing include loaded";
    } catch (const eclat::Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(scene.string() + ":1:", 0), 0u) << message;
        EXPECT_NE(message.find((dir_ / "parts/nope.json").string()), std::string::npos) << message;
    }
}

}  // namespace
