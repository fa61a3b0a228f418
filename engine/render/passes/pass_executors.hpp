#pragma once
// One executor per PassKind, one file each in this folder. Adding a pass kind is one PassKind
// value and one row in engine/graph/pass_types.cpp (what the compiler checks), one file here
// defining its execute_*_pass(), and its row in kExecutors (pass_executors.cpp). The graph
// executor has already bound the pass's framebuffer, viewport, raster state, clears, program
// and reads when an executor runs.
#include "graph/pass_types.hpp"
#include "render/passes/pass_context.hpp"

namespace eclat {

void execute_scene_pass(PassContext& context);       // scene_pass.cpp
void execute_fullscreen_pass(PassContext& context);  // fullscreen_pass.cpp
void execute_blit_pass(PassContext& context);        // blit_pass.cpp
void execute_debug_pass(PassContext& context);       // debug_pass.cpp

// The executor of `kind`; throws std::logic_error for a kind with no row in kExecutors.
PassExecutor pass_executor(PassKind kind);

}  // namespace eclat
