// Scripts: a JSON array of commands parsed into steps, and every way a script can be wrong
// reported with the script's file, line:col, the pointer of the member at fault and what is wrong.
#include <gtest/gtest.h>

#include "editor/core/script.hpp"
#include "test_support.hpp"

namespace eclat::editor {
namespace {

std::string error_of(const std::string& text) {
    try {
        parse_script(text, "actions.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(EditorScript, ParsesEveryKindOfCommand) {
    const std::string text = R"([
  {"op": "replace", "path": "/materials/jade/phong/ks", "value": 0.05},
  {"op": "add", "path": "/materials/gold", "value": {"kd": 0.7, "baseColor": [1, 0.8, 0.3, 1]}},
  {"op": "move", "from": "/entities/0", "path": "/entities/-"},
  {"op": "select", "entity": "orb"},
  {"op": "undo"},
  {"op": "redo"},
  {"op": "view", "mode": "normal"},
  {"op": "frames", "count": 3},
  {"op": "save", "file": "out.json"},
  {"op": "save"}
])";
    auto steps = parse_script(text, "actions.json");
    ASSERT_EQ(steps.size(), 10u);
    const auto& replace = std::get<PatchCommand>(steps[0].command);
    EXPECT_EQ(replace.operation["value"], 0.05);
    // A patch value keeps the script's key order (it is written into the scene in that order).
    const auto& add = std::get<PatchCommand>(steps[1].command);
    EXPECT_EQ(add.operation["value"].begin().key(), "kd");
    EXPECT_EQ(std::get<PatchCommand>(steps[2].command).operation["from"], "/entities/0");
    EXPECT_EQ(std::get<SelectCommand>(steps[3].command).entity, "orb");
    EXPECT_TRUE(std::holds_alternative<UndoCommand>(steps[4].command));
    EXPECT_TRUE(std::holds_alternative<RedoCommand>(steps[5].command));
    EXPECT_EQ(std::get<ViewCommand>(steps[6].command).mode, "normal");
    EXPECT_EQ(std::get<FramesCommand>(steps[7].command).count, 3);
    EXPECT_EQ(std::get<SaveCommand>(steps[8].command).file, std::filesystem::path("out.json"));
    EXPECT_FALSE(std::get<SaveCommand>(steps[9].command).file.has_value());
    EXPECT_EQ(steps[4].index, 4u);
    EXPECT_EQ(steps[4].pointer, "/4");
    EXPECT_EQ(steps[4].where.file, "actions.json");
    EXPECT_EQ(steps[4].where.line, 6);
    EXPECT_EQ(steps[4].where.column, 3);
}

TEST(EditorScript, UnknownOpSuggestsTheNearestOne) {
    EXPECT_EQ(error_of("[\n  {\"op\": \"undo\"},\n  {\"op\": \"replase\", \"path\": \"/a\", \"value\": 1}\n]"),
              "actions.json:3:10: /1/op: unknown op 'replase' (did you mean 'replace'?); the ops are add, remove, replace, "
              "move, copy, test, select, undo, redo, view, frames, save, mouse, drag, key, wait");
    EXPECT_EQ(error_of(R"([{"op": "frobnicate"}])"),
              "actions.json:1:9: /0/op: unknown op 'frobnicate'; the ops are add, remove, replace, move, copy, test, select, "
              "undo, redo, view, frames, save, mouse, drag, key, wait");
}

// The input ops: defaults, both ways of saying where, and each bad member named by its pointer.
TEST(EditorScript, InputOpsParseWithDefaultsAndNameTheirErrors) {
    const auto steps = eclat::editor::parse_script(R"([{"op": "mouse", "panel": "viewport", "x": 3, "y": 4},
        {"op": "drag", "widget": "field:/a", "dx": -5}, {"op": "key", "key": "Z", "mods": ["ctrl", "shift"]},
        {"op": "wait"}])",
                                                   "actions.json");
    ASSERT_EQ(steps.size(), 4u);
    const auto& mouse = std::get<eclat::editor::MouseCommand>(steps[0].command);
    EXPECT_EQ(mouse.action, "click");
    EXPECT_EQ(mouse.button, eclat::editor::MouseButton::left);
    EXPECT_EQ(mouse.at.panel, "viewport");
    EXPECT_EQ(mouse.at.x, 3);
    EXPECT_EQ(mouse.at.y, 4);
    const auto& drag = std::get<eclat::editor::DragCommand>(steps[1].command);
    EXPECT_EQ(drag.from.widget, "field:/a");
    EXPECT_EQ(drag.dx, -5);
    EXPECT_EQ(drag.dy, 0);
    EXPECT_EQ(drag.steps, 10);
    const auto& key = std::get<eclat::editor::KeyCommand>(steps[2].command);
    EXPECT_EQ(key.key, "Z");
    EXPECT_EQ(key.mods, (std::vector<std::string>{"ctrl", "shift"}));
    EXPECT_EQ(std::get<eclat::editor::WaitCommand>(steps[3].command).timeout_s, 30.0);

    EXPECT_NE(error_of(R"([{"op": "mouse", "x": 1}])").find("/0: missing 'x' and 'y'"), std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "mouse", "x": 1, "y": 2, "panel": "viewprot"}])")
                  .find("/0/panel: unknown value 'viewprot' (did you mean 'viewport'?)"),
              std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "mouse", "widget": "a", "x": 1, "y": 2}])").find("/0/widget: give either"), std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "mouse", "x": 1, "y": 2, "action": "clik"}])").find("/0/action: unknown value 'clik'"),
              std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "key", "key": "S", "mods": ["crtl"]}])")
                  .find("actions.json:1:37: /0/mods/0: unknown modifier 'crtl' (did you mean 'ctrl'?)"),
              std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "key"}])").find("/0: missing required key 'key'"), std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "drag", "x": 1, "y": 2, "steps": 0}])").find("/0/steps"), std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "wait", "timeout": 0}])").find("/0/timeout"), std::string::npos);
    EXPECT_NE(error_of(R"([{"op": "mouse", "x": 1, "y": 2, "buton": "left"}])")
                  .find("/0/buton: unknown key 'buton' (did you mean 'button'?)"),
              std::string::npos);
}

TEST(EditorScript, MissingMembersAreNamed) {
    EXPECT_EQ(error_of("[\n  {\"op\": \"replace\", \"value\": 1}\n]"), "actions.json:2:3: /0: missing required key 'path'");
    EXPECT_EQ(error_of(R"([{"op": "add", "path": "/a", "vaule": 1}])"),
              "actions.json:1:2: /0: missing required key 'value' (did you mean 'vaule'?)");
    EXPECT_EQ(error_of(R"([{"op": "move", "path": "/a"}])"), "actions.json:1:2: /0: missing required key 'from'");
    EXPECT_EQ(error_of(R"([{"path": "/a"}])"), "actions.json:1:2: /0: missing required key 'op'");
    EXPECT_EQ(error_of(R"([{"op": "select"}])"), "actions.json:1:2: /0: missing required key 'entity'");
    EXPECT_EQ(error_of(R"([{"op": "view"}])"), "actions.json:1:2: /0: missing required key 'mode'");
    EXPECT_EQ(error_of(R"([{"op": "frames"}])"), "actions.json:1:2: /0: missing required key 'count'");
}

TEST(EditorScript, BadPointerSyntax) {
    EXPECT_EQ(error_of(R"([{"op": "remove", "path": "materials/jade"}])"),
              "actions.json:1:27: /0/path: 'materials/jade' is not a JSON pointer (it must be empty or start with '/')");
    EXPECT_EQ(error_of(R"([{"op": "copy", "path": "/a", "from": "/x~2"}])"),
              "actions.json:1:39: /0/from: '/x~2' is not a JSON pointer ('~' must be followed by 0 or 1; write ~0 for '~', ~1 "
              "for '/')");
    EXPECT_EQ(error_of(R"([{"op": "remove", "path": 3}])"), "actions.json:1:27: /0/path: expected a string, found number");
}

TEST(EditorScript, BadCount) {
    EXPECT_EQ(error_of(R"([{"op": "frames", "count": 0}])"), "actions.json:1:28: /0/count: value 0 is out of range [1, 1000000]");
    EXPECT_EQ(error_of(R"([{"op": "frames", "count": 2.5}])"), "actions.json:1:28: /0/count: expected an integer, found 2.5");
    EXPECT_EQ(error_of(R"([{"op": "frames", "count": "3"}])"), "actions.json:1:28: /0/count: expected an integer, found string");
}

TEST(EditorScript, NotAnArrayOrNotObjects) {
    EXPECT_EQ(error_of(R"({"op": "undo"})"), "actions.json:1:1: a script is a JSON array of commands, found object");
    EXPECT_EQ(error_of("[\n  {\"op\": \"undo\"},\n  7\n]"), "actions.json:3:3: /1: expected an object, found number");
}

TEST(EditorScript, UnknownKeyOfAnEditorCommand) {
    EXPECT_EQ(error_of(R"([{"op": "select", "entity": "orb", "entty": "x"}])"),
              "actions.json:1:45: /0/entty: unknown key 'entty' (did you mean 'entity'?)");
    // JSON Patch operations ignore members they do not define (RFC 6902 section 4).
    EXPECT_EQ(error_of(R"([{"op": "remove", "path": "/a", "comment": "why"}])"), "no error");
}

TEST(EditorScript, NestingDeeperThanAnySceneIsRefused) {
    const std::string deep = "[{\"op\": \"add\", \"path\": \"/a\", \"value\": " + std::string(300, '[') + std::string(300, ']') +
                             "}]";
    EXPECT_EQ(error_of(deep), "actions.json: the script is nested deeper than 256 levels");
}

TEST(EditorScript, SyntaxErrorHasLineAndColumn) {
    EXPECT_EQ(error_of("[\n  {\"op\": \"undo\"}\n  {\"op\": \"redo\"}\n]"),
              "actions.json:3:3: JSON syntax error: syntax error while parsing array - unexpected '{'; expected ']'");
}

TEST(EditorScript, LoadScriptNamesTheFile) {
    auto dir = test::fresh_dir();
    test::write_file(dir / "actions.json", "[{\"op\": \"undo\"}, {\"op\": \"jump\"}]");
    try {
        load_script(dir / "actions.json");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where().file, (dir / "actions.json").string());
        EXPECT_EQ(e.where().pointer, "/1/op");
    }
    try {
        load_script(dir / "missing.json");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "missing.json").string() + ": file not found");
    }
}

}  // namespace
}  // namespace eclat::editor
