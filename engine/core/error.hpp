#pragma once
// Errors that point at their source: every failure a user can cause names the file and the
// place (line:col for syntax, a JSON pointer for values) so the message alone is actionable.
#include <stdexcept>
#include <string>

namespace eclat {

struct SourceLocation {
    SourceLocation() = default;
    SourceLocation(std::string file_name, int line_number = 0, int column_number = 0, std::string json_pointer = {})
        : file(std::move(file_name)), line(line_number), column(column_number), pointer(std::move(json_pointer)) {}

    std::string file;     // path as the user gave it (or resolved); empty if none
    int line = 0;         // 1-based; 0 = unknown
    int column = 0;       // 1-based; 0 = unknown
    std::string pointer;  // RFC 6901 JSON pointer; empty if not a JSON value
};

// Formats as "file:line:col: pointer: message", leaving out the parts that are unknown.
std::string format_location(const SourceLocation& where);

class Error : public std::runtime_error {
public:
    Error(SourceLocation where, const std::string& message);
    explicit Error(const std::string& message);

    const SourceLocation& where() const noexcept { return where_; }
    const std::string& message() const noexcept { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

}  // namespace eclat
