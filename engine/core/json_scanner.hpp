#pragma once
// A minimal scanner over JSON text that has already parsed, for finding where values are in the
// text: JsonDocument::locate walks pointers with it (error locations), and the editor finds the
// byte spans it splices with it (editor/core/json_spans). It trusts the text to be valid JSON.
#include <cstdlib>
#include <string>

namespace eclat {

class JsonScanner {
public:
    explicit JsonScanner(const std::string& text, std::size_t start = 0) : t_(text), i_(start) {}

    std::size_t offset() const { return i_; }
    void seek(std::size_t offset) { i_ = offset; }
    bool at_end() const { return i_ >= t_.size(); }
    // The byte at the scanner, '\0' past the end.
    char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
    void advance() { ++i_; }

    void ws() {
        while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) ++i_;
    }
    // Skips a string token (the scanner is at its opening quote) and returns its content with each
    // escape reduced to the escaped byte: enough to match plain keys. Callers that need the exact
    // key decode the token's bytes (offset before and after) with a JSON parser.
    std::string string_token() {
        std::string out;
        ++i_;  // opening quote
        while (i_ < t_.size() && t_[i_] != '"') {
            if (t_[i_] == '\\' && i_ + 1 < t_.size()) ++i_;
            out += t_[i_++];
        }
        ++i_;  // closing quote
        return out;
    }
    // Moves past the value that starts at the scanner (after leading whitespace).
    void skip_value() {
        ws();
        if (i_ >= t_.size()) return;
        char c = t_[i_];
        if (c == '"') {
            string_token();
        } else if (c == '{' || c == '[') {
            int depth = 0;
            while (i_ < t_.size()) {
                char d = t_[i_];
                if (d == '"') {
                    string_token();
                    continue;
                }
                if (d == '{' || d == '[') ++depth;
                if (d == '}' || d == ']') {
                    if (--depth == 0) {
                        ++i_;
                        return;
                    }
                }
                ++i_;
            }
        } else {
            while (i_ < t_.size() && t_[i_] != ',' && t_[i_] != '}' && t_[i_] != ']' && t_[i_] != ' ' && t_[i_] != '\n' &&
                   t_[i_] != '\r' && t_[i_] != '\t')
                ++i_;
        }
    }
    // Moves to the start of the child named `token`; false if absent.
    bool enter(const std::string& token) {
        ws();
        if (i_ >= t_.size()) return false;
        if (t_[i_] == '{') {
            ++i_;
            while (true) {
                ws();
                if (i_ >= t_.size() || t_[i_] != '"') return false;
                std::string key = string_token();
                ws();
                ++i_;  // colon
                ws();
                if (key == token) return true;
                skip_value();
                ws();
                if (i_ < t_.size() && t_[i_] == ',') {
                    ++i_;
                    continue;
                }
                return false;
            }
        }
        if (t_[i_] == '[') {
            char* end = nullptr;
            long index = std::strtol(token.c_str(), &end, 10);
            if (token.empty() || *end != '\0' || index < 0) return false;
            ++i_;
            for (long k = 0; k < index; ++k) {
                skip_value();
                ws();
                if (i_ >= t_.size() || t_[i_] != ',') return false;
                ++i_;
            }
            ws();
            return i_ < t_.size() && t_[i_] != ']';
        }
        return false;
    }

private:
    const std::string& t_;
    std::size_t i_ = 0;
};

}  // namespace eclat
