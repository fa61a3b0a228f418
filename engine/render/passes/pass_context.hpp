#pragma once
// What a pass executor gets: its pass as the graph executor prepared it, and the frame.
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "graph/pass_graph.hpp"
#include "graph/pass_types.hpp"
#include "graph/view_mode.hpp"
#include "render/frame/frame_builder.hpp"
#include "render/gl_object.hpp"
#include "render/gpu_scene.hpp"
#include "render/program_cache.hpp"
#include "render/render_targets.hpp"
#include "scene/scene.hpp"

namespace eclat {

struct PassContext;
using PassExecutor = void (*)(PassContext&);

// One live pass, set up by the graph executor (framebuffers per output size, read units at the
// pass's first run).
struct PassRuntime {
    const PassDesc* desc = nullptr;
    int index = -1;  // into PassGraph::passes and CompiledPassGraph::kinds
    PassKind kind = PassKind::scene;
    PassExecutor execute = nullptr;
    bool light_view = false;  // "view": "lights" or "light:N": renders shadow maps
    int light = -1;           // N of "light:N"; -1 = every shadow-casting light
    int shadow_read = -1;     // index into desc->read of the depth array a light pass wrote: the shadow maps
    std::string program;   // empty = none
    std::vector<ViewMode> only_in_views;
    GlFramebuffer framebuffer;  // empty when the pass draws to $output
    GlFramebuffer blit_source;  // blit passes: reads its one input
    std::vector<int> read_units;    // per read: the unit its named sampler is bound to (-1 = by position)
    bool read_units_known = false;  // looked up once, at the pass's first run
    bool to_output = false;
    glm::ivec2 size{0};
};

// The uniform buffers and fixed objects every frame shares.
struct FrameObjects {
    GlBuffer frame_ubo;        // the camera's view
    GlBuffer light_frame_ubo;  // a shadow pass's light view
    GlBuffer object_ubo;
    GlVertexArray empty_vao;   // fullscreen triangles: positions come from gl_VertexID
    GlSampler shadow_sampler;  // depth compare, linear: the hardware's 2×2 PCF tap
};

class LightMaps;

struct PassContext {
    const PassRuntime& pass;
    GLuint framebuffer = 0;  // bound already, with the viewport at `size`
    glm::ivec2 size{0};
    const Scene& scene;
    const FrameSettings& settings;
    const Frame& frame;
    GpuScene& gpu;
    ProgramCache& programs;
    const RenderTargets& targets;
    const FrameObjects& objects;
    LightMaps* light_maps = nullptr;  // the light-view pass's cube maps and layer framebuffers
};

}  // namespace eclat
