#include "core/error.hpp"

namespace eclat {

std::string format_location(const SourceLocation& where) {
    std::string out = where.file;
    if (where.line > 0) {
        out += ":" + std::to_string(where.line);
        if (where.column > 0) out += ":" + std::to_string(where.column);
    }
    if (!where.pointer.empty()) {
        if (!out.empty()) out += ": ";
        out += where.pointer;
    }
    return out;
}

namespace {
std::string compose(const SourceLocation& where, const std::string& message) {
    std::string loc = format_location(where);
    return loc.empty() ? message : loc + ": " + message;
}
}  // namespace

Error::Error(SourceLocation where, const std::string& message)
    : std::runtime_error(compose(where, message)), where_(std::move(where)), message_(message) {}

Error::Error(const std::string& message) : std::runtime_error(message), message_(message) {}

}  // namespace eclat
