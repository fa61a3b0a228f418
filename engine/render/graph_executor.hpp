#pragma once
// Runs a compiled pass graph with GL: its render targets (allocated with the alias plan),
// framebuffers, per-pass raster state and read bindings, then each live pass through the
// executor of its PassKind (render/passes/pass_executors.hpp).
#include <memory>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "graph/graph_compiler.hpp"
#include "graph/pass_graph.hpp"
#include "platform/graphics_context.hpp"
#include "render/frame/frame_builder.hpp"
#include "render/gpu_scene.hpp"
#include "render/pass_timer.hpp"
#include "render/passes/pass_context.hpp"
#include "render/direct_target.hpp"
#include "render/program_cache.hpp"
#include "render/render_targets.hpp"

namespace eclat {

class GraphExecutor {
public:
    // `graph` must outlive the executor, `compiled` is compile(graph). Builds the programs of
    // the passes that always run; a shader error throws with file:line. `srgb_output`: the
    // output takes an sRGB view (render/direct_target.hpp), so a direct pass is built with the
    // program that leaves the encode to the target (it switches if the output changes kind).
    GraphExecutor(const PassGraph& graph, const CompiledPassGraph& compiled, bool srgb_output = false);
    ~GraphExecutor();
    GraphExecutor(const GraphExecutor&) = delete;
    GraphExecutor& operator=(const GraphExecutor&) = delete;

    // Throws when the graph's "views" do not include `view` (a deferred graph has no UVs, say).
    void check_view(ViewMode view) const;
    // Allocates targets and framebuffers for `output_size` (nothing when it is unchanged).
    void prepare(glm::ivec2 output_size);
    // What the frame builder must fit a shadow view for: the light-view pass's light and map
    // size (after prepare()); nullopt when the graph has none.
    std::optional<ShadowPassRequest> shadow_pass() const;
    // Draws `frame` into `output` (prepared at its size).
    void execute(const Scene& scene, const FrameSettings& settings, const Frame& frame, GpuScene& gpu,
                 const OutputTarget& output);

    const RenderTargets& targets() const { return targets_; }
    // Per-pass GPU times of the last measured frame read back (settings.gpu_timings).
    const std::vector<PassTiming>& pass_timings() const { return timer_.timings(); }
    // Whether the pass named `name` ran in the last execute().
    bool ran_last_frame(std::string_view name) const;
    // Whether the last direct frame was drawn through an sRGB view of the output.
    bool direct_srgb() const { return direct_.srgb; }

private:
    void build_framebuffers(glm::ivec2 output_size);
    void bind_reads(PassRuntime& runtime);
    GLuint direct_framebuffer(PassRuntime& runtime, const OutputTarget& output);
    void upload_selection(const Scene& scene, const FrameSettings& settings);

    const PassGraph& graph_;
    const CompiledPassGraph& compiled_;
    ProgramCache programs_;
    std::vector<ViewMode> views_;  // the graph's "views"; empty = every view
    std::vector<std::unique_ptr<PassRuntime>> passes_;  // same order as compiled_.order
    RenderTargets targets_;
    FrameObjects objects_;
    std::unique_ptr<LightMaps> light_maps_;  // the light-view pass's cube maps and layer framebuffers
    PassTimer timer_;
    std::vector<char> ran_;     // per passes_ entry, in the last execute()
    bool editor_ = false;       // the graph has the editor's passes (graph/editor_passes.hpp)
    GlBuffer selection_;        // the outline's selection bit set (editor_outline.frag)
    std::vector<std::uint32_t> selection_words_;
    GlTexture filmic_lut_;  // made the first time a frame asks for filmic (render/filmic_texture.hpp)
    FilmicLook filmic_lut_look_ = FilmicLook::none;  // the look filmic_lut_ holds; another one remakes it
    DirectTarget direct_;
};

}  // namespace eclat
