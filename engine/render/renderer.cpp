#include "render/renderer.hpp"

#include "core/error.hpp"
#include "graph/editor_passes.hpp"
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
    if (has_editor_passes(graph_)) {
        drawn_by_index_.clear();
        scene.world.view<MeshRenderer>().each([&](Entity e, const MeshRenderer&) {
            if (drawn_by_index_.size() <= e.index()) drawn_by_index_.resize(e.index() + 1, Entity::null());
            drawn_by_index_[e.index()] = e;
        });
    }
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

std::optional<Entity> Renderer::pick(glm::ivec2 pixel) const {
    if (!has_editor_passes(graph_))
        throw Error(SourceLocation(graph_.file),
                    "picking needs the editor's ID pass, which this pipeline lacks (add it with with_editor_passes())");
    if (!executor_->ran_last_frame(kEditorIdPass)) return std::nullopt;  // switched off, or no frame yet
    const RenderTarget& ids = executor_->targets().at(std::string(kEditorIdResource));
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= ids.size.x || pixel.y >= ids.size.y) return std::nullopt;
    // GL's rows run bottom-up; callers count from the top like the images read back.
    GLuint id = 0;
    glGetTextureSubImage(ids.texture.get(), 0, pixel.x, ids.size.y - 1 - pixel.y, 0, 1, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT,
                         sizeof(id), &id);
    if (id == 0 || id - 1 >= drawn_by_index_.size()) return std::nullopt;
    const Entity e = drawn_by_index_[id - 1];
    if (!e) return std::nullopt;
    return e;
}

const std::vector<PassTiming>& Renderer::pass_timings() const { return executor_->pass_timings(); }

}  // namespace eclat
