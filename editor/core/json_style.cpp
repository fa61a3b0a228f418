#include "editor/core/json_style.hpp"

#include <algorithm>
#include <map>

#include "editor/core/json_spans.hpp"

namespace eclat::editor {

namespace {

bool is_scalar(const DocJson& v) { return !v.is_object() && !v.is_array(); }

bool all_scalars(const DocJson& v) {
    return std::all_of(v.begin(), v.end(), [](const DocJson& e) { return is_scalar(e); });
}

std::string scalar(const DocJson& v) { return v.dump(-1, ' ', false, DocJson::error_handler_t::strict); }

std::string one_line(const DocJson& v, const JsonStyle& s) {
    if (is_scalar(v)) return scalar(v);
    std::string out(1, v.is_object() ? '{' : '[');
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) out += s.comma;
        first = false;
        if (v.is_object()) out += scalar(DocJson(it.key())) + s.colon;
        out += one_line(it.value(), s);
    }
    out += v.is_object() ? '}' : ']';
    return out;
}

// What the detector counts while walking the file's containers.
struct Tally {
    std::map<std::size_t, std::size_t> indent_steps;  // step width → how often
    bool tabs = false;
    std::map<std::string, std::size_t> colons, commas;
    std::size_t scalar_arrays_inline = 0, scalar_arrays_split = 0, containers_inline = 0;
};

bool spans_lines(const std::string& text, Span span) { return text.find('\n', span.begin) < span.end; }

void walk(const std::string& text, const ContainerSpans& c, bool root, Tally& tally, std::size_t depth) {
    if (depth > 256) return;  // load refuses deeper files; guards the recursion all the same
    bool inline_here = !spans_lines(text, c.value);
    bool scalars_only = true;
    // The leading whitespace of the line that opens the container.
    std::size_t opened = line_start(text, c.value.begin), indent_end = opened;
    while (indent_end < text.size() && (text[indent_end] == ' ' || text[indent_end] == '\t')) ++indent_end;
    const std::string parent_indent = text.substr(opened, indent_end - opened);
    // Only a container whose bracket ends its line shows the indent step (a wrapped inline
    // object's continuation lines are aligned, not indented).
    std::size_t after_open = c.value.begin + 1;
    while (after_open < text.size() && (text[after_open] == ' ' || text[after_open] == '\t' || text[after_open] == '\r'))
        ++after_open;
    const bool bracket_ends_line = after_open < text.size() && text[after_open] == '\n';
    for (std::size_t k = 0; k < c.children.size(); ++k) {
        const ChildSpan& child = c.children[k];
        if (c.open == '{') tally.colons[text.substr(child.key_span.end, child.value.begin - child.key_span.end)]++;
        if (k > 0) {
            std::size_t comma = text.find(',', c.children[k - 1].value.end);
            std::string gap = text.substr(comma, child.start() - comma);
            if (gap.find('\n') == std::string::npos) tally.commas[gap]++;
        }
        // A child first on its line, one step deeper than the line that opened the container.
        if (bracket_ends_line && first_on_line(text, child.start())) {
            std::string own = text.substr(line_start(text, child.start()), child.start() - line_start(text, child.start()));
            if (own.size() > parent_indent.size() && own.compare(0, parent_indent.size(), parent_indent) == 0) {
                tally.indent_steps[own.size() - parent_indent.size()]++;
                if (own[parent_indent.size()] == '\t') tally.tabs = true;
            }
        }
        ContainerSpans inner = container_at(text, child.value.begin);
        if (inner.open) {
            scalars_only = false;
            walk(text, inner, false, tally, depth + 1);
        }
    }
    if (root || c.children.empty()) return;
    if (c.open == '[' && scalars_only) {
        (inline_here ? tally.scalar_arrays_inline : tally.scalar_arrays_split)++;
    } else if (inline_here) {
        tally.containers_inline++;
    }
}

template <class Map>
std::string most_common(const Map& counts, const std::string& fallback) {
    std::string best = fallback;
    std::size_t n = 0;
    for (const auto& [text, count] : counts)
        if (count > n) {
            best = text;
            n = count;
        }
    return best;
}

std::string multi_line(const DocJson& v, const JsonStyle& s, const std::string& base) {
    const std::string inner = base + s.indent;
    std::string out(1, v.is_object() ? '{' : '[');
    out += s.newline;
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) out += "," + s.newline;
        first = false;
        out += inner;
        if (v.is_object()) out += scalar(DocJson(it.key())) + s.colon;
        std::size_t column = inner.size() + (v.is_object() ? scalar(DocJson(it.key())).size() + s.colon.size() : 0);
        out += format_value(it.value(), s, inner, column);
    }
    out += s.newline + base + (v.is_object() ? '}' : ']');
    return out;
}

}  // namespace

JsonStyle detect_style(const std::string& text) {
    JsonStyle style;
    if (text.find("\r\n") != std::string::npos) style.newline = "\r\n";
    Span root = root_span(text);
    style.final_newline = text.size() > root.end && text.find('\n', root.end) != std::string::npos;
    ContainerSpans top = container_at(text, root.begin);
    if (!top.open) return style;
    Tally tally;
    walk(text, top, true, tally, 0);
    if (!tally.indent_steps.empty()) {
        std::size_t step = 0, seen = 0;
        for (const auto& [width, count] : tally.indent_steps)
            if (count > seen) {
                step = width;
                seen = count;
            }
        style.indent = tally.tabs ? std::string(step, '\t') : std::string(step, ' ');
    }
    style.colon = most_common(tally.colons, style.colon);
    style.comma = most_common(tally.commas, style.comma);
    style.inline_scalar_arrays = tally.scalar_arrays_inline >= tally.scalar_arrays_split;
    style.inline_containers = tally.containers_inline > 0;
    std::size_t longest = 0, start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i)
        if (i == text.size() || text[i] == '\n') {
            longest = std::max(longest, i - start);
            start = i + 1;
        }
    if (!spans_lines(text, root)) {
        // A file on one line: everything stays on one line.
        style.inline_scalar_arrays = style.inline_containers = true;
        style.width = std::string::npos;
    } else {
        style.width = std::clamp<std::size_t>(longest, 80, 160);
    }
    return style;
}

std::string format_value(const DocJson& value, const JsonStyle& style, const std::string& base, std::size_t column,
                         bool multiline) {
    if (is_scalar(value)) return scalar(value);
    if (value.empty()) return value.is_object() ? "{}" : "[]";
    bool may_inline = value.is_array() && all_scalars(value) ? style.inline_scalar_arrays || style.inline_containers
                                                             : style.inline_containers;
    if (may_inline && !multiline) {
        std::string line = one_line(value, style);
        if (style.width == std::string::npos || column + line.size() <= style.width) return line;
    }
    return multi_line(value, style, base);
}

std::string format_document(const DocJson& value, const JsonStyle& style) {
    const bool one_line_file = style.width == std::string::npos;
    return format_value(value, style, "", 0, !one_line_file) + (style.final_newline ? style.newline : "");
}

}  // namespace eclat::editor
