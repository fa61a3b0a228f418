#pragma once
// The text half of a JSON Patch operation: which bytes of the file to replace so the text parses
// to the patched value while everything the operation does not touch stays byte for byte.
// Each primitive returns one splice, or nullopt when the text does not hold what the value says
// (the caller then re-serialises the document).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "editor/core/doc_json.hpp"
#include "editor/core/json_style.hpp"

namespace eclat::editor {

struct Splice {
    std::size_t at = 0;      // first byte replaced
    std::size_t length = 0;  // bytes replaced
    std::string text;        // what replaces them
};

// `tokens`: the operation's path, unescaped, with array indices resolved (no "-").
std::optional<Splice> splice_replace(const std::string& text, const JsonStyle& style, const std::vector<std::string>& tokens,
                                     const DocJson& value);
std::optional<Splice> splice_add(const std::string& text, const JsonStyle& style, const std::vector<std::string>& tokens,
                                 const DocJson& value);
std::optional<Splice> splice_remove(const std::string& text, const std::vector<std::string>& tokens);

// Applies `splice` to `text`; returns the bytes it replaced.
std::string apply_splice(std::string& text, const Splice& splice);

}  // namespace eclat::editor
