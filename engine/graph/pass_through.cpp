#include "graph/pass_through.hpp"

namespace eclat {

std::vector<std::string> apply_pass_throughs(PassGraph& desc) {
    std::vector<std::string> changed;
    for (PassDesc& pass : desc.passes) {
        if (pass.enabled || (pass.type != "fullscreen" && pass.type != "blit")) continue;
        if (pass.read.size() != 1 || pass.color.size() != 1 || !pass.depth.empty() || pass.read[0] == pass.color[0]) continue;
        // Integer data (the editor's entity IDs) is no image: a pass reading it is an overlay
        // such as the selection outline, and a copy of it would paint IDs over the picture.
        const ResourceDesc* input = desc.find_resource(pass.read[0]);
        if (input && is_integer(input->format)) continue;
        pass.type = "blit";
        pass.program.clear();
        pass.read_samplers.assign(pass.read.size(), "");
        pass.clear_color.reset();
        pass.clear_depth.reset();
        pass.enabled = true;
        pass.pass_through = true;
        changed.push_back(pass.name);
    }
    return changed;
}

}  // namespace eclat
