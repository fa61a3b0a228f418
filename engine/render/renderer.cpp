#include "render/renderer.hpp"

#include "core/error.hpp"
#include "graph/pass_through.hpp"
#include "render/frame/frame_builder.hpp"
#include "render/graph_executor.hpp"
#include "render/readback.hpp"

namespace eclat {

namespace {
PassGraph with_pass_throughs(PassGraph graph) {
    apply_pass_throughs(graph);
    return graph;
}
}  // namespace

Renderer::Renderer(GraphicsContext& context, PassGraph graph)
    : context_(context),
      graph_(with_pass_throughs(std::move(graph))),
      compiled_(compile(graph_)),
      executor_(std::make_unique<GraphExecutor>(graph_, compiled_)) {}

Renderer::~Renderer() = default;

void Renderer::upload(const Scene& scene) { gpu_.upload(scene, nullptr, UploadOptions{}); }

void Renderer::upload(Scene& scene, const UploadOptions& options) {
    gpu_.upload(scene, options.release_cpu_copies ? &scene : nullptr, options);
}

void Renderer::render(const Scene& scene, const FrameSettings& settings) {
    executor_->check_view(settings.view);
    OutputTarget output = context_.output();
    executor_->prepare(output.size);
    const Frame frame = build_frame(scene, settings, output.size, executor_->shadow_pass(), graph_.display);
    executor_->execute(scene, settings, frame, gpu_, output);
}

std::vector<std::uint8_t> Renderer::read_output() const { return read_output_rgba8(context_.output()); }

std::vector<float> Renderer::read_linear_output() const {
    if (graph_.linear_output.empty())
        throw Error(SourceLocation(graph_.file),
                    "this pipeline declares no \"linearOutput\" resource, so there is "
                    "no linear HDR image to save");
    return read_target_rgba32f(executor_->targets().at(graph_.linear_output));
}

const AliasPlan& Renderer::alias_plan() const { return executor_->targets().alias_plan(); }

std::optional<Entity> Renderer::pick(glm::ivec2) const {
    throw Error(SourceLocation(graph_.file), "picking is not implemented yet");
}

const std::vector<PassTiming>& Renderer::pass_timings() const {
    static const std::vector<PassTiming> none;
    return none;
}

}  // namespace eclat
