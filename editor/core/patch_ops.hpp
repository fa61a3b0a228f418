#pragma once
// RFC 6902 operations checked against a document before they are applied, with messages a person
// can act on ("/materials/nope does not exist"), and the inverse of each operation built from the
// document before it (replace ↔ old value, add ↔ remove, remove ↔ add, move ↔ move back).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "editor/core/doc_json.hpp"

namespace eclat::editor {

// "" when `pointer` is an RFC 6901 JSON pointer, else what is wrong with it.
std::string pointer_problem(const std::string& pointer);
// The pointer of the first `count` tokens.
std::string join_pointer(const std::vector<std::string>& tokens, std::size_t count);

struct CheckedOperation {
    std::string op;                        // add, remove, replace, move, copy, test
    std::string path, from;                // as written
    std::vector<std::string> path_tokens;  // with "-" resolved to the index it appends at
    std::vector<std::string> from_tokens;
    const DocJson* value = nullptr;  // the operation's "value" (add, replace, test)
    bool target_existed = false;     // add/copy/move onto an existing object member (or the root)
};

// Checks one operation against `doc` (the document before it) and throws PatchError(index, …)
// naming the member at fault when it cannot apply.
CheckedOperation check_operation(const DocJson& doc, const DocJson& operation, std::size_t index);

// The operations that undo `op` on the document it was checked against, in the order to apply.
std::vector<DocJson> inverse_operations(const DocJson& before, const CheckedOperation& op);

// Object equality that ignores the order of members (RFC 8259 objects are unordered).
bool equal_ignoring_order(const DocJson& a, const DocJson& b);

}  // namespace eclat::editor
