#include "editor/core/json_spans.hpp"

#include "core/json_scanner.hpp"
#include "editor/core/doc_json.hpp"

namespace eclat::editor {

namespace {

std::string decode_key(const std::string& text, Span token) {
    std::string raw = text.substr(token.begin, token.end - token.begin);
    if (raw.find('\\') == std::string::npos) return raw.substr(1, raw.size() - 2);
    return DocJson::parse(raw).get<std::string>();
}

// An array index as RFC 6901 writes it: digits, no leading zero.
std::optional<std::size_t> array_index(const std::string& token) {
    if (token.empty() || token.size() > 18) return std::nullopt;
    if (token.size() > 1 && token[0] == '0') return std::nullopt;
    std::size_t index = 0;
    for (char c : token) {
        if (c < '0' || c > '9') return std::nullopt;
        index = index * 10 + static_cast<std::size_t>(c - '0');
    }
    return index;
}

}  // namespace

const ChildSpan* ContainerSpans::find(const std::string& token) const {
    if (open == '[') {
        auto index = array_index(token);
        return index && *index < children.size() ? &children[*index] : nullptr;
    }
    for (auto it = children.rbegin(); it != children.rend(); ++it)
        if (it->key == token) return &*it;
    return nullptr;
}

Span root_span(const std::string& text) {
    std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    JsonScanner scan(text, start);
    scan.ws();
    Span span{scan.offset(), 0};
    scan.skip_value();
    span.end = scan.offset();
    return span;
}

ContainerSpans container_at(const std::string& text, std::size_t begin) {
    ContainerSpans out;
    JsonScanner scan(text, begin);
    out.value.begin = begin;
    char open = scan.peek();
    if (open != '{' && open != '[') {
        scan.skip_value();
        out.value.end = scan.offset();
        return out;
    }
    out.open = open;
    const char close = open == '{' ? '}' : ']';
    scan.advance();
    while (true) {
        scan.ws();
        if (scan.at_end() || scan.peek() == close) break;
        ChildSpan child;
        if (open == '{') {
            child.key_span.begin = scan.offset();
            scan.string_token();
            child.key_span.end = scan.offset();
            child.key = decode_key(text, child.key_span);
            scan.ws();
            scan.advance();  // colon
            scan.ws();
            child.value.begin = scan.offset();
        } else {
            child.value.begin = child.key_span.begin = child.key_span.end = scan.offset();
        }
        scan.skip_value();
        child.value.end = scan.offset();
        out.children.push_back(std::move(child));
        scan.ws();
        if (scan.peek() == ',') scan.advance();
    }
    scan.advance();  // closing bracket
    out.value.end = scan.offset();
    return out;
}

std::optional<Span> value_span(const std::string& text, const std::vector<std::string>& tokens) {
    Span span = root_span(text);
    for (const auto& token : tokens) {
        ContainerSpans container = container_at(text, span.begin);
        const ChildSpan* child = container.find(token);
        if (!child) return std::nullopt;
        span = child->value;
    }
    return span;
}

std::size_t nesting_depth(const std::string& text) {
    std::size_t depth = 0, deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '{' || c == '[') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == '}' || c == ']') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

std::size_t line_start(const std::string& text, std::size_t pos) {
    std::size_t newline = pos == 0 ? std::string::npos : text.rfind('\n', pos - 1);
    return newline == std::string::npos ? 0 : newline + 1;
}

bool first_on_line(const std::string& text, std::size_t pos) {
    for (std::size_t i = line_start(text, pos); i < pos; ++i)
        if (text[i] != ' ' && text[i] != '\t' && text[i] != '\r') return false;
    return true;
}

std::string indent_at(const std::string& text, std::size_t pos) {
    std::size_t start = line_start(text, pos);
    if (first_on_line(text, pos)) return text.substr(start, pos - start);
    return std::string(pos - start, ' ');
}

}  // namespace eclat::editor
