#pragma once
// The engine's renderer, a thin facade over its three parts: the frame builder (render/frame/,
// CPU only: camera, lights, shadow fit, draw lists, material blocks), the GPU scene
// (gpu_scene.hpp: meshes, textures, samplers, instance buffers) and the graph executor
// (graph_executor.hpp: targets, framebuffers, one executor per pass kind in render/passes/).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "graph/graph_alias.hpp"
#include "graph/direct_path.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph.hpp"
#include "platform/graphics_context.hpp"
#include "render/frame/frame_settings.hpp"
#include "render/gpu_scene.hpp"
#include "render/pass_timing.hpp"
#include "render/program_cache.hpp"  // resolve_shader_path
#include "scene/scene.hpp"

namespace eclat {

class GraphExecutor;

class Renderer {
public:
    // Builds every program of the live passes; a shader error throws with file:line.
    Renderer(GraphicsContext& context, PassGraph graph);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Uploads meshes and textures (call again after the scene's assets change). The scene keeps
    // its CPU copies, so it can be uploaded again (tests, snapshot batches, the viewer).
    void upload(const Scene& scene);
    // The same, adopting the textures uploaded while it loaded (UploadOptions::early).
    void upload(const Scene& scene, EarlyTextures& early);
    // The same, and with options.release_cpu_copies it frees the scene's CPU copies as they
    // reach the GPU (see UploadOptions). A separate overload because only it may change the
    // scene: a const Scene can never lose its pixels by accident.
    void upload(Scene& scene, const UploadOptions& options);
    // Bytes of what upload() and lazily uploaded textures put on the GPU: textures with their
    // mip chains, vertex, index and instance buffers (not the pass graph's render targets).
    std::size_t gpu_bytes() const { return gpu_.bytes(); }
    // Exchanges this renderer's upload with `other`: `eclat view`, whose scene freed its CPU
    // copies, hands the upload to the renderer of an edited pass graph, and keeps the upload of
    // the scene before a reload, until the new state has drawn a frame (apps/cli_support/live_scene).
    void swap_upload(GpuScene& other) { std::swap(gpu_, other); }
    // Draws one frame into the context's output.
    void render(const Scene& scene, const FrameSettings& settings);

    // The output image as RGBA8, top row first. Waits for the GPU.
    std::vector<std::uint8_t> read_output() const;
    // The pass graph's linearOutput resource as RGBA float, top row first.
    std::vector<float> read_linear_output() const;
    glm::ivec2 output_size() const { return context_.output().size; }

    // The full graph (what the file says, after pass-throughs); graph() and compiled() are it even
    // when frames take the direct path.
    const PassGraph& graph() const { return graph_; }
    const CompiledPassGraph& compiled() const { return compiled_; }
    // The direct-path rewrite of graph() (graph/direct_path.hpp), or why there is none.
    const DirectPathPlan& direct_path() const { return direct_plan_; }
    // Whether the last render() drew through the direct path.
    bool last_frame_direct() const { return last_direct_; }
    // Whether the last render() drew the direct path through an sRGB view of the output, the
    // target encoding (render/direct_target.hpp); false for the full graph.
    bool last_frame_srgb_target() const;
    // Which transients share a texture at the current output size, and the bytes saved.
    const AliasPlan& alias_plan() const;

    // The entity drawn at `pixel` (top-left origin, output pixels) in the last frame, read back
    // from the editor's ID pass (graph/editor_passes.hpp) as one texel; nullopt for the
    // background or outside the output. Throws Error when the graph has no editor passes.
    std::optional<Entity> pick(glm::ivec2 pixel) const;
    using PassTiming = eclat::PassTiming;
    // Every pass of the graph in execution order (then those that did not run), from the last
    // frame rendered with settings.gpu_timings; that frame's queries are read at the next
    // render(), never waited for. Empty until a measured frame has been read.
    const std::vector<PassTiming>& pass_timings() const;

private:
    GraphicsContext& context_;
    PassGraph graph_;
    CompiledPassGraph compiled_;
    // Whether a frame with these settings can take the direct path (direct_path.hpp lists when not).
    bool wants_direct(const Scene& scene, const FrameSettings& settings) const;
    GraphExecutor& full_executor();
    GraphExecutor& direct_executor();
    GraphExecutor& last_executor() const;

    std::unique_ptr<GraphExecutor> executor_;  // refers to graph_ and compiled_; built on first use
    DirectPathPlan direct_plan_;
    std::optional<CompiledPassGraph> direct_compiled_;
    std::unique_ptr<GraphExecutor> direct_executor_;  // refers to direct_plan_.direct->graph; built on first use
    bool last_direct_ = false;
    GpuScene gpu_;
    // The last frame's entities with meshes, by index: what an ID (index + 1) picks.
    std::vector<Entity> drawn_by_index_;
};

}  // namespace eclat
