// What a save writes: unchanged = the file byte for byte; one edit = the smallest line diff JSON
// allows; new values laid out in the file's own style; the re-serialising fallback for layouts
// the splices do not handle, which still undoes byte for byte.
#include <gtest/gtest.h>

#include "editor/core/edit_history.hpp"
#include "editor/core/json_style.hpp"
#include "editor/core/scene_document.hpp"
#include "test_support.hpp"

namespace eclat::editor {
namespace {

using test::diff_lines;
using test::fresh_dir;
using test::read_file;
namespace fs = std::filesystem;

fs::path showcase_copy() {
    fs::path file = fresh_dir() / "showcase.json";
    fs::copy_file(fs::path(ECLAT_SOURCE_DIR) / "scenes/showcase.json", file);
    return file;
}

TEST(EditorSave, LoadThenSaveUnchangedIsByteIdentical) {
    for (const char* name : {"scenes/showcase.json", "scenes/lab/shadows.json", "scenes/pipelines/debug.json"}) {
        fs::path file = fresh_dir() / "scene.json";
        fs::copy_file(fs::path(ECLAT_SOURCE_DIR) / name, file, fs::copy_options::overwrite_existing);
        const std::string before = read_file(file);
        SceneDocument doc = SceneDocument::load(file);
        doc.save();
        EXPECT_EQ(read_file(file), before) << name;
    }
}

TEST(EditorSave, ReplacingANumberChangesExactlyThatLine) {
    fs::path file = showcase_copy();
    const std::string before = read_file(file);
    SceneDocument doc = SceneDocument::load(file);
    doc.apply(DocJson::parse(R"([{"op": "replace", "path": "/materials/jade/phong/ks", "value": 0.05}])"));
    doc.save();
    auto d = diff_lines(before, read_file(file));
    ASSERT_EQ(d.removed.size(), 1u);
    ASSERT_EQ(d.added.size(), 1u);
    EXPECT_EQ(
        d.removed[0],
        R"(    "jade": {"baseColor": [0.15, 0.55, 0.35, 1.0], "phong": {"ka": 0.12, "kd": 0.75, "ks": 0.6, "shininess": 48}})");
    EXPECT_EQ(
        d.added[0],
        R"(    "jade": {"baseColor": [0.15, 0.55, 0.35, 1.0], "phong": {"ka": 0.12, "kd": 0.75, "ks": 0.05, "shininess": 48}})");
}

TEST(EditorSave, AddingAMaterialAddsItsLinesAndTheCommaBeforeIt) {
    fs::path file = showcase_copy();
    const std::string before = read_file(file);
    SceneDocument doc = SceneDocument::load(file);
    doc.apply(DocJson::parse(R"([{"op": "add", "path": "/materials/gold",
        "value": {"baseColor": [1.0, 0.8, 0.3, 1.0], "phong": {"ka": 0.1, "kd": 0.7, "ks": 0.9, "shininess": 80}}}])"));
    doc.save();
    auto d = diff_lines(before, read_file(file));
    // JSON has no trailing commas, so the member before the new one gains one: that line is the
    // only one changed; everything else is added.
    const std::string jade =
        R"(    "jade": {"baseColor": [0.15, 0.55, 0.35, 1.0], "phong": {"ka": 0.12, "kd": 0.75, "ks": 0.6, "shininess": 48}})";
    ASSERT_EQ(d.removed, std::vector<std::string>{jade});
    ASSERT_EQ(d.added.size(), 2u);
    EXPECT_EQ(d.added[0], jade + ",");
    // Laid out as the file writes materials: one line at the members' indent, inline arrays.
    EXPECT_EQ(d.added[1],
              R"(    "gold": {"baseColor": [1.0, 0.8, 0.3, 1.0], "phong": {"ka": 0.1, "kd": 0.7, "ks": 0.9, "shininess": 80}})");
}

TEST(EditorSave, RemovingAnEntityOnlyRemovesItsLines) {
    fs::path file = showcase_copy();
    const std::string before = read_file(file);
    SceneDocument doc = SceneDocument::load(file);
    ASSERT_EQ(doc.value()["entities"][2]["name"], "plinth");
    doc.apply(DocJson::parse(R"([{"op": "remove", "path": "/entities/2"}])"));
    doc.save();
    auto d = diff_lines(before, read_file(file));
    EXPECT_TRUE(d.added.empty());
    ASSERT_EQ(d.removed.size(), 6u);  // the plinth and its child orb, as written over 6 lines
    EXPECT_EQ(d.removed[0], R"(    {"name": "plinth", "mesh": {"shape": "cube", "size": 0.8}, "material": "lacquer",)");
    EXPECT_EQ(d.removed[5], "     ]},");
}

TEST(EditorSave, RemovingTheLastEntityTakesTheCommaBeforeIt) {
    fs::path file = showcase_copy();
    const std::string before = read_file(file);
    SceneDocument doc = SceneDocument::load(file);
    doc.apply(DocJson::parse(R"([{"op": "remove", "path": "/entities/5"}])"));
    auto d = diff_lines(before, doc.text());
    ASSERT_EQ(d.added.size(), 1u);
    EXPECT_EQ(d.added[0] + ",", d.removed[0]);  // the sun's line, its comma gone
    EXPECT_EQ(d.removed.size(), 3u);            // ... and the fill light's two lines
}

TEST(EditorStyle, DetectsTheFileLayout) {
    JsonStyle showcase = detect_style(read_file(fs::path(ECLAT_SOURCE_DIR) / "scenes/showcase.json"));
    EXPECT_EQ(showcase.indent, "  ");
    EXPECT_EQ(showcase.colon, ": ");
    EXPECT_EQ(showcase.comma, ", ");
    EXPECT_TRUE(showcase.inline_scalar_arrays);
    EXPECT_TRUE(showcase.inline_containers);
    JsonStyle dumped = detect_style(DocJson::parse(R"({"a": {"b": [1, 2], "c": {"d": 1}}})").dump(4) + "\n");
    EXPECT_EQ(dumped.indent, "    ");
    EXPECT_FALSE(dumped.inline_scalar_arrays);
    EXPECT_FALSE(dumped.inline_containers);
    JsonStyle tabs = detect_style("{\n\t\"a\": [\n\t\t1\n\t]\n}");
    EXPECT_EQ(tabs.indent, "\t");
    JsonStyle tight = detect_style(R"({"a":[1,2],"b":{"c":1}})");
    EXPECT_EQ(tight.colon, ":");
    EXPECT_EQ(tight.comma, ",");
    EXPECT_FALSE(tight.final_newline);
}

TEST(EditorStyle, NewValuesFollowAnExpandedFile) {
    const std::string text = DocJson::parse(R"({"materials": {"a": {"ks": 1}}, "list": [1, 2]})").dump(4) + "\n";
    SceneDocument doc = SceneDocument::from_text(text, "expanded.json");
    doc.apply(DocJson::parse(R"([{"op": "add", "path": "/materials/b", "value": {"ks": 2, "color": [1, 0]}}])"));
    EXPECT_EQ(doc.text(), R"({
    "materials": {
        "a": {
            "ks": 1
        },
        "b": {
            "ks": 2,
            "color": [
                1,
                0
            ]
        }
    },
    "list": [
        1,
        2
    ]
}
)");
    doc.apply(DocJson::parse(R"([{"op": "add", "path": "/list/1", "value": 7}])"));
    EXPECT_NE(doc.text().find("        1,\n        7,\n        2\n"), std::string::npos) << doc.text();
}

TEST(EditorStyle, MembersSideBySideContinueTheLineOrWrapUnderTheFirst) {
    // The description's line sets the width lines are kept within (its length, 114).
    const std::string head = "{\"description\": \"" + std::string(96, 'd') + "\",\n \"entities\": [\n";
    SceneDocument doc = SceneDocument::from_text(head + "  {\"name\": \"a\", \"material\": \"m\"}\n]}\n", "wrap.json");
    doc.apply(DocJson::parse(R"([{"op": "add", "path": "/entities/0/visible", "value": false}])"));
    EXPECT_EQ(doc.text(), head + "  {\"name\": \"a\", \"material\": \"m\", \"visible\": false}\n]}\n");
    doc.apply(DocJson::parse(R"([{"op": "add", "path": "/entities/0/transform",
        "value": {"translation": [1.25, 2.5, 3.75], "rotationEuler": [90, 45, 30], "scale": [2, 2, 2]}}])"));
    EXPECT_EQ(doc.text(), head +
                              "  {\"name\": \"a\", \"material\": \"m\", \"visible\": false,\n"
                              "   \"transform\": {\"translation\": [1.25, 2.5, 3.75], \"rotationEuler\": [90, 45, 30], "
                              "\"scale\": [2, 2, 2]}}\n]}\n");
}

TEST(EditorStyle, CrlfFilesGetCrlfLines) {
    SceneDocument doc = SceneDocument::from_text("{\r\n  \"a\": 1\r\n}\r\n", "crlf.json");
    doc.apply(DocJson::parse(R"([{"op": "add", "path": "/b", "value": 2}])"));
    EXPECT_EQ(doc.text(), "{\r\n  \"a\": 1,\r\n  \"b\": 2\r\n}\r\n");
}

TEST(EditorFallback, ALayoutTheSplicesMissIsReserialisedAndStillUndoesByteForByte) {
    // Duplicate keys: the parser keeps the last "a", so removing it leaves the first one in the
    // text, which no longer parses to the patched value: the document is laid out afresh.
    const std::string text = "{\n  \"a\": 1,\n  \"b\": [1, 2],\n  \"a\": 2\n}\n";
    SceneDocument doc = SceneDocument::from_text(text, "dupes.json");
    EditHistory history(doc);
    history.apply(DocJson::parse(R"([{"op": "remove", "path": "/a"}])"));
    EXPECT_EQ(doc.fallback_count(), 1u);
    EXPECT_EQ(doc.text(), "{\n  \"b\": [1, 2]\n}\n");
    EXPECT_EQ(DocJson::parse(doc.text()), doc.value());
    history.undo();
    EXPECT_EQ(doc.text(), text);
    history.redo();
    EXPECT_EQ(doc.text(), "{\n  \"b\": [1, 2]\n}\n");
    // Editing goes on normally after a fallback.
    history.apply(DocJson::parse(R"([{"op": "replace", "path": "/b/0", "value": 5}])"));
    EXPECT_EQ(doc.text(), "{\n  \"b\": [5, 2]\n}\n");
    EXPECT_EQ(doc.fallback_count(), 1u);
}

TEST(EditorPatch, AFailingOperationLeavesTheDocumentUnchanged) {
    SceneDocument doc = SceneDocument::from_text("{\"a\": [1, 2], \"b\": {}}\n", "x.json");
    try {
        doc.apply(DocJson::parse(R"([{"op": "replace", "path": "/a/0", "value": 9},
                                      {"op": "remove", "path": "/materials/nope"}])"));
        FAIL() << "no error";
    } catch (const PatchError& e) {
        EXPECT_EQ(e.index(), 1u);
        EXPECT_EQ(e.member(), "path");
        EXPECT_EQ(e.pointer(), "/materials/nope");
        EXPECT_EQ(std::string(e.what()), "/1/path: /materials does not exist");
    }
    EXPECT_EQ(doc.text(), "{\"a\": [1, 2], \"b\": {}}\n");
}

TEST(EditorPatch, MessagesNameWhatIsWrong) {
    SceneDocument doc = SceneDocument::from_text(R"({"a": [1, 2], "s": "x"})", "x.json");
    auto message = [&](const char* patch) {
        try {
            doc.apply(DocJson::parse(patch));
        } catch (const PatchError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(R"([{"op": "add", "path": "/a/5", "value": 0}])"),
              "/0/path: cannot add /a/5: index 5 is past the end of /a (2 elements)");
    EXPECT_EQ(message(R"([{"op": "remove", "path": "/a/x"}])"), "/0/path: /a/x does not exist: 'x' is not an array index");
    EXPECT_EQ(message(R"([{"op": "replace", "path": "/s/t", "value": 0}])"),
              "/0/path: /s/t does not exist: /s is a string, not an object or array");
    EXPECT_EQ(message(R"([{"op": "move", "from": "/a", "path": "/a/0"}])"), "/0/path: cannot move /a into itself");
    EXPECT_EQ(message(R"([{"op": "test", "path": "/s", "value": "y"}])"), "/0/value: test failed: /s is \"x\", not \"y\"");
    EXPECT_EQ(message(R"([{"op": "replace", "path": "a"}])"),
              "/0/path: 'a' is not a JSON pointer (it must be empty or start with '/')");
    EXPECT_EQ(message(R"([{"op": "add", "path": "/a/-"}])"), "/0/value: missing required member 'value'");
    EXPECT_EQ(doc.text(), R"({"a": [1, 2], "s": "x"})");
}

TEST(EditorPatch, InverseRestoresMemberOrderAndTextAfterRemovingAMiddleMember) {
    const std::string text = "{\n  \"a\": 1,\n  \"b\": {\"x\": [1, 2]},\n  \"c\": 3\n}\n";
    SceneDocument doc = SceneDocument::from_text(text, "x.json");
    DocJson inverse = doc.apply(DocJson::parse(R"([{"op": "remove", "path": "/b"}])"));
    EXPECT_EQ(doc.text(), "{\n  \"a\": 1,\n  \"c\": 3\n}\n");
    EXPECT_EQ(without_text_hints(inverse), DocJson::parse(R"([{"op": "add", "path": "/b", "value": {"x": [1, 2]}}])"));
    doc.apply(inverse);
    EXPECT_EQ(doc.text(), text);
    EXPECT_EQ(doc.value().begin().key(), "a");
    EXPECT_EQ(std::next(doc.value().begin()).key(), "b");  // back in its place, not appended
    // The same inverse without its spans still restores the value (b then goes last).
    SceneDocument plain = SceneDocument::from_text(text, "x.json");
    plain.apply(DocJson::parse(R"([{"op": "remove", "path": "/b"}])"));
    plain.apply(without_text_hints(inverse));
    EXPECT_EQ(plain.text(), "{\n  \"a\": 1,\n  \"c\": 3,\n  \"b\": {\"x\": [1, 2]}\n}\n");
}

}  // namespace
}  // namespace eclat::editor
