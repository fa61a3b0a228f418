#include "graph/pass_graph.hpp"

#include <array>

namespace eclat {

namespace {

// Indexed by DrawFilter.
constexpr std::array<std::string_view, 6> kDrawFilterNames{"all",     "opaque",          "masked",
                                                           "blended", "opaqueAndMasked", "shadowCasters"};

}  // namespace

std::string_view draw_filter_name(DrawFilter filter) { return kDrawFilterNames[static_cast<std::size_t>(filter)]; }

std::vector<std::string> draw_filter_names() { return {kDrawFilterNames.begin(), kDrawFilterNames.end()}; }

const ResourceDesc* PassGraph::find_resource(std::string_view name) const {
    for (const auto& resource : resources)
        if (resource.name == name) return &resource;
    return nullptr;
}

const ProgramDesc* PassGraph::find_program(std::string_view name) const {
    for (const auto& program : programs)
        if (program.name == name) return &program;
    return nullptr;
}

}  // namespace eclat
