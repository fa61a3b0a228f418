#pragma once
// The files a pass graph was built from, for live reload: the pipeline file, the files it
// includes, and every shader (with its #includes) its programs compile.
#include <filesystem>
#include <vector>

#include "graph/pass_graph.hpp"

namespace eclat {

// The included pipeline files are those its resources, programs and passes came from (an include
// that declares none of them is not seen). Shaders are read again to follow their #includes; one
// that cannot be read (the next build reports it) contributes only its own path. Never throws.
std::vector<std::filesystem::path> pipeline_dependencies(const PassGraph& graph);

}  // namespace eclat
