#include "render/renderer.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "graph/editor_passes.hpp"
#include "graph/pass_through.hpp"
#include "render/frame/frame_builder.hpp"
#include "render/direct_target.hpp"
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
    : context_(context), graph_(with_pass_throughs(std::move(graph))), compiled_(compile(graph_)) {
    direct_plan_ = plan_direct_path(graph_);
    if (direct_plan_.direct) direct_compiled_ = compile(direct_plan_.direct->graph);
    // Build the programs of the graph a default frame takes, so their shader errors surface here;
    // the other graph's are built when a frame first needs it (each program costs 8-65 ms on llvmpipe).
    if (direct_plan_.direct && context_.output().framebuffer != 0) {
        direct_executor();
        last_direct_ = true;
    } else {
        full_executor();
    }
}

GraphExecutor& Renderer::full_executor() {
    if (!executor_) executor_ = std::make_unique<GraphExecutor>(graph_, compiled_);
    return *executor_;
}

GraphExecutor& Renderer::direct_executor() {
    if (!direct_executor_)
        direct_executor_ = std::make_unique<GraphExecutor>(direct_plan_.direct->graph, *direct_compiled_,
                                                           output_takes_srgb_view(context_.output()));
    return *direct_executor_;
}

GraphExecutor& Renderer::last_executor() const { return last_direct_ ? *direct_executor_ : *executor_; }

bool Renderer::last_frame_srgb_target() const { return last_direct_ && direct_executor_->direct_srgb(); }

bool Renderer::wants_direct(const Scene& scene, const FrameSettings& settings) const {
    if (!direct_plan_.direct || !settings.direct_path) return false;
    if (context_.output().framebuffer == 0) return false;  // a window's back buffer takes no depth texture
    const DisplaySettings display = layered(settings.display, layered(scene.display, graph_.display));
    if (!tone_mapper_is_analytic(display.tonemap.value_or(ToneMapper::none))) return false;
    const auto& views = direct_plan_.direct->full_views;
    if (std::find(views.begin(), views.end(), view_mode_name(settings.view)) != views.end()) return false;
    // Blending onto display colours is not blending onto linear ones.
    return std::none_of(scene.materials.begin(), scene.materials.end(),
                        [](const Material& m) { return m.alpha_mode == AlphaMode::blend; });
}

Renderer::~Renderer() = default;

void Renderer::upload(const Scene& scene) { gpu_.upload(scene, nullptr, UploadOptions{}); }

void Renderer::upload(const Scene& scene, EarlyTextures& early) { gpu_.upload(scene, nullptr, UploadOptions{.early = &early}); }

void Renderer::upload(Scene& scene, const UploadOptions& options) {
    gpu_.upload(scene, options.release_cpu_copies ? &scene : nullptr, options);
}

void Renderer::render(const Scene& scene, const FrameSettings& settings) {
    const bool direct = wants_direct(scene, settings);
    GraphExecutor& executor = direct ? direct_executor() : full_executor();
    executor.check_view(settings.view);
    last_direct_ = direct;
    OutputTarget output = context_.output();
    executor.prepare(output.size);
    const Frame frame = build_frame(scene, settings, output.size, executor.shadow_pass(), graph_.display);
    executor.execute(scene, settings, frame, gpu_, output);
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
    if (last_direct_)
        throw Error(SourceLocation(graph_.file),
                    "the last frame took the direct path, which has no linear HDR image; render it with "
                    "FrameSettings::direct_path = false");
    return read_target_rgba32f(executor_->targets().at(graph_.linear_output));
}

const AliasPlan& Renderer::alias_plan() const { return last_executor().targets().alias_plan(); }

std::optional<Entity> Renderer::pick(glm::ivec2 pixel) const {
    if (!has_editor_passes(graph_))
        throw Error(SourceLocation(graph_.file),
                    "picking needs the editor's ID pass, which this pipeline lacks (add it with with_editor_passes())");
    if (!executor_ || !executor_->ran_last_frame(kEditorIdPass)) return std::nullopt;  // switched off, or no frame yet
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

const std::vector<PassTiming>& Renderer::pass_timings() const { return last_executor().pass_timings(); }

}  // namespace eclat
