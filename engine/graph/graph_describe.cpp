// CompiledPassGraph::describe: the plan as `eclat graph` prints it.
#include <algorithm>
#include <sstream>

#include "graph/graph_compiler.hpp"
#include "graph/graph_text.hpp"

namespace eclat {

using graph_detail::join;

std::string CompiledPassGraph::describe() const {
    std::ostringstream out;
    out << "order (" << order.size() << " pass" << (order.size() == 1 ? "" : "es") << "):\n";
    for (std::size_t step = 0; step < order.size(); ++step) {
        out << "  " << step << ". " << pass_names[order[step]];
        std::vector<std::string> inputs;
        for (const auto& edge : edges)
            if (edge.to == order[step]) inputs.push_back(edge.resource + " from " + pass_names[edge.from]);
        if (!inputs.empty()) out << "  <- " << join(inputs);
        out << "\n";
    }
    if (!culled.empty()) out << "culled (no output uses them): " << join(culled) << "\n";
    if (!disabled.empty()) out << "disabled: " << join(disabled) << "\n";
    if (!passed_through.empty()) out << "disabled, copying their input to their output: " << join(passed_through) << "\n";
    if (!lifetimes.empty()) {
        std::size_t width = 0;
        for (const auto& span : lifetimes) width = std::max(width, span.name.size());
        out << "transient lifetimes (steps):\n";
        for (const auto& span : lifetimes)
            out << "  " << span.name << std::string(width - span.name.size(), ' ') << "  " << span.first << ".." << span.last
                << "\n";
    }
    return out.str();
}

}  // namespace eclat
