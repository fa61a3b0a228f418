#include "render/pipeline_dependencies.hpp"

#include <set>

#include "core/error.hpp"
#include "render/program_cache.hpp"
#include "render/shader_source.hpp"

namespace eclat {

namespace fs = std::filesystem;

std::vector<fs::path> pipeline_dependencies(const PassGraph& graph) {
    std::vector<fs::path> out;
    std::set<fs::path> seen;
    auto add = [&](const fs::path& p) {
        if (p.empty()) return;
        std::error_code ec;
        fs::path a = fs::absolute(p, ec).lexically_normal();
        if (seen.insert(a).second) out.push_back(a);
    };
    add(graph.file);
    for (const auto& r : graph.resources) add(r.where.file);
    for (const auto& p : graph.passes) add(p.where.pass.file);
    for (const auto& program : graph.programs) {
        add(program.where.file);
        for (const std::string* stage :
             {&program.vertex, &program.tess_control, &program.tess_eval, &program.geometry, &program.fragment}) {
            if (stage->empty()) continue;
            std::string path = resolve_shader_path(*stage, graph.file);
            add(path);
            try {
                for (const std::string& f : assemble_shader(path, program.defines).files) add(f);
            } catch (const Error&) {
                // A broken include: the program build names it; the files seen so far are watched.
            }
        }
    }
    return out;
}

}  // namespace eclat
