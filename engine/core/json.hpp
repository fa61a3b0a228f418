#pragma once
// JSON documents that remember their text, so errors about values can name file:line:col as
// well as the JSON pointer, and a checked object reader that refuses unknown keys and wrong
// types with a message a person can act on.
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace eclat {

using Json = nlohmann::json;

class JsonDocument {
public:
    // Throws Error with file:line:col on a syntax error; "file not found" if missing.
    static JsonDocument load(const std::filesystem::path& path);
    static JsonDocument parse(std::string text, std::string file_name);

    const Json& root() const { return root_; }
    const std::string& file() const { return file_; }
    const std::string& text() const { return text_; }

    // Where the value at `pointer` starts in the text (line/col 0 if it cannot be found).
    SourceLocation locate(const std::string& pointer) const;
    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;

private:
    std::string file_;
    std::string text_;
    Json root_;
    mutable std::map<std::string, std::size_t> offsets_;  // pointer → offset of its value (locate's cache)
    mutable std::vector<std::size_t> line_starts_;        // offset of each line's first byte, built on first use
};

// Escapes one reference token for use in a JSON pointer (RFC 6901: ~ → ~0, / → ~1).
std::string pointer_token(const std::string& key);

// Reads one JSON object with type and range checks. Every key read is remembered, so
// finish() can report the first unknown key with a "did you mean".
class JsonObject {
public:
    JsonObject(const JsonDocument& doc, const Json& value, std::string pointer);

    const JsonDocument& doc() const { return *doc_; }
    const std::string& pointer() const { return pointer_; }
    const Json& json() const { return *value_; }
    std::string pointer_of(const std::string& key) const { return pointer_ + "/" + pointer_token(key); }

    bool has(const std::string& key) const;
    // The raw value (marked as known); throws if missing.
    const Json& at(const std::string& key);
    // Marks a key as known without reading it (for keys handled elsewhere).
    void allow(const std::string& key) { known_.insert(key); }

    JsonObject object(const std::string& key);
    std::string string(const std::string& key);
    std::string string(const std::string& key, const std::string& fallback);
    double number(const std::string& key, double fallback, double min, double max);
    double number(const std::string& key, double min, double max);
    int integer(const std::string& key, int fallback, int min, int max);
    bool boolean(const std::string& key, bool fallback);
    glm::vec2 vec2(const std::string& key, glm::vec2 fallback);
    glm::vec3 vec3(const std::string& key, glm::vec3 fallback);
    glm::vec4 vec4(const std::string& key, glm::vec4 fallback);
    // A string that must be one of `choices`.
    std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
    // The same check, answering with the chosen string's index in `choices` (`fallback` when the
    // key is absent), so callers map it to their enum without comparing strings again.
    int choice_index(const std::string& key, int fallback, const std::vector<std::string>& choices);

    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    // Throws on the first key that was never read or allowed.
    void finish() const;

private:
    template <int N>
    void read_floats(const std::string& key, float* out);

    const JsonDocument* doc_;
    const Json* value_;
    std::string pointer_;
    std::set<std::string> known_;
    mutable std::set<std::string> asked_;  // keys has() was asked about: "did you mean" candidates
};

// A JSON type name for messages ("number", "string", "array", ...).
std::string json_type_name(const Json& value);

// The checks behind JsonObject's readers, for values that do not come from a JsonDocument (a
// glTF extension read through tinygltf): each returns "" when `value` passes, else the message
// JsonObject would give, so every door into a parameter words its errors alike.
std::string number_problem(const Json& value, double min, double max);
std::string boolean_problem(const Json& value);
// `index` is set to the position of `value` in `choices` when it is one of them.
std::string choice_problem(const Json& value, const std::vector<std::string>& choices, int& index);

}  // namespace eclat
