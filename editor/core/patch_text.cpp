#include "editor/core/patch_text.hpp"

#include "editor/core/json_spans.hpp"

namespace eclat::editor {

namespace {

std::string key_text(const std::string& key, const JsonStyle& style) { return DocJson(key).dump(-1, ' ', false) + style.colon; }

std::size_t column_of(const std::string& text, std::size_t pos) { return pos - line_start(text, pos); }

// The leading whitespace of the line holding `pos`.
std::string line_indent(const std::string& text, std::size_t pos) {
    std::size_t start = line_start(text, pos), end = start;
    while (end < text.size() && (text[end] == ' ' || text[end] == '\t')) ++end;
    return text.substr(start, end - start);
}

bool has_newline(const std::string& text, Span span) { return text.find('\n', span.begin) < span.end; }

struct Parent {
    ContainerSpans container;
    std::string token;
};

std::optional<Parent> parent_of(const std::string& text, const std::vector<std::string>& tokens) {
    std::vector<std::string> parent_tokens(tokens.begin(), tokens.end() - 1);
    auto span = value_span(text, parent_tokens);
    if (!span) return std::nullopt;
    Parent p{container_at(text, span->begin), tokens.back()};
    if (!p.container.open) return std::nullopt;
    return p;
}

// The whitespace between the separator before child `k` ('[' , '{' or a comma) and the child.
std::string gap_before(const std::string& text, const ContainerSpans& c, std::size_t k) {
    std::size_t from = k == 0 ? c.value.begin + 1 : text.find(',', c.children[k - 1].value.end) + 1;
    return text.substr(from, c.children[k].start() - from);
}

// The gap to put after a new separator: the file's own when it breaks the line, else the
// style's space after a comma.
std::string separator_gap(const std::string& gap, const JsonStyle& style) {
    return gap.find('\n') != std::string::npos ? gap : style.comma.substr(1);
}

Splice replace_span(const std::string& text, const JsonStyle& style, Span span, std::size_t entry_start, const DocJson& value) {
    bool multiline = has_newline(text, span) && (value.is_object() || value.is_array());
    std::string formatted = format_value(value, style, indent_at(text, entry_start), column_of(text, span.begin), multiline);
    return {span.begin, span.end - span.begin, formatted};
}

// A container with no children becomes the one-child container laid out from scratch.
Splice fill_empty(const std::string& text, const JsonStyle& style, const ContainerSpans& c, const DocJson& filled) {
    std::string formatted = format_value(filled, style, line_indent(text, c.value.begin), column_of(text, c.value.begin));
    return {c.value.begin, c.value.end - c.value.begin, formatted};
}

}  // namespace

std::optional<Splice> splice_replace(const std::string& text, const JsonStyle& style, const std::vector<std::string>& tokens,
                                     const DocJson& value) {
    if (tokens.empty()) {
        Span root = root_span(text);
        return replace_span(text, style, root, root.begin, value);
    }
    auto parent = parent_of(text, tokens);
    if (!parent) return std::nullopt;
    const ChildSpan* child = parent->container.find(parent->token);
    if (!child) return std::nullopt;
    return replace_span(text, style, child->value, child->start(), value);
}

std::optional<Splice> splice_add(const std::string& text, const JsonStyle& style, const std::vector<std::string>& tokens,
                                 const DocJson& value) {
    if (tokens.empty()) return splice_replace(text, style, tokens, value);
    auto parent = parent_of(text, tokens);
    if (!parent) return std::nullopt;
    const ContainerSpans& c = parent->container;
    const std::string& token = parent->token;
    if (c.open == '{') {
        if (const ChildSpan* existing = c.find(token))
            return replace_span(text, style, existing->value, existing->start(), value);
        if (c.children.empty()) return fill_empty(text, style, c, DocJson::object({{token, value}}));
        const ChildSpan& last = c.children.back();
        const std::string key = key_text(token, style);
        if (first_on_line(text, last.start())) {
            // One member a line: the new one goes on its own line, indented as the last.
            std::string indent = indent_at(text, last.start());
            std::string member = key + format_value(value, style, indent, indent.size() + key.size());
            return Splice{last.value.end, 0, "," + style.newline + indent + member};
        }
        // Members side by side: continue the line, or wrap to where the first member starts.
        std::size_t column = column_of(text, last.value.end) + style.comma.size() + key.size();
        std::string aligned = indent_at(text, c.children.front().start());
        std::string formatted = format_value(value, style, aligned, column);
        const bool one_line = formatted.find('\n') == std::string::npos;
        if (one_line && (style.width == std::string::npos || column + formatted.size() + 1 <= style.width))
            return Splice{last.value.end, 0, style.comma + key + formatted};
        formatted = format_value(value, style, aligned, aligned.size() + key.size());
        return Splice{last.value.end, 0, "," + style.newline + aligned + key + formatted};
    }
    std::size_t index = std::stoul(token);
    if (c.children.empty()) return fill_empty(text, style, c, DocJson::array({value}));
    if (index < c.children.size()) {
        const ChildSpan& before = c.children[index];
        std::string gap = separator_gap(gap_before(text, c, index), style);
        std::string formatted = format_value(value, style, indent_at(text, before.start()), column_of(text, before.start()));
        return Splice{before.start(), 0, formatted + "," + gap};
    }
    const std::size_t last_index = c.children.size() - 1;
    const ChildSpan& last = c.children[last_index];
    std::string gap = separator_gap(gap_before(text, c, last_index), style);
    std::string base = gap.find('\n') != std::string::npos ? indent_at(text, last.start()) : line_indent(text, last.value.end);
    std::size_t column = gap.find('\n') != std::string::npos ? base.size() : column_of(text, last.value.end) + 1 + gap.size();
    return Splice{last.value.end, 0, "," + gap + format_value(value, style, base, column)};
}

std::optional<Splice> splice_remove(const std::string& text, const std::vector<std::string>& tokens) {
    if (tokens.empty()) return std::nullopt;
    auto parent = parent_of(text, tokens);
    if (!parent) return std::nullopt;
    const ContainerSpans& c = parent->container;
    const ChildSpan* child = c.find(parent->token);
    if (!child) return std::nullopt;
    const std::size_t k = static_cast<std::size_t>(child - c.children.data());
    if (c.children.size() == 1) return Splice{c.value.begin + 1, c.value.end - 1 - (c.value.begin + 1), ""};
    if (k + 1 < c.children.size() && (k == 0 || first_on_line(text, child->start()))) {
        // The next child moves up to where this one began (its line, its indentation).
        return Splice{child->start(), c.children[k + 1].start() - child->start(), ""};
    }
    // The last child, or one that follows another on its line: it goes with the comma before it.
    std::size_t from = c.children[k - 1].value.end;
    return Splice{from, child->value.end - from, ""};
}

std::string apply_splice(std::string& text, const Splice& splice) {
    std::string removed = text.substr(splice.at, splice.length);
    text.replace(splice.at, splice.length, splice.text);
    return removed;
}

}  // namespace eclat::editor
