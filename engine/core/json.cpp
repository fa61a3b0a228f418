#include "core/json.hpp"

#include <algorithm>

#include <cctype>
#include <cmath>

#include "core/file_io.hpp"
#include "core/json_pointer.hpp"
#include "core/json_scanner.hpp"
#include "core/suggest.hpp"

namespace eclat {

namespace {

struct LineCol {
    int line = 0;
    int column = 0;
};

LineCol line_col_at(const std::string& text, std::size_t offset) {
    LineCol lc{1, 1};
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++lc.line;
            lc.column = 1;
        } else {
            ++lc.column;
        }
    }
    return lc;
}

// nlohmann's error position is the last character it read. For an unexpected string, number or
// literal that is the token's last character; step back to where the token starts.
std::size_t token_start(const std::string& text, std::size_t at) {
    if (at >= text.size()) return at;
    if (text[at] == '"') {
        // The closing quote: the opening one is the nearest earlier quote not escaped by an odd
        // number of backslashes (inside a string a quote only appears escaped).
        for (std::size_t i = at; i-- > 0;) {
            if (text[i] != '"') continue;
            std::size_t slashes = 0;
            while (slashes < i && text[i - 1 - slashes] == '\\') ++slashes;
            if (slashes % 2 == 0) return i;
        }
        return at;
    }
    auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.'; };
    if (!word(text[at])) return at;
    while (at > 0 && word(text[at - 1])) --at;
    return at;
}

}  // namespace

std::string pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

std::string json_type_name(const Json& value) {
    if (value.is_number()) return "number";
    return value.type_name();
}

JsonDocument JsonDocument::load(const std::filesystem::path& path) { return parse(read_text_file(path), path.string()); }

JsonDocument JsonDocument::parse(std::string text, std::string file_name) {
    JsonDocument doc;
    doc.file_ = std::move(file_name);
    doc.text_ = std::move(text);
    try {
        doc.root_ = Json::parse(doc.text_);
    } catch (const Json::parse_error& e) {
        // nlohmann reports the byte just past the last character it read; point at that character,
        // or at the start of the token when the complaint is an unexpected (complete) token.
        std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
        std::string what = e.what();
        // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
        auto colon = what.find(": ", what.find("parse error"));
        std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
        if (reason.find("- unexpected ") != std::string::npos) at = token_start(doc.text_, at);
        LineCol lc = line_col_at(doc.text_, at);
        throw Error({doc.file_, lc.line, lc.column, ""}, "JSON syntax error: " + reason);
    } catch (const Json::exception& e) {
        // Parses that fail after the syntax is fine: a number beyond double's range ("1e309")
        // is out_of_range.406, which would otherwise escape as a non-Error and end the process.
        std::string what = e.what();
        std::string reason = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 2);
        std::size_t quote = reason.find('\'');
        std::size_t at = std::string::npos;
        if (quote != std::string::npos) {
            std::string token = reason.substr(quote + 1, reason.find('\'', quote + 1) - quote - 1);
            if (!token.empty()) at = doc.text_.find(token);
        }
        LineCol lc = at == std::string::npos ? LineCol{0, 0} : line_col_at(doc.text_, at);
        throw Error({doc.file_, lc.line, lc.column, ""}, "JSON error: " + reason);
    }
    return doc;
}

// Parsers record a location for nearly every value they read (so that later checks can name
// it), which made locating the cost of parsing: each call rescanned the text from the start.
// Offsets of the containers on the way are cached, so a pointer starts scanning from its
// nearest located ancestor, and line:col comes from a binary search over line starts.
SourceLocation JsonDocument::locate(const std::string& pointer) const {
    SourceLocation where{file_, 0, 0, pointer};
    std::vector<std::string> tokens = split_pointer(pointer);
    std::size_t depth = tokens.size();
    std::string prefix = pointer;
    std::size_t start = 0;
    while (depth > 0) {
        auto cached = offsets_.find(prefix);
        if (cached != offsets_.end()) {
            start = cached->second;
            break;
        }
        --depth;
        prefix.resize(prefix.rfind('/'));
    }
    JsonScanner scan(text_, start);
    for (std::size_t k = depth; k < tokens.size(); ++k) {
        if (!scan.enter(tokens[k])) return where;
        prefix += "/" + pointer_token(tokens[k]);
        scan.ws();
        offsets_.emplace(prefix, scan.offset());
    }
    scan.ws();
    if (line_starts_.empty()) {
        line_starts_.push_back(0);
        for (std::size_t i = 0; i < text_.size(); ++i)
            if (text_[i] == '\n') line_starts_.push_back(i + 1);
    }
    std::size_t offset = std::min(scan.offset(), text_.size());
    auto line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - 1;
    where.line = static_cast<int>(line - line_starts_.begin()) + 1;
    where.column = static_cast<int>(offset - *line) + 1;
    return where;
}

void JsonDocument::fail(const std::string& pointer, const std::string& message) const { throw Error(locate(pointer), message); }

JsonObject::JsonObject(const JsonDocument& doc, const Json& value, std::string pointer)
    : doc_(&doc), value_(&value), pointer_(std::move(pointer)) {
    if (!value.is_object()) doc.fail(pointer_, "expected an object, found " + json_type_name(value));
}

bool JsonObject::has(const std::string& key) const {
    asked_.insert(key);
    return value_->contains(key);
}

const Json& JsonObject::at(const std::string& key) {
    known_.insert(key);
    auto it = value_->find(key);
    if (it == value_->end()) doc_->fail(pointer_, "missing required key '" + key + "'");
    return *it;
}

void JsonObject::fail(const std::string& key, const std::string& message) const { doc_->fail(pointer_of(key), message); }

JsonObject JsonObject::object(const std::string& key) { return JsonObject(*doc_, at(key), pointer_of(key)); }

std::string JsonObject::string(const std::string& key) {
    const Json& v = at(key);
    if (!v.is_string()) fail(key, "expected a string, found " + json_type_name(v));
    return v.get<std::string>();
}

std::string JsonObject::string(const std::string& key, const std::string& fallback) {
    known_.insert(key);
    return has(key) ? string(key) : fallback;
}

std::string number_problem(const Json& value, double min, double max) {
    if (!value.is_number()) return "expected a number, found " + json_type_name(value);
    double d = value.get<double>();
    if (!std::isfinite(d) || d < min || d > max)
        return "value " + value.dump() + " is out of range [" + Json(min).dump() + ", " + Json(max).dump() + "]";
    return "";
}

std::string boolean_problem(const Json& value) {
    return value.is_boolean() ? "" : "expected true or false, found " + json_type_name(value);
}

std::string choice_problem(const Json& value, const std::vector<std::string>& choices, int& index) {
    if (!value.is_string()) return "expected a string, found " + json_type_name(value);
    const std::string& text = value.get_ref<const std::string&>();
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (choices[i] == text) {
            index = static_cast<int>(i);
            return "";
        }
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    return "unknown value '" + text + "'" + did_you_mean(text, choices) + "; expected one of: " + list;
}

double JsonObject::number(const std::string& key, double min, double max) {
    const Json& v = at(key);
    std::string problem = number_problem(v, min, max);
    if (!problem.empty()) fail(key, problem);
    return v.get<double>();
}

double JsonObject::number(const std::string& key, double fallback, double min, double max) {
    known_.insert(key);
    return has(key) ? number(key, min, max) : fallback;
}

int JsonObject::integer(const std::string& key, int fallback, int min, int max) {
    known_.insert(key);
    if (!has(key)) return fallback;
    const Json& v = at(key);
    if (!v.is_number_integer()) fail(key, "expected an integer, found " + (v.is_number() ? v.dump() : json_type_name(v)));
    auto i = v.get<long long>();
    if (i < min || i > max)
        fail(key, "value " + v.dump() + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return static_cast<int>(i);
}

bool JsonObject::boolean(const std::string& key, bool fallback) {
    known_.insert(key);
    if (!has(key)) return fallback;
    const Json& v = at(key);
    std::string problem = boolean_problem(v);
    if (!problem.empty()) fail(key, problem);
    return v.get<bool>();
}

template <int N>
void JsonObject::read_floats(const std::string& key, float* out) {
    const Json& v = at(key);
    if (!v.is_array() || v.size() != N)
        fail(key, "expected an array of " + std::to_string(N) + " numbers, found " +
                      (v.is_array() ? "an array of " + std::to_string(v.size()) : json_type_name(v)));
    for (int k = 0; k < N; ++k) {
        if (!v[k].is_number() || !std::isfinite(v[k].get<double>()))
            doc_->fail(pointer_of(key) + "/" + std::to_string(k), "expected a number, found " + json_type_name(v[k]));
        out[k] = v[k].get<float>();
    }
}

glm::vec2 JsonObject::vec2(const std::string& key, glm::vec2 fallback) {
    known_.insert(key);
    if (has(key)) read_floats<2>(key, &fallback.x);
    return fallback;
}

glm::vec3 JsonObject::vec3(const std::string& key, glm::vec3 fallback) {
    known_.insert(key);
    if (has(key)) read_floats<3>(key, &fallback.x);
    return fallback;
}

glm::vec4 JsonObject::vec4(const std::string& key, glm::vec4 fallback) {
    known_.insert(key);
    if (has(key)) read_floats<4>(key, &fallback.x);
    return fallback;
}

std::string JsonObject::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) {
    std::string value = string(key, fallback);
    int index = -1;
    std::string problem = choice_problem(Json(value), choices, index);
    if (!problem.empty()) fail(key, problem);
    return value;
}

int JsonObject::choice_index(const std::string& key, int fallback, const std::vector<std::string>& choices) {
    known_.insert(key);
    if (!has(key)) return fallback;
    const Json& v = at(key);
    int index = -1;
    std::string problem = choice_problem(v, choices, index);
    if (!problem.empty()) fail(key, problem);
    return index;
}

void JsonObject::finish() const {
    // Suggest from every key the reader knows of, including optional ones it only asked about.
    std::set<std::string> candidates = known_;
    candidates.insert(asked_.begin(), asked_.end());
    std::vector<std::string> known(candidates.begin(), candidates.end());
    for (auto it = value_->begin(); it != value_->end(); ++it) {
        if (known_.count(it.key()) == 0) fail(it.key(), "unknown key '" + it.key() + "'" + did_you_mean(it.key(), known));
    }
}

std::vector<std::string> split_pointer(const std::string& pointer) {
    std::vector<std::string> tokens;
    if (pointer.empty()) return tokens;
    std::size_t start = 1;
    while (start <= pointer.size()) {
        std::size_t slash = pointer.find('/', start);
        std::string raw = pointer.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        std::string token;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] == '~' && k + 1 < raw.size()) {
                token += raw[k + 1] == '1' ? '/' : '~';
                ++k;
            } else {
                token += raw[k];
            }
        }
        tokens.push_back(token);
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    return tokens;
}

}  // namespace eclat
