#include "editor/core/script.hpp"

#include <algorithm>

#include "core/file_io.hpp"
#include "core/json.hpp"
#include "core/suggest.hpp"
#include "editor/core/json_spans.hpp"
#include "editor/core/patch_ops.hpp"

namespace eclat::editor {

namespace {

const std::vector<std::string> kOps = {"add",  "remove", "replace", "move", "copy",  "test", "select", "undo",
                                       "redo", "view",   "frames",  "save", "mouse", "drag", "key",    "wait"};
const std::vector<std::string> kMouseActions = {"click", "press", "release", "move"};
const std::vector<std::string> kButtons = {"left", "right", "middle"};
const std::vector<std::string> kMods = {"ctrl", "shift", "alt"};
constexpr int kMaxCoordinate = 1 << 15;
constexpr int kMaxDragSteps = 1000;
const std::vector<std::string> kPatchOps = {"add", "remove", "replace", "move", "copy", "test"};

constexpr int kMaxFrames = 1000000;
constexpr std::size_t kMaxDepth = 256;

std::string op_list() {
    std::string out;
    for (const auto& op : kOps) out += (out.empty() ? "" : ", ") + op;
    return out;
}

// A pointer member of a JSON Patch operation: a string in RFC 6901 syntax.
void check_pointer(JsonObject& command, const std::string& key) {
    if (!command.has(key)) {
        std::vector<std::string> present;
        for (auto it = command.json().begin(); it != command.json().end(); ++it) present.push_back(it.key());
        command.doc().fail(command.pointer(), "missing required key '" + key + "'" + did_you_mean(key, present));
    }
    std::string pointer = command.string(key);
    std::string problem = pointer_problem(pointer);
    if (!problem.empty()) command.fail(key, problem);
}

MouseButton button_of(JsonObject& command) {
    const std::string b = command.choice("button", "left", kButtons);
    return b == "right" ? MouseButton::right : b == "middle" ? MouseButton::middle : MouseButton::left;
}

// "widget": a name, or "x"/"y" (and optionally "panel") in pixels.
PointerTarget target_of(JsonObject& command) {
    PointerTarget at;
    if (command.has("widget")) {
        at.widget = command.string("widget");
        if (at.widget.empty()) command.fail("widget", "the widget name is empty");
        if (command.has("x") || command.has("y") || command.has("panel"))
            command.fail("widget", "give either 'widget' or 'x'/'y' (with 'panel'), not both");
        return at;
    }
    if (!command.has("x") || !command.has("y"))
        command.doc().fail(command.pointer(), "missing 'x' and 'y' (pixels) or 'widget' (a name the panels give)");
    at.panel = command.has("panel") ? command.choice("panel", "", input_panel_names()) : std::string{};
    at.x = command.integer("x", 0, -kMaxCoordinate, kMaxCoordinate);
    at.y = command.integer("y", 0, -kMaxCoordinate, kMaxCoordinate);
    return at;
}

Command parse_command(JsonObject& command, const DocJson& ordered) {
    const std::string op = command.string("op");
    const bool patch = std::find(kPatchOps.begin(), kPatchOps.end(), op) != kPatchOps.end();
    if (patch) {
        check_pointer(command, "path");
        if ((op == "add" || op == "replace" || op == "test") && !command.has("value")) {
            std::vector<std::string> present;
            for (auto it = command.json().begin(); it != command.json().end(); ++it) present.push_back(it.key());
            command.doc().fail(command.pointer(), "missing required key 'value'" + did_you_mean("value", present));
        }
        if (op == "move" || op == "copy") check_pointer(command, "from");
        // RFC 6902 §4: members an operation does not define are ignored, so no finish() here.
        return PatchCommand{ordered};
    }
    Command out;
    if (op == "select") {
        // null clears the selection (nothing outlined, the inspector empty).
        if (command.has("entity") && command.at("entity").is_null()) {
            command.allow("entity");
            out = SelectCommand{""};
            command.finish();
            return out;
        }
        std::string entity = command.string("entity");
        if (entity.empty()) command.fail("entity", "the entity name is empty");
        out = SelectCommand{entity};
    } else if (op == "undo") {
        out = UndoCommand{};
    } else if (op == "redo") {
        out = RedoCommand{};
    } else if (op == "view") {
        std::string mode = command.string("mode");
        if (mode.empty()) command.fail("mode", "the view mode is empty");
        out = ViewCommand{mode};
    } else if (op == "frames") {
        command.at("count");
        out = FramesCommand{command.integer("count", 1, 1, kMaxFrames)};
    } else if (op == "save") {
        SaveCommand save;
        if (command.has("file")) {
            std::string file = command.string("file");
            if (file.empty()) command.fail("file", "the file name is empty (leave 'file' out to save the scene's own file)");
            save.file = file;
        }
        out = save;
    } else if (op == "mouse") {
        MouseCommand mouse;
        mouse.action = command.choice("action", "click", kMouseActions);
        mouse.button = button_of(command);
        mouse.at = target_of(command);
        out = mouse;
    } else if (op == "drag") {
        DragCommand drag;
        drag.button = button_of(command);
        drag.from = target_of(command);
        drag.dx = command.integer("dx", 0, -kMaxCoordinate, kMaxCoordinate);
        drag.dy = command.integer("dy", 0, -kMaxCoordinate, kMaxCoordinate);
        drag.steps = command.integer("steps", 10, 1, kMaxDragSteps);
        out = drag;
    } else if (op == "key") {
        KeyCommand key;
        command.at("key");  // required
        key.key = command.choice("key", "", input_key_names());
        if (command.has("mods")) {
            const Json& mods = command.at("mods");
            if (!mods.is_array()) command.fail("mods", "mods is an array of ctrl, shift, alt");
            for (std::size_t i = 0; i < mods.size(); ++i) {
                const std::string at = command.pointer_of("mods") + "/" + std::to_string(i);
                if (!mods[i].is_string()) command.doc().fail(at, "a modifier is a string: ctrl, shift or alt");
                const std::string m = mods[i].get<std::string>();
                if (std::find(kMods.begin(), kMods.end(), m) == kMods.end())
                    command.doc().fail(at, "unknown modifier '" + m + "'" + did_you_mean(m, kMods) + "; one of ctrl, shift, alt");
                key.mods.push_back(m);
            }
        }
        out = key;
    } else if (op == "wait") {
        WaitCommand wait;
        wait.timeout_s = command.number("timeout", wait.timeout_s, 0.001, 3600);
        out = wait;
    } else {
        command.fail("op", "unknown op '" + op + "'" + did_you_mean(op, kOps) + "; the ops are " + op_list());
    }
    command.finish();
    return out;
}

}  // namespace

const std::vector<std::string>& input_key_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (char c = 'A'; c <= 'Z'; ++c) out.emplace_back(1, c);
        for (char c = '0'; c <= '9'; ++c) out.emplace_back(1, c);
        for (const char* n :
             {"Escape", "Return", "Tab", "BackSpace", "Delete", "space", "Left", "Right", "Up", "Down", "Home", "End",
              "F1",     "F2",     "F3",  "F4",        "F5",     "F6",    "F7",   "F8",    "F9", "F10",  "F11",  "F12"})
            out.emplace_back(n);
        return out;
    }();
    return names;
}

const std::vector<std::string>& input_panel_names() {
    static const std::vector<std::string> names = {"hierarchy", "assets",     "toolbar", "viewport",
                                                   "inspector", "pass-graph", "errors"};
    return names;
}

std::vector<ScriptStep> parse_script(std::string text, const std::string& file_name) {
    JsonDocument doc = JsonDocument::parse(text, file_name);
    // Values are copied and written recursively: refuse nesting no scene needs.
    if (nesting_depth(text) > kMaxDepth)
        throw Error({file_name}, "the script is nested deeper than " + std::to_string(kMaxDepth) + " levels");
    const Json& root = doc.root();
    if (!root.is_array()) doc.fail("", "a script is a JSON array of commands, found " + json_type_name(root));
    // The values of patch operations keep the script's key order (a material added by a script
    // reads in the file as the script wrote it).
    const DocJson ordered = DocJson::parse(text);
    std::vector<ScriptStep> steps;
    for (std::size_t i = 0; i < root.size(); ++i) {
        const std::string pointer = "/" + std::to_string(i);
        JsonObject command(doc, root[i], pointer);
        ScriptStep step{parse_command(command, ordered[i]), i, pointer, doc.locate(pointer)};
        steps.push_back(std::move(step));
    }
    return steps;
}

std::vector<ScriptStep> load_script(const std::filesystem::path& file) {
    return parse_script(read_text_file(file), file.string());
}

}  // namespace eclat::editor
