#pragma once
// The pass graph's programs, each built on first use: the all-features program (with or without
// its tessellation stages) and the shader variants draws ask for (render/frame/shader_variant.hpp).
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "graph/pass_graph.hpp"
#include "render/frame/shader_variant.hpp"
#include "render/gl_object.hpp"
#include "render/program.hpp"

namespace eclat {

// Shader names in a pipeline: plain names ("phong.frag") come from the shader library
// (shaders/); names starting with ./ or ../ (or absolute) are relative to the pipeline file.
std::string resolve_shader_path(const std::string& name, const std::filesystem::path& pipeline_file);

// Programs are built on first use: a tessellated one only when a material asks for
// tessellation, a view-only pass's program only when that view is shown, a variant only when a
// draw needs it (each costs 8-65 ms of compile time on llvmpipe; Mesa's disk cache keeps them
// between runs). The executor builds the programs of passes that always run up front, so their
// shader errors surface before the first frame.
class ProgramCache {
public:
    // `graph` must outlive the cache (its ProgramDescs are referenced, not copied).
    explicit ProgramCache(const PassGraph& graph);

    // The all-features program `name` (one of the graph's "programs"): one program for every
    // material and light set, branching on the uniform blocks. With its tessellation stages when
    // `tessellated` and it has them, else as listed without them. A shader error throws with the
    // program's place in the graph file.
    GLuint get(const std::string& name, bool tessellated);

    // The variant of `name` for `key` (object_variant() | frame_variant(), and
    // variant::kTessellationStages for a tessellated draw), reduced to the parts its shaders read
    // (reduce_variant()); a program that reads none of them is the all-features program.
    GLuint get_variant(const std::string& name, VariantKey key);

    bool has_tessellation(const std::string& name) const;

private:
    struct Entry {
        const ProgramDesc* desc = nullptr;
        GlProgram plain;        // stages as listed, tessellation stages left out
        GlProgram tessellated;  // with the tessellation stages
        std::optional<VariantParts> parts;
        std::map<VariantKey, GlProgram> variants;  // by reduced key
    };
    ProgramFiles files_for(const Entry& entry, bool tessellated) const;
    VariantParts parts_of(Entry& entry);
    GlProgram build(const Entry& entry, const ProgramFiles& files);

    const PassGraph& graph_;
    std::map<std::string, Entry> programs_;
};

}  // namespace eclat
