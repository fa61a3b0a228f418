#include "render/program_cache.hpp"

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/path_policy.hpp"
#include "render/program.hpp"
#include "render/shader_source.hpp"

namespace eclat {

std::string resolve_shader_path(const std::string& name, const std::filesystem::path& pipeline_file) {
    if (name.empty()) return name;
    std::filesystem::path p(name);
    bool file_relative = name.rfind("./", 0) == 0 || name.rfind("../", 0) == 0;
    if (p.is_absolute() || !file_relative) return p.is_absolute() ? name : (shader_directory() / p).string();
    return std::filesystem::absolute(pipeline_file.parent_path() / p).lexically_normal().string();
}

ProgramCache::ProgramCache(const PassGraph& graph) : graph_(graph) {
    for (const auto& p : graph_.programs) programs_[p.name].desc = &p;
}

bool ProgramCache::has_tessellation(const std::string& name) const { return !programs_.at(name).desc->tess_control.empty(); }

GLuint ProgramCache::get(const std::string& name, bool tessellated) {
    Variants& v = programs_.at(name);
    GlProgram& slot = tessellated ? v.tessellated : v.plain;
    if (slot) return slot.get();
    const ProgramDesc* p = v.desc;
    if (tessellated && p->tess_control.empty()) return get(name, false);
    // Each shader file is confined to the pass graph's roots (core/path_policy.hpp) before it
    // is opened: a shipped name resolves in shader_directory(), "./" and "../" by the graph.
    const PathPolicy paths = PathPolicy::for_file(graph_.file);
    auto locate = [&](const char* stage, const std::string& f) {
        if (f.empty()) return f;
        const bool file_relative = f.rfind("./", 0) == 0 || f.rfind("../", 0) == 0;
        ResolvedPath r = paths.resolve(file_relative ? std::filesystem::path(graph_.file).parent_path() : shader_directory(), f);
        if (!r.refusal.empty()) throw Error(p->where, std::string(stage) + " shader " + r.refusal);
        return resolve_shader_path(f, graph_.file);
    };
    ProgramFiles files{p->name,   locate("vertex", p->vertex),     "",
                       "",        locate("geometry", p->geometry), locate("fragment", p->fragment),
                       p->defines};
    if (tessellated) {
        files.tess_control = locate("tessControl", p->tess_control);
        files.tess_eval = locate("tessEval", p->tess_eval);
        files.defines["ECLAT_TESSELLATION"] = "1";
        // The shader's clamp on every edge's level (--limits tessellation_level, docs/limits.md).
        files.defines["ECLAT_MAX_TESS_LEVEL"] = std::to_string(limit(Limit::tessellation_level));
    }
    try {
        slot = build_program(files);
    } catch (const Error& e) {
        throw Error(p->where, e.what());
    }
    return slot.get();
}

}  // namespace eclat
