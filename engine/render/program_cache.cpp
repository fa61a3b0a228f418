#include "render/program_cache.hpp"

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/path_policy.hpp"
#include "graph/direct_path.hpp"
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

ProgramFiles ProgramCache::files_for(const Entry& entry, bool tessellated) const {
    const ProgramDesc* p = entry.desc;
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
    return files;
}

GlProgram ProgramCache::build(const Entry& entry, const ProgramFiles& files) {
    try {
        return build_program(files);
    } catch (const Error& e) {
        throw Error(entry.desc->where, e.what());
    }
}

// What a program's shaders read of a variant key, from their assembled text (includes expanded):
// the macros interface.glsl, lighting.glsl, tonemap.glsl and the lit view test. Custom shaders
// that include none get the all-features program whatever the draw.
VariantParts ProgramCache::parts_of(Entry& entry) {
    if (entry.parts) return *entry.parts;
    const ProgramFiles files = files_for(entry, !entry.desc->tess_control.empty());
    VariantParts parts;
    bool direct_only = false;  // the display formula sits behind #ifdef ECLAT_DIRECT_OUTPUT
    for (const std::string* f : {&files.vertex, &files.tess_control, &files.tess_eval, &files.geometry, &files.fragment}) {
        if (f->empty()) continue;
        std::string text;
        try {
            text = assemble_shader(*f, files.defines).text;
        } catch (const Error& e) {
            throw Error(entry.desc->where, e.what());
        }
        parts.object = parts.object || text.find("ECLAT_VARIANT_OBJECT") != std::string::npos;
        parts.lights = parts.lights || text.find("ECLAT_VARIANT_LIGHTS") != std::string::npos;
        parts.view = parts.view || text.find("ECLAT_VIEW_LIT") != std::string::npos;
        parts.display = parts.display || text.find("ECLAT_VARIANT_DISPLAY") != std::string::npos;
        direct_only = direct_only || text.find(kDirectOutputDefine) != std::string::npos;
    }
    // A G-buffer program lights nothing; a debug.json program shows the one view it is built for.
    const auto& d = entry.desc->defines;
    if (d.count("ECLAT_GBUFFER")) parts.lights = parts.view = false;
    if (d.count("ECLAT_FORCE_VIEW")) parts.view = false;
    if (d.count("ECLAT_DATA_OUTPUT")) parts.display = false;  // debug.json's data-view tone map pass
    // phong.frag shows the display formula only in the direct path's copy; the text above is
    // assembled without evaluating #ifdef, so the other copies would otherwise be keyed on the
    // display for nothing (one compile per tone mapper).
    if (direct_only && !d.count(kDirectOutputDefine)) parts.display = false;
    entry.parts = parts;
    return parts;
}

GLuint ProgramCache::get(const std::string& name, bool tessellated) {
    Entry& e = programs_.at(name);
    if (tessellated && e.desc->tess_control.empty()) tessellated = false;
    GlProgram& slot = tessellated ? e.tessellated : e.plain;
    if (!slot) slot = build(e, files_for(e, tessellated));
    return slot.get();
}

GLuint ProgramCache::get_variant(const std::string& name, VariantKey key) {
    Entry& e = programs_.at(name);
    const bool tessellated = (key & variant::kTessellationStages) && !e.desc->tess_control.empty();
    VariantKey reduced = reduce_variant(key, parts_of(e));
    if (reduced == 0) return get(name, tessellated);
    reduced = tessellated ? reduced | variant::kTessellationStages : reduced & ~variant::kTessellationStages;
    GlProgram& slot = e.variants[reduced];
    if (!slot) {
        ProgramFiles files = files_for(e, tessellated);
        for (auto& [define, value] : variant_defines(reduced)) files.defines[define] = value;
        files.name += " [" + describe_variant(reduced) + "]";
        slot = build(e, files);
    }
    return slot.get();
}

}  // namespace eclat
