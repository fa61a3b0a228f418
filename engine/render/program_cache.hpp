#pragma once
// The pass graph's programs, each built on first use in up to two variants.
#include <filesystem>
#include <map>
#include <string>

#include "graph/pass_graph.hpp"
#include "render/gl_object.hpp"

namespace eclat {

// Shader names in a pipeline: plain names ("phong.frag") come from the shader library
// (shaders/); names starting with ./ or ../ (or absolute) are relative to the pipeline file.
std::string resolve_shader_path(const std::string& name, const std::filesystem::path& pipeline_file);

// Variants are built on first use: a tessellated variant only when a material asks for
// tessellation, a view-only pass's program only when that view is shown (each costs 8-65 ms of
// compile time on llvmpipe). The executor builds the programs of passes that always run up
// front, so their shader errors surface before the first frame.
class ProgramCache {
public:
    // `graph` must outlive the cache (its ProgramDescs are referenced, not copied).
    explicit ProgramCache(const PassGraph& graph);

    // The program `name` (one of the graph's "programs"), with its tessellation stages when
    // `tessellated` and it has them, else as listed without them. A shader error throws with the
    // program's place in the graph file.
    GLuint get(const std::string& name, bool tessellated);
    bool has_tessellation(const std::string& name) const;

private:
    struct Variants {
        const ProgramDesc* desc = nullptr;
        GlProgram plain;        // stages as listed, tessellation stages left out
        GlProgram tessellated;  // with the tessellation stages
    };
    const PassGraph& graph_;
    std::map<std::string, Variants> programs_;
};

}  // namespace eclat
