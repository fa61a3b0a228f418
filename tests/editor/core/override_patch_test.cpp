// Override edits as JSON Patch (editor/core/override_patch.hpp, issue 13 item 2): setting a
// node's or a placed material's value adds exactly the missing objects in one operation (one
// undo step that restores the file byte for byte), a second edit replaces, "revert" removes the
// key and the objects it leaves empty, a node name holding '/' is written "~1" in the key (and
// "~01" in the pointer), and random sequences of override edits, undos and redos on the
// shipped placements return the file byte for byte.
#include <gtest/gtest.h>

#include <random>

#include "editor/core/command_layer.hpp"
#include "editor/core/edit_history.hpp"
#include "editor/core/override_patch.hpp"
#include "editor/core/scene_document.hpp"
#include "test_support.hpp"

namespace eclat::editor {
namespace {

using test::fresh_dir;
using test::read_file;
using test::write_file;
namespace fs = std::filesystem;

const char* const kScene = R"({
  "materials": {"gold": {"baseColor": [1, 0.8, 0, 1]}},
  "entities": [
    {"name": "lab", "gltf": "lab.glb"},
    {"name": "rock", "scene": "rock.json", "overrides": {"nodes": {"slab": {"visible": false}}}}
  ]
}
)";

struct Doc {
    fs::path dir = fresh_dir();
    fs::path file = dir / "main.json";
    SceneDocument doc;
    EditHistory history;
    explicit Doc(const std::string& text = kScene) : doc((write_file(file, text), SceneDocument::load(file))), history(doc) {}
    void apply(const DocJson& patch) { history.apply(patch, "override"); }
};

TEST(EditorOverrides, AFirstNodeEditAddsOverridesNodesAndTheNodeInOneOperation) {
    Doc d;
    const DocJson patch = set_value_patch(d.doc.value(), "/entities/0",
                                          {"overrides", "nodes", "Cube/Pebble", "transform", "translation"},
                                          DocJson::array({0, 4, 0}));
    ASSERT_EQ(patch.size(), 1u) << patch.dump();
    EXPECT_EQ(patch[0]["op"], "add");
    EXPECT_EQ(patch[0]["path"], "/entities/0/overrides");
    EXPECT_EQ(patch[0]["value"], DocJson::parse(R"({"nodes": {"Cube/Pebble": {"transform": {"translation": [0, 4, 0]}}}})"));
    d.apply(patch);
    // The document has exactly that override and nothing else changed.
    DocJson expected = DocJson::parse(kScene);
    expected["entities"][0]["overrides"] = patch[0]["value"];
    EXPECT_EQ(d.doc.value(), expected);
    EXPECT_EQ(DocJson::parse(d.doc.text()), expected);
    // One undo step restores the file byte for byte.
    d.history.undo();
    EXPECT_EQ(d.doc.text(), kScene);
}

TEST(EditorOverrides, ExistingParentsAreKeptAndAnExistingValueIsReplaced) {
    Doc d;
    const std::vector<std::string> slab = node_override_keys("slab");
    DocJson patch = set_value_patch(d.doc.value(), "/entities/1", {"overrides", "nodes", "slab", "visible"}, true);
    ASSERT_EQ(patch.size(), 1u);
    EXPECT_EQ(patch[0],
              DocJson::parse(R"({"op": "replace", "path": "/entities/1/overrides/nodes/slab/visible", "value": true})"));
    patch = set_value_patch(d.doc.value(), "/entities/1", {"overrides", "nodes", "slab", "material"}, "gold");
    EXPECT_EQ(patch[0], DocJson::parse(R"({"op": "add", "path": "/entities/1/overrides/nodes/slab/material", "value": "gold"})"));
    patch = set_value_patch(d.doc.value(), "/entities/1", {"overrides", "materials", "stone", "phong", "ks"}, 0.5);
    EXPECT_EQ(patch[0],
              DocJson::parse(
                  R"({"op": "add", "path": "/entities/1/overrides/materials", "value": {"stone": {"phong": {"ks": 0.5}}}})"));
    d.apply(patch);
    EXPECT_EQ(d.doc.value()["entities"][1]["overrides"]["materials"], DocJson::parse(R"({"stone": {"phong": {"ks": 0.5}}})"));
    // A value on the way that is no object is replaced by one holding the key.
    Doc odd(R"({"entities": [{"name": "lab", "gltf": "lab.glb", "overrides": {"nodes": null}}]})");
    patch = set_value_patch(odd.doc.value(), "/entities/0", {"overrides", "nodes", "Sphere", "visible"}, false);
    EXPECT_EQ(patch[0],
              DocJson::parse(
                  R"({"op": "replace", "path": "/entities/0/overrides/nodes", "value": {"Sphere": {"visible": false}}})"));
    // A placement that is not in the document is an error, not a patch.
    EXPECT_THROW(set_value_patch(d.doc.value(), "/entities/7", slab, true), Error);
}

TEST(EditorOverrides, RevertRemovesTheKeyAndTheObjectsItLeavesEmpty) {
    Doc d;
    // The only override of the only node: "overrides" goes as a whole.
    DocJson patch = remove_value_patch(d.doc.value(), "/entities/1", {"overrides", "nodes", "slab", "visible"});
    EXPECT_EQ(patch, DocJson::parse(R"([{"op": "remove", "path": "/entities/1/overrides"}])"));
    d.apply(patch);
    EXPECT_FALSE(d.doc.value()["entities"][1].contains("overrides"));
    d.history.undo();
    EXPECT_EQ(d.doc.text(), kScene);
    // With a sibling key, only the key goes; with a sibling node, only the node.
    d.apply(set_value_patch(d.doc.value(), "/entities/1", {"overrides", "nodes", "slab", "material"}, "gold"));
    EXPECT_EQ(remove_value_patch(d.doc.value(), "/entities/1", {"overrides", "nodes", "slab", "visible"}),
              DocJson::parse(R"([{"op": "remove", "path": "/entities/1/overrides/nodes/slab/visible"}])"));
    d.apply(set_value_patch(d.doc.value(), "/entities/1", {"overrides", "nodes", "moss", "visible"}, false));
    EXPECT_EQ(remove_value_patch(d.doc.value(), "/entities/1", {"overrides", "nodes", "moss", "visible"}),
              DocJson::parse(R"([{"op": "remove", "path": "/entities/1/overrides/nodes/moss"}])"));
    // Nothing there: nothing to do.
    EXPECT_TRUE(remove_value_patch(d.doc.value(), "/entities/0", {"overrides", "nodes", "Sphere", "visible"}).empty());
    while (d.history.can_undo()) d.history.undo();
    EXPECT_EQ(d.doc.text(), kScene);
}

TEST(EditorOverrides, ANodeNameWithASlashIsWrittenTilde1) {
    Doc d;
    // The node "a/b" below "slab": its path is "slab/a~1b" (scene format), whose pointer token
    // escapes the '~' and the '/' again.
    d.apply(set_value_patch(d.doc.value(), "/entities/1", node_override_keys("slab/a~1b"), DocJson{{"visible", false}}));
    EXPECT_NE(d.doc.text().find("\"slab/a~1b\": {"), std::string::npos) << d.doc.text();
    EXPECT_TRUE(d.doc.value()["entities"][1]["overrides"]["nodes"].contains("slab/a~1b"));
    std::vector<std::string> keys = node_override_keys("slab/a~1b");
    keys.push_back("visible");
    EXPECT_EQ(remove_value_patch(d.doc.value(), "/entities/1", keys),
              DocJson::parse(R"([{"op": "remove", "path": "/entities/1/overrides/nodes/slab~1a~01b"}])"));
    EXPECT_EQ(split_entity_address("rock/slab/a~1b").entity, "rock");
    EXPECT_EQ(split_entity_address("rock/slab/a~1b").below, "slab/a~1b");
    EXPECT_EQ(split_entity_address("r~1x/slab").entity, "r/x");
    EXPECT_EQ(split_entity_address("rock").below, "");
}

// The history tests' property (undo all == the original bytes, redo all == the edited text) for
// override edits: random sets and reverts of node and material overrides, with undos and redos,
// on every placement of the shipped scenes and of a hand-formatted file.
TEST(EditorOverrides, RandomOverrideEditsUndoToTheOriginalBytes) {
    std::vector<fs::path> files{fs::path(ECLAT_SOURCE_DIR) / "scenes/gltf/blender-lab.json"};
    const fs::path dir = fresh_dir();
    write_file(dir / "main.json", kScene);
    files.push_back(dir / "main.json");
    const std::vector<std::string> nodes{"Cube/Pebble", "Sphere", "slab", "slab/a~1b", "we~0ird"};
    const std::vector<std::vector<std::string>> node_keys{
        {"visible"}, {"material"}, {"transform", "translation"}, {"transform", "rotation"}, {"transform", "scale"}};
    const std::vector<std::vector<std::string>> material_keys{{"baseColor"}, {"phong", "ks"}, {"phong", "kd"}, {"normalScale"}};
    for (const fs::path& file : files) {
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            SCOPED_TRACE(file.string() + " seed " + std::to_string(seed));
            const std::string original = read_file(file);
            SceneDocument doc = SceneDocument::load(file);
            EditHistory history(doc);
            std::mt19937 rng(seed);
            auto below = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
            std::vector<std::string> placements;
            for (std::size_t i = 0; i < doc.value()["entities"].size(); ++i) {
                const DocJson& e = doc.value()["entities"][i];
                if (e.contains("gltf") || e.contains("scene")) placements.push_back("/entities/" + std::to_string(i));
            }
            ASSERT_FALSE(placements.empty());
            for (int step = 0; step < 60; ++step) {
                const std::size_t kind = below(10);
                if (kind == 0 && history.can_undo()) {
                    history.undo();
                } else if (kind == 1 && history.can_redo()) {
                    history.redo();
                } else {
                    const std::string& placement = placements[below(placements.size())];
                    std::vector<std::string> keys;
                    if (below(2) == 0) {
                        keys = node_override_keys(nodes[below(nodes.size())]);
                        const auto& more = node_keys[below(node_keys.size())];
                        keys.insert(keys.end(), more.begin(), more.end());
                    } else {
                        keys = material_override_keys(below(2) ? "Rock" : "stone");
                        const auto& more = material_keys[below(material_keys.size())];
                        keys.insert(keys.end(), more.begin(), more.end());
                    }
                    const DocJson value = keys.back() == "visible"     ? DocJson(below(2) == 0)
                                          : keys.back() == "material"  ? DocJson("gold")
                                          : keys.back() == "baseColor" ? DocJson::array({0.5, 0.25, 1, 1})
                                          : keys.back() == "rotation"  ? DocJson::array({0, 0.6, 0, 0.8})
                                          : keys.size() > 4 || keys.back() == "normalScale"
                                              ? (keys.back() == "translation" || keys.back() == "scale"
                                                     ? DocJson::array({static_cast<int>(below(5)), 0.5, -1})
                                                     : DocJson(0.125 * static_cast<double>(below(8))))
                                              : DocJson(0.25);
                    const DocJson patch = below(3) == 0 ? remove_value_patch(doc.value(), placement, keys)
                                                        : set_value_patch(doc.value(), placement, keys, value);
                    if (patch.empty()) continue;
                    history.apply(patch, "override");
                }
                ASSERT_EQ(DocJson::parse(doc.text()), doc.value()) << doc.text();
            }
            ASSERT_EQ(doc.fallback_count(), 0u) << "a splice had to re-serialise the file";
            const std::string edited = doc.text();
            std::size_t undone = 0;
            while (history.can_undo()) history.undo(), ++undone;
            EXPECT_EQ(doc.text(), original);
            for (std::size_t k = 0; k < undone; ++k) history.redo();
            EXPECT_EQ(doc.text(), edited);
        }
    }
}

}  // namespace
}  // namespace eclat::editor

namespace eclat::editor {
namespace {

// A script's select takes a node address as it is (resolved by the app) and null to clear.
TEST(EditorOverrides, ScriptSelectTakesANodeAddressAndNullClears) {
    const auto steps = parse_script(R"([{"op": "select", "entity": "rock/slab/a~1b"}, {"op": "select", "entity": null}])",
                                    "a.json");
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_EQ(std::get<SelectCommand>(steps[0].command).entity, "rock/slab/a~1b");
    EXPECT_EQ(std::get<SelectCommand>(steps[1].command).entity, "");
    EXPECT_THROW(parse_script(R"([{"op": "select", "entity": ""}])", "a.json"), Error);
}

}  // namespace
}  // namespace eclat::editor
