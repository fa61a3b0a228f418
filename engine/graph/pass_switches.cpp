#include "graph/pass_switches.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "core/suggest.hpp"

namespace eclat {

void set_passes_enabled(PassGraph& graph, const std::map<std::string, bool>& enabled) {
    for (const auto& [name, on] : enabled) {
        auto pass = std::find_if(graph.passes.begin(), graph.passes.end(), [&](const PassDesc& p) { return p.name == name; });
        if (pass == graph.passes.end()) {
            std::vector<std::string> names;
            for (const auto& p : graph.passes) names.push_back(p.name);
            throw Error(SourceLocation(graph.file),
                        "--pass: the pipeline has no pass '" + name + "'" + did_you_mean(name, names));
        }
        pass->enabled = on;
    }
}

}  // namespace eclat
