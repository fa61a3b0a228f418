#include "editor/core/script.hpp"

#include <algorithm>

#include "core/file_io.hpp"
#include "core/json.hpp"
#include "core/suggest.hpp"
#include "editor/core/patch_ops.hpp"

namespace eclat::editor {

namespace {

const std::vector<std::string> kOps = {"add",    "remove", "replace", "move", "copy",   "test",
                                       "select", "undo",   "redo",    "view", "frames", "save"};
const std::vector<std::string> kPatchOps = {"add", "remove", "replace", "move", "copy", "test"};

constexpr int kMaxFrames = 1000000;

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
    } else {
        command.fail("op", "unknown op '" + op + "'" + did_you_mean(op, kOps) + "; the ops are " + op_list());
    }
    command.finish();
    return out;
}

}  // namespace

std::vector<ScriptStep> parse_script(std::string text, const std::string& file_name) {
    JsonDocument doc = JsonDocument::parse(text, file_name);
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
