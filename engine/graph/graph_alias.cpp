#include "graph/graph_alias.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "graph/resource_size.hpp"

namespace eclat {

namespace {

// What must match for two resources to share one texture.
struct TextureShape {
    Format format;
    glm::ivec2 size;
    int mips;
    int layers;

    bool operator==(const TextureShape&) const = default;
};

TextureShape shape_of(const PassGraph& desc, int resource, glm::ivec2 output_size) {
    const ResourceDesc& r = desc.resources[static_cast<std::size_t>(resource)];
    return {r.format, resolved_size(desc, resource, output_size), r.mips, r.layers};
}

struct Slot {
    TextureShape shape;
    int last = -1;         // last step of its latest resource
    bool shared = true;    // false for linearOutput's slot
};

// Resolved sizes grow with the output ("scale" up to 16, chains of them), so this is checked per
// output size, before any texture is planned or allocated.
void check_texture_sizes(const PassGraph& desc, const CompiledPassGraph& graph, glm::ivec2 output_size) {
    auto check = [&](int resource) {
        glm::ivec2 size = resolved_size(desc, resource, output_size);
        if (size.x <= kMaxTextureDimension && size.y <= kMaxTextureDimension) return;
        const ResourceDesc& r = desc.resources[static_cast<std::size_t>(resource)];
        throw Error(r.where, "resource '" + r.name + "' is " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                                 " at output size " + std::to_string(output_size.x) + "x" + std::to_string(output_size.y) +
                                 ", above the largest texture edge, " + std::to_string(kMaxTextureDimension));
    };
    for (const ResourceLifetime& span : graph.lifetimes) check(span.resource);
    for (std::size_t r = 0; r < desc.resources.size(); ++r)
        if (desc.resources[r].imported) check(static_cast<int>(r));
}

std::string mebibytes(std::size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return text;
}

}  // namespace

std::size_t texture_bytes(Format format, glm::ivec2 size, int mips, int layers) {
    std::size_t texels = 0;
    for (int level = 0; level < mips; ++level) {
        auto w = static_cast<std::size_t>(std::max(1, size.x >> std::min(level, 30)));
        auto h = static_cast<std::size_t>(std::max(1, size.y >> std::min(level, 30)));
        texels += w * h;
    }
    return texels * static_cast<std::size_t>(std::max(1, layers)) * static_cast<std::size_t>(bytes_per_pixel(format));
}

std::size_t resource_bytes(const PassGraph& desc, int resource, glm::ivec2 output_size) {
    TextureShape shape = shape_of(desc, resource, output_size);
    return texture_bytes(shape.format, shape.size, shape.mips, shape.layers);
}

AliasPlan plan_aliases(const PassGraph& desc, const CompiledPassGraph& graph, glm::ivec2 output_size) {
    check_texture_sizes(desc, graph, output_size);
    AliasPlan plan;
    plan.slot_of_resource.assign(desc.resources.size(), -1);
    std::vector<Slot> slots;
    // CompiledPassGraph::lifetimes holds exactly the live transients, sorted by first use with ties
    // in declaration order: the greedy order.
    for (const ResourceLifetime& span : graph.lifetimes) {
        const TextureShape shape = shape_of(desc, span.resource, output_size);
        const bool is_linear_output = desc.resources[static_cast<std::size_t>(span.resource)].name == desc.linear_output;
        int chosen = -1;
        for (std::size_t s = 0; s < slots.size() && !is_linear_output && chosen < 0; ++s)
            if (slots[s].shared && slots[s].shape == shape && slots[s].last < span.first) chosen = static_cast<int>(s);
        if (chosen < 0) {
            chosen = static_cast<int>(slots.size());
            slots.push_back({shape, -1, !is_linear_output});
            plan.slots.emplace_back();
            plan.bytes_aliased += texture_bytes(shape.format, shape.size, shape.mips, shape.layers);
        }
        slots[static_cast<std::size_t>(chosen)].last = span.last;
        plan.slots[static_cast<std::size_t>(chosen)].push_back(span.resource);
        plan.slot_of_resource[static_cast<std::size_t>(span.resource)] = chosen;
        plan.bytes_unaliased += texture_bytes(shape.format, shape.size, shape.mips, shape.layers);
    }
    plan.slot_count = static_cast<int>(slots.size());
    return plan;
}

std::string describe_aliases(const PassGraph& desc, const AliasPlan& plan, glm::ivec2 output_size) {
    std::ostringstream out;
    std::size_t transients = 0;
    for (const auto& members : plan.slots) transients += members.size();
    out << "aliasing at " << output_size.x << "x" << output_size.y << " (" << transients << " transient"
        << (transients == 1 ? "" : "s") << " in " << plan.slot_count << " slot" << (plan.slot_count == 1 ? "" : "s") << "):\n";
    for (std::size_t s = 0; s < plan.slots.size(); ++s) {
        const int first = plan.slots[s].front();
        const ResourceDesc& r = desc.resources[static_cast<std::size_t>(first)];
        glm::ivec2 size = resolved_size(desc, first, output_size);
        out << "  slot " << s << "  " << format_name(r.format) << " " << size.x << "x" << size.y;
        if (r.mips > 1) out << " mips " << r.mips;
        if (r.layers > 1) out << " layers " << r.layers;
        out << "  " << mebibytes(resource_bytes(desc, first, output_size)) << "  ";
        for (std::size_t k = 0; k < plan.slots[s].size(); ++k) {
            const std::string& name = desc.resources[static_cast<std::size_t>(plan.slots[s][k])].name;
            out << (k ? ", " : "") << name << (name == desc.linear_output ? " (linearOutput, never shared)" : "");
        }
        out << "\n";
    }
    const std::size_t saved = plan.bytes_unaliased - plan.bytes_aliased;
    out << "bytes: " << plan.bytes_unaliased << " unaliased, " << plan.bytes_aliased << " aliased, " << saved << " saved";
    if (plan.bytes_unaliased > 0) {
        char percent[16];
        std::snprintf(percent, sizeof percent, "%.1f%%",
                      100.0 * static_cast<double>(saved) / static_cast<double>(plan.bytes_unaliased));
        out << " (" << percent << ")";
    }
    out << "\n";
    return out.str();
}

}  // namespace eclat
