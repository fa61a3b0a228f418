#include "cli_common.hpp"

#include <regex>

#include "core/error.hpp"
#include "core/suggest.hpp"
#include "platform/graphics_context.hpp"

namespace eclat::cli {

glm::ivec2 parse_size(const std::string& text) {
    static const std::regex re(R"((\d{1,6})[xX](\d{1,6}))");
    std::smatch m;
    if (!std::regex_match(text, m, re)) throw Error("--size: expected WIDTHxHEIGHT such as 1280x720, got '" + text + "'");
    glm::ivec2 size{std::stoi(m[1]), std::stoi(m[2])};
    try {
        check_output_size(size);
    } catch (const Error& e) {
        throw Error("--size: " + e.message());
    }
    return size;
}

ViewMode parse_view(const std::string& text) {
    if (auto mode = parse_view_mode(text)) return *mode;
    std::string list;
    for (const auto& n : view_mode_names()) list += (list.empty() ? "" : ", ") + n;
    throw Error("--view: unknown view '" + text + "'" + did_you_mean(text, view_mode_names()) + "; expected one of: " + list);
}

}  // namespace eclat::cli
