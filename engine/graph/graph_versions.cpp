// Phases 3 and 4: resource versions (who uses whose contents) and culling.
#include "graph/graph_phases.hpp"
#include "graph/graph_text.hpp"

namespace eclat::graph_detail {

namespace {

[[noreturn]] void fail(const SourceLocation& where, const std::string& message) { throw Error(where, message); }

bool writes(const PassDesc& pass, const std::string& resource) {
    if (pass.depth == resource) return true;
    for (const auto& c : pass.color)
        if (c == resource) return true;
    return false;
}

// Why nothing before `reader` wrote `resource`, to point at the likely fix.
std::string read_before_write_hint(const PassGraph& desc, std::size_t reader, const std::string& resource) {
    for (std::size_t p = reader; p-- > 0;)
        if (writes(desc.passes[p], resource)) return " (" + quoted(desc.passes[p].name) + " writes it but is disabled)";
    for (std::size_t p = reader + 1; p < desc.passes.size(); ++p)
        if (writes(desc.passes[p], resource))
            return " (" + quoted(desc.passes[p].name) + " writes it later; a read sees the latest write declared before it)";
    return " (no pass writes it; mark it \"imported\": true if its contents come from outside the graph)";
}

class VersionBuilder {
public:
    explicit VersionBuilder(const PassGraph& desc) : desc_(desc), latest_(output_index(desc) + 1, -1) {
        graph_.produces.resize(desc.passes.size());
        graph_.consumes.resize(desc.passes.size());
    }

    VersionedGraph build() {
        for (std::size_t p = 0; p < desc_.passes.size(); ++p) {
            if (!desc_.passes[p].enabled) continue;
            add_reads(static_cast<int>(p));
            const PassDesc& pass = desc_.passes[p];
            for (const auto& c : pass.color) add_write(static_cast<int>(p), c, pass.clear_color.has_value());
            if (!pass.depth.empty()) add_write(static_cast<int>(p), pass.depth, pass.clear_depth.has_value());
        }
        mark_roots();
        return std::move(graph_);
    }

private:
    void consume(int pass, int version) {
        graph_.consumes[pass].push_back(version);
        graph_.versions[version].consumers.push_back(pass);
        graph_.hazards.emplace_back(graph_.versions[version].writer, pass);
    }

    void add_reads(int pass) {
        const PassDesc& desc_pass = desc_.passes[pass];
        for (std::size_t k = 0; k < desc_pass.read.size(); ++k) {
            int resource = resource_index(desc_, desc_pass.read[k]);
            int version = latest_[resource];
            if (version >= 0) {
                consume(pass, version);
            } else if (!is_imported(desc_, resource)) {
                SourceLocation where = k < desc_pass.where.read.size() ? desc_pass.where.read[k] : SourceLocation{};
                fail(where, "read before write: pass " + quoted(desc_pass.name) + " reads " + quoted(desc_pass.read[k]) +
                                " before any enabled pass writes it" +
                                read_before_write_hint(desc_, static_cast<std::size_t>(pass), desc_pass.read[k]));
            }
        }
    }

    // A write after an earlier one must also wait for the earlier version's readers (they must
    // see the old contents); unless it clears, it draws on top and so uses the old contents.
    void add_write(int pass, const std::string& name, bool clears) {
        int resource = resource_index(desc_, name);
        int previous = latest_[resource];
        if (previous >= 0) {
            graph_.hazards.emplace_back(graph_.versions[previous].writer, pass);
            for (int reader : graph_.versions[previous].consumers) graph_.hazards.emplace_back(reader, pass);
            if (!clears) consume(pass, previous);
        }
        latest_[resource] = static_cast<int>(graph_.versions.size());
        graph_.produces[pass].push_back(latest_[resource]);
        graph_.versions.push_back({resource, pass, {}, false});
    }

    // The final versions that leave the graph: $output, linearOutput (read back for .exr) and
    // imported resources (someone outside the graph reads them later).
    void mark_roots() {
        int output = output_index(desc_);
        if (latest_[output] < 0) {
            std::string hint;
            for (const auto& pass : desc_.passes)
                if (writes(pass, std::string(kOutputResource))) hint = " (" + quoted(pass.name) + " writes it but is disabled)";
            fail(desc_.passes_where, "no enabled pass writes '$output', the final image" +
                                         (hint.empty() ? "; give the last pass \"color\": [\"$output\"]" : hint));
        }
        for (int resource = 0; resource <= output; ++resource) {
            bool leaves = resource == output || is_imported(desc_, resource) ||
                          resource_name(desc_, resource) == desc_.linear_output;
            if (leaves && latest_[resource] >= 0) graph_.versions[latest_[resource]].is_root = true;
        }
        int linear = desc_.linear_output.empty() ? -1 : resource_index(desc_, desc_.linear_output);
        if (linear >= 0 && latest_[linear] < 0 && !is_imported(desc_, linear))
            fail(desc_.linear_output_where,
                 "linearOutput " + quoted(desc_.linear_output) + " is never written by an enabled pass");
    }

    const PassGraph& desc_;
    std::vector<int> latest_;  // per resource: its current version, -1 before the first write
    VersionedGraph graph_;
};

}  // namespace

VersionedGraph build_versions(const PassGraph& desc) { return VersionBuilder(desc).build(); }

// Filament-style reference counting: a version is referenced by its consumers (and by the
// world, if it is a root); a pass by the versions it produces. Unreferenced versions release
// their writer; a writer left with no references is culled and releases what it consumed.
std::vector<bool> live_passes(const PassGraph& desc, const VersionedGraph& graph) {
    std::vector<int> version_refs(graph.versions.size());
    std::vector<int> stack;
    for (std::size_t v = 0; v < graph.versions.size(); ++v) {
        version_refs[v] = static_cast<int>(graph.versions[v].consumers.size()) + (graph.versions[v].is_root ? 1 : 0);
        if (version_refs[v] == 0) stack.push_back(static_cast<int>(v));
    }
    std::vector<bool> live(desc.passes.size());
    std::vector<int> pass_refs(desc.passes.size());
    for (std::size_t p = 0; p < desc.passes.size(); ++p) {
        live[p] = desc.passes[p].enabled;
        pass_refs[p] = static_cast<int>(graph.produces[p].size());
    }
    while (!stack.empty()) {
        int writer = graph.versions[stack.back()].writer;
        stack.pop_back();
        if (--pass_refs[writer] > 0) continue;
        live[writer] = false;
        for (int used : graph.consumes[writer])
            if (--version_refs[used] == 0) stack.push_back(used);
    }
    return live;
}

}  // namespace eclat::graph_detail
