#pragma once
// Small text helpers shared by the parser and the compiler's messages. Internal.
#include <string>
#include <vector>

#include "core/error.hpp"

namespace eclat::graph_detail {

inline std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
    return out;
}

inline std::string quoted(const std::string& name) { return "'" + name + "'"; }

// "file:line:col", for notes such as "first declared at ...".
inline std::string short_location(const SourceLocation& where) {
    return format_location({where.file, where.line, where.column, ""});
}

}  // namespace eclat::graph_detail
