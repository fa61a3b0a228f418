#include "editor/core/patch_ops.hpp"

#include <algorithm>

#include "core/json.hpp"
#include "core/json_pointer.hpp"
#include "editor/core/scene_document.hpp"

namespace eclat::editor {

namespace {

const char* const kOps[] = {"add", "remove", "replace", "move", "copy", "test"};

std::string short_dump(const DocJson& v) {
    std::string text = v.dump(-1, ' ', false, DocJson::error_handler_t::replace);
    return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

std::string kind_of(const DocJson& v) {
    if (v.is_object()) return "an object";
    if (v.is_array()) return "an array";
    if (v.is_string()) return "a string";
    if (v.is_boolean()) return "a boolean";
    if (v.is_null()) return "null";
    return "a number";
}

std::optional<std::size_t> array_index(const std::string& token) {
    if (token.empty() || token.size() > 18 || (token.size() > 1 && token[0] == '0')) return std::nullopt;
    std::size_t index = 0;
    for (char c : token) {
        if (c < '0' || c > '9') return std::nullopt;
        index = index * 10 + static_cast<std::size_t>(c - '0');
    }
    return index;
}

// The value at `tokens`, or a message naming the first token that does not resolve.
const DocJson* resolve(const DocJson& doc, const std::vector<std::string>& tokens, std::string& problem) {
    const DocJson* at = &doc;
    for (std::size_t k = 0; k < tokens.size(); ++k) {
        const std::string here = join_pointer(tokens, k + 1);
        if (at->is_object()) {
            auto it = at->find(tokens[k]);
            if (it == at->end()) {
                problem = here + " does not exist";
                return nullptr;
            }
            at = &*it;
        } else if (at->is_array()) {
            auto index = array_index(tokens[k]);
            if (!index) {
                problem = here + " does not exist: '" + tokens[k] + "' is not an array index";
                return nullptr;
            }
            if (*index >= at->size()) {
                problem = here + " does not exist (the array " + join_pointer(tokens, k) + " has " + std::to_string(at->size()) +
                          " elements)";
                return nullptr;
            }
            at = &(*at)[*index];
        } else {
            problem = here + " does not exist: " + join_pointer(tokens, k) + " is " + kind_of(*at) + ", not an object or array";
            return nullptr;
        }
    }
    return at;
}

// Where an add (or the add half of a move or copy) puts its value: the parent must be an object
// or an array, an array index must be at most its size ("-" appends and is resolved here).
void check_add_target(const DocJson& doc, std::vector<std::string>& tokens, std::size_t index, const std::string& member,
                      const std::string& pointer, bool& existed) {
    existed = tokens.empty();
    if (tokens.empty()) return;
    std::string problem;
    std::vector<std::string> parent_tokens(tokens.begin(), tokens.end() - 1);
    const DocJson* parent = resolve(doc, parent_tokens, problem);
    if (!parent) throw PatchError(index, member, pointer, "cannot add " + pointer + ": " + problem);
    std::string& last = tokens.back();
    if (parent->is_object()) {
        existed = parent->contains(last);
    } else if (parent->is_array()) {
        if (last == "-") {
            last = std::to_string(parent->size());
            return;
        }
        auto at = array_index(last);
        if (!at) throw PatchError(index, member, pointer, "cannot add " + pointer + ": '" + last + "' is not an array index");
        if (*at > parent->size())
            throw PatchError(index, member, pointer,
                             "cannot add " + pointer + ": index " + last + " is past the end of " +
                                 join_pointer(parent_tokens, parent_tokens.size()) + " (" + std::to_string(parent->size()) +
                                 " elements)");
    } else {
        throw PatchError(index, member, pointer,
                         "cannot add " + pointer + ": " + join_pointer(parent_tokens, parent_tokens.size()) + " is " +
                             kind_of(*parent) + ", not an object or array");
    }
}

std::string string_member(const DocJson& op, const char* name, std::size_t index) {
    auto it = op.find(name);
    if (it == op.end()) throw PatchError(index, name, "", std::string("missing required member '") + name + "'");
    if (!it->is_string())
        throw PatchError(index, name, "", std::string("'") + name + "' must be a string, found " + kind_of(*it));
    std::string pointer = it->get<std::string>();
    std::string problem = pointer_problem(pointer);
    if (!problem.empty()) throw PatchError(index, name, pointer, problem);
    return pointer;
}

DocJson make_op(const char* op, const std::vector<std::string>& path) {
    DocJson o = DocJson::object();
    o["op"] = op;
    o["path"] = join_pointer(path, path.size());
    return o;
}

}  // namespace

std::string pointer_problem(const std::string& pointer) {
    if (pointer.empty()) return "";
    if (pointer[0] != '/') return "'" + pointer + "' is not a JSON pointer (it must be empty or start with '/')";
    for (std::size_t i = 0; i < pointer.size(); ++i)
        if (pointer[i] == '~' && (i + 1 == pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')))
            return "'" + pointer + "' is not a JSON pointer ('~' must be followed by 0 or 1; write ~0 for '~', ~1 for '/')";
    return "";
}

std::string join_pointer(const std::vector<std::string>& tokens, std::size_t count) {
    std::string out;
    for (std::size_t k = 0; k < count && k < tokens.size(); ++k) out += "/" + pointer_token(tokens[k]);
    return out;
}

CheckedOperation check_operation(const DocJson& doc, const DocJson& operation, std::size_t index) {
    if (!operation.is_object()) throw PatchError(index, "", "", "an operation must be an object, found " + kind_of(operation));
    CheckedOperation c;
    auto op = operation.find("op");
    if (op == operation.end()) throw PatchError(index, "op", "", "missing required member 'op'");
    if (!op->is_string()) throw PatchError(index, "op", "", "'op' must be a string, found " + kind_of(*op));
    c.op = op->get<std::string>();
    if (std::find(std::begin(kOps), std::end(kOps), c.op) == std::end(kOps))
        throw PatchError(index, "op", "",
                         "unknown operation '" + c.op + "'; JSON Patch has add, remove, replace, move, copy, test");
    c.path = string_member(operation, "path", index);
    c.path_tokens = split_pointer(c.path);
    if (c.op == "add" || c.op == "replace" || c.op == "test") {
        auto value = operation.find("value");
        if (value == operation.end()) throw PatchError(index, "value", c.path, "missing required member 'value'");
        c.value = &*value;
    }
    if (c.op == "move" || c.op == "copy") {
        c.from = string_member(operation, "from", index);
        c.from_tokens = split_pointer(c.from);
    }
    std::string problem;
    if (c.op == "remove" || c.op == "replace" || c.op == "test") {
        const DocJson* target = resolve(doc, c.path_tokens, problem);
        if (!target) throw PatchError(index, "path", c.path, problem);
        if (c.op == "remove" && c.path_tokens.empty())
            throw PatchError(index, "path", c.path, "cannot remove the whole document");
        if (c.op == "test" && *target != *c.value)
            throw PatchError(index, "value", c.path,
                             "test failed: " + c.path + " is " + short_dump(*target) + ", not " + short_dump(*c.value));
        c.target_existed = true;
    } else if (c.op == "add") {
        check_add_target(doc, c.path_tokens, index, "path", c.path, c.target_existed);
    } else {  // move, copy
        if (!resolve(doc, c.from_tokens, problem)) throw PatchError(index, "from", c.from, problem);
        if (c.op == "move") {
            if (c.from_tokens.empty()) throw PatchError(index, "from", c.from, "cannot move the whole document");
            if (c.path.size() > c.from.size() && c.path.compare(0, c.from.size(), c.from) == 0 && c.path[c.from.size()] == '/')
                throw PatchError(index, "path", c.path, "cannot move " + c.from + " into itself");
            if (c.path == c.from) return c;  // a no-op
            // The add half sees the document with `from` removed.
            DocJson without = doc;
            DocJson& parent = without.at(DocJson::json_pointer(join_pointer(c.from_tokens, c.from_tokens.size() - 1)));
            if (parent.is_object()) parent.erase(c.from_tokens.back());
            else parent.erase(*array_index(c.from_tokens.back()));
            check_add_target(without, c.path_tokens, index, "path", c.path, c.target_existed);
        } else {
            check_add_target(doc, c.path_tokens, index, "path", c.path, c.target_existed);
        }
    }
    return c;
}

std::vector<DocJson> inverse_operations(const DocJson& before, const CheckedOperation& op) {
    std::vector<DocJson> out;
    const std::string path = join_pointer(op.path_tokens, op.path_tokens.size());
    auto old_at = [&](const std::vector<std::string>& tokens) {
        return before.at(DocJson::json_pointer(join_pointer(tokens, tokens.size())));
    };
    if (op.op == "test") {
        DocJson t = make_op("test", op.path_tokens);
        t["value"] = *op.value;
        out.push_back(std::move(t));
    } else if (op.op == "replace" || ((op.op == "add" || op.op == "copy") && op.target_existed)) {
        DocJson r = make_op("replace", op.path_tokens);
        r["value"] = old_at(op.path_tokens);
        out.push_back(std::move(r));
    } else if (op.op == "add" || op.op == "copy") {
        out.push_back(make_op("remove", op.path_tokens));
    } else if (op.op == "remove") {
        DocJson a = make_op("add", op.path_tokens);
        a["value"] = old_at(op.path_tokens);
        out.push_back(std::move(a));
    } else if (op.path == op.from) {
        out.push_back(make_op("move", op.path_tokens));  // a no-op, undone by itself
        out.back()["from"] = path;
    } else {
        // move = remove `from`, then add at `path`: undone by taking the value off `path` again
        // (removing it, or putting back what it replaced there) and adding it back at `from`.
        // Indices stay right whatever arrays the two pointers share.
        const DocJson moved = old_at(op.from_tokens);
        if (op.target_existed) {
            DocJson without = before;
            DocJson& parent = without.at(DocJson::json_pointer(join_pointer(op.from_tokens, op.from_tokens.size() - 1)));
            if (parent.is_object()) parent.erase(op.from_tokens.back());
            else parent.erase(std::stoul(op.from_tokens.back()));
            DocJson r = make_op("replace", op.path_tokens);
            r["value"] = without.at(DocJson::json_pointer(path));
            out.push_back(std::move(r));
        } else {
            out.push_back(make_op("remove", op.path_tokens));
        }
        DocJson a = make_op("add", op.from_tokens);
        a["value"] = moved;
        out.push_back(std::move(a));
    }
    return out;
}

bool equal_ignoring_order(const DocJson& a, const DocJson& b) {
    if (a.is_object() && b.is_object()) {
        if (a.size() != b.size()) return false;
        for (auto it = a.begin(); it != a.end(); ++it) {
            auto other = b.find(it.key());
            if (other == b.end() || !equal_ignoring_order(it.value(), *other)) return false;
        }
        return true;
    }
    if (a.is_array() && b.is_array()) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!equal_ignoring_order(a[i], b[i])) return false;
        return true;
    }
    return a == b;
}

}  // namespace eclat::editor
