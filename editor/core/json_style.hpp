#pragma once
// The layout a JSON file is written in (indent, separators, which containers it keeps on one
// line, how wide its lines run), detected from its text, and a writer that lays new values out
// the same way, so what the editor inserts reads like the rest of the file.
#include <cstddef>
#include <string>

#include "editor/core/doc_json.hpp"

namespace eclat::editor {

struct JsonStyle {
    std::string indent = "  ";  // one level
    std::string newline = "\n";
    std::string colon = ": ";  // between a key and its value
    std::string comma = ", ";  // between elements on one line
    bool inline_scalar_arrays = true;  // [0, 1, 2] on one line when it fits
    bool inline_containers = false;    // {"a": 1} and [[0], [1]] on one line when they fit
    std::size_t width = 120;           // lines are kept within this many bytes where possible
    bool final_newline = true;
};

JsonStyle detect_style(const std::string& text);

// One value laid out in `style`, starting at byte `column` of its line; `base` is the indentation
// of that line (a multi-line container closes there, its children are one level deeper).
// `multiline` keeps a non-empty container on several lines whatever its size (it was so before).
std::string format_value(const DocJson& value, const JsonStyle& style, const std::string& base, std::size_t column,
                         bool multiline = false);
// A whole file: the value from column 0, and the final newline when the style has one.
std::string format_document(const DocJson& value, const JsonStyle& style);

}  // namespace eclat::editor
