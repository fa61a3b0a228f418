#include "graph/graph_dot.hpp"

#include <filesystem>
#include <sstream>

#include "graph/resource_size.hpp"

namespace eclat {

namespace {

// A DOT string literal: names come from user files and may hold quotes or backslashes.
std::string dot_string(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + "\"";
}

// Fill colours for slots shared by several resources (Graphviz X11 names, light enough for text).
constexpr const char* kSlotColors[] = {"lightblue", "palegreen",   "khaki",         "lightpink",
                                       "plum",      "lightsalmon", "paleturquoise", "wheat"};

class DotWriter {
public:
    DotWriter(const PassGraph& desc, const CompiledPassGraph& graph, const AliasPlan& plan, glm::ivec2 output_size)
        : desc_(desc), plan_(plan), output_size_(output_size), step_of_(desc.passes.size(), -1) {
        for (std::size_t step = 0; step < graph.order.size(); ++step)
            step_of_[static_cast<std::size_t>(graph.order[step])] = static_cast<int>(step);
    }

    std::string write() {
        std::string title = std::filesystem::path(desc_.file).filename().string() + " at " + size_text(output_size_) + ": " +
                            std::to_string(plan_.bytes_aliased) + " bytes aliased, " + std::to_string(plan_.bytes_unaliased) +
                            " unaliased, " + std::to_string(plan_.slot_count) + " slots";
        out_ << "digraph pipeline {\n"
             << "  graph [rankdir=LR, labelloc=t, fontname=\"Helvetica\", label=" << dot_string(title) << "];\n"
             << "  node [fontname=\"Helvetica\"];\n"
             << "  edge [fontname=\"Helvetica\", fontsize=10];\n";
        for (std::size_t p = 0; p < desc_.passes.size(); ++p) pass_node(p);
        for (std::size_t r = 0; r < desc_.resources.size(); ++r) resource_node(r);
        out_ << "  output [shape=ellipse, peripheries=2, label=\"$output\"];\n";
        for (std::size_t p = 0; p < desc_.passes.size(); ++p) pass_edges(p);
        out_ << "}\n";
        return out_.str();
    }

private:
    static std::string size_text(glm::ivec2 size) { return std::to_string(size.x) + "x" + std::to_string(size.y); }

    bool runs(std::size_t pass) const { return step_of_[pass] >= 0; }
    static constexpr const char* kGrey = ", style=dashed, color=grey, fontcolor=grey";

    void pass_node(std::size_t p) {
        const PassDesc& pass = desc_.passes[p];
        std::string label = runs(p) ? std::to_string(step_of_[p]) + ". " + pass.name + "\n(" + pass.type + ")"
                                    : pass.name + "\n(" + pass.type + ", " + (pass.enabled ? "culled" : "disabled") + ")";
        out_ << "  p" << p << " [shape=box, label=" << dot_string(label) << (runs(p) ? "" : kGrey) << "];\n";
    }

    void resource_node(std::size_t r) {
        const ResourceDesc& res = desc_.resources[r];
        const int slot = plan_.slot_of_resource[r];
        std::string label = res.name + "\n" + std::string(format_name(res.format)) + " " +
                            size_text(resolved_size(desc_, static_cast<int>(r), output_size_));
        std::string style;
        if (res.imported) {
            label += "\nimported";
        } else if (slot < 0) {
            label += "\nnot allocated";
            style = kGrey;
        } else {
            const auto& members = plan_.slots[static_cast<std::size_t>(slot)];
            label += "\nslot " + std::to_string(slot);
            if (members.size() > 1) {
                std::string others;
                for (int other : members)
                    if (other != static_cast<int>(r))
                        others += (others.empty() ? "" : ", ") + desc_.resources[static_cast<std::size_t>(other)].name;
                label += ", aliases " + others;
                style = std::string(", style=filled, fillcolor=") +
                        kSlotColors[static_cast<std::size_t>(slot) % std::size(kSlotColors)];
            }
        }
        if (res.name == desc_.linear_output) label += "\nlinearOutput";
        out_ << "  r" << r << " [shape=ellipse, label=" << dot_string(label) << style << "];\n";
    }

    std::string node_of(const std::string& resource) const {
        if (resource == kOutputResource) return "output";
        for (std::size_t r = 0; r < desc_.resources.size(); ++r)
            if (desc_.resources[r].name == resource) return "r" + std::to_string(r);
        return dot_string(resource);  // compile() refuses unknown names; never reached after it
    }

    void edge(const std::string& from, const std::string& to, const std::string& label, bool live) {
        out_ << "  " << from << " -> " << to << " [label=" << dot_string(label) << (live ? "" : kGrey) << "];\n";
    }

    void pass_edges(std::size_t p) {
        const PassDesc& pass = desc_.passes[p];
        const std::string node = "p" + std::to_string(p);
        for (std::size_t k = 0; k < pass.read.size(); ++k) {
            std::string label = "read[" + std::to_string(k) + "]";
            if (k < pass.read_samplers.size() && !pass.read_samplers[k].empty()) label += " " + pass.read_samplers[k];
            edge(node_of(pass.read[k]), node, label, runs(p));
        }
        for (std::size_t k = 0; k < pass.color.size(); ++k)
            edge(node, node_of(pass.color[k]), "color[" + std::to_string(k) + "]", runs(p));
        if (!pass.depth.empty()) edge(node, node_of(pass.depth), "depth", runs(p));
    }

    const PassGraph& desc_;
    const AliasPlan& plan_;
    glm::ivec2 output_size_;
    std::vector<int> step_of_;  // per pass: its position in graph.order, -1 if it does not run
    std::ostringstream out_;
};

}  // namespace

std::string graph_to_dot(const PassGraph& desc, const CompiledPassGraph& graph, const AliasPlan& plan, glm::ivec2 output_size) {
    return DotWriter(desc, graph, plan, output_size).write();
}

}  // namespace eclat
