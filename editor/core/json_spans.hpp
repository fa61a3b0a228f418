#pragma once
// Where values are in a JSON text: byte spans of a value, of an object's members (key and value)
// and of an array's elements, so an edit replaces only the bytes it changes. Built on the
// scanner JsonDocument::locate uses (core/json_scanner.hpp); the text must be valid JSON.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace eclat::editor {

struct Span {
    std::size_t begin = 0;
    std::size_t end = 0;  // one past the last byte
};

struct ChildSpan {
    std::string key;  // the member's name, decoded; "" for an array element
    Span key_span;    // the key token with its quotes; for an array element, empty at the value's start
    Span value;
    std::size_t start() const { return key_span.begin; }  // where the child's text begins
};

struct ContainerSpans {
    Span value;     // from the opening to one past the closing bracket
    char open = 0;  // '{' or '['; 0 when the value is not a container
    std::vector<ChildSpan> children;
    // The child named `token` (a member's name or an array index); the last of duplicate keys,
    // as the parser keeps the last. nullptr when absent.
    const ChildSpan* find(const std::string& token) const;
};

// The root value's span (after a byte-order mark and leading whitespace).
Span root_span(const std::string& text);
// The value starting at `begin` (no leading whitespace) with its children.
ContainerSpans container_at(const std::string& text, std::size_t begin);
// The span of the value at `tokens` (RFC 6901 reference tokens, unescaped); nullopt if absent.
std::optional<Span> value_span(const std::string& text, const std::vector<std::string>& tokens);
// The deepest nesting of arrays and objects in the text (a scalar root is 0).
std::size_t nesting_depth(const std::string& text);

// Text helpers for splicing: where the line holding `pos` starts, and whether only whitespace
// comes before `pos` on its line.
std::size_t line_start(const std::string& text, std::size_t pos);
bool first_on_line(const std::string& text, std::size_t pos);
// The indentation to give a line aligned with `pos`: the line's own whitespace when `pos` is the
// first thing on it, else spaces up to its column.
std::string indent_at(const std::string& text, std::size_t pos);

}  // namespace eclat::editor
