#include "render/graph_executor.hpp"

#include <algorithm>
#include <cassert>

#include "core/error.hpp"
#include "graph/editor_passes.hpp"
#include "render/filmic_texture.hpp"
#include "render/frame/shader_interface.hpp"
#include "render/passes/light_view_pass.hpp"
#include "render/passes/pass_executors.hpp"
#include "render/raster_state.hpp"

namespace eclat {

namespace {

// What compile() guarantees (graph_checks.cpp: check_output_attachment, check_light_view,
// check_light_passes, check_pass_views and the graph's "views"): the executor asserts it and
// never validates it, so `eclat graph` and `eclat render` refuse the same graphs.
[[maybe_unused]] bool graph_rules_hold(const PassGraph& graph, const CompiledPassGraph& compiled) {
    int light_passes = 0;
    for (int index : compiled.order) {
        const PassDesc& pass = graph.passes[static_cast<std::size_t>(index)];
        const bool writes_output = std::find(pass.color.begin(), pass.color.end(), kOutputResource) != pass.color.end();
        if (writes_output && ((!pass.depth.empty() && !pass.direct_output) || pass.color.size() != 1)) return false;
        if (pass.view.kind == ViewRef::Kind::light && (pass.depth.empty() || ++light_passes > 1)) return false;
        for (const auto& name : pass.only_in_views)
            if (!parse_view_mode(name)) return false;
    }
    for (const auto& name : graph.views)
        if (!parse_view_mode(name)) return false;
    return true;
}

GlBuffer make_uniform_buffer(std::size_t bytes) {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
    return GlBuffer(name);
}

FrameObjects make_frame_objects() {
    FrameObjects objects;
    objects.frame_ubo = make_uniform_buffer(sizeof(FrameBlock));
    objects.light_frame_ubo = make_uniform_buffer(sizeof(FrameBlock));
    objects.object_ubo = make_uniform_buffer(sizeof(ObjectBlock));
    GLuint sampler = 0;
    glCreateSamplers(1, &sampler);
    objects.shadow_sampler = GlSampler(sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    objects.empty_vao = GlVertexArray(vao);
    return objects;
}

bool shown_in(const PassRuntime& runtime, ViewMode view) {
    return runtime.only_in_views.empty() ||
           std::find(runtime.only_in_views.begin(), runtime.only_in_views.end(), view) != runtime.only_in_views.end();
}

}  // namespace

GraphExecutor::GraphExecutor(const PassGraph& graph, const CompiledPassGraph& compiled, bool srgb_output)
    : graph_(graph), compiled_(compiled), programs_(graph) {
    assert(graph_rules_hold(graph_, compiled_) && "compile() checks these rules");
    for (int index : compiled_.order) {
        const PassDesc& pass = graph_.passes[static_cast<std::size_t>(index)];
        auto runtime = std::make_unique<PassRuntime>();
        runtime->desc = &pass;
        runtime->index = index;
        runtime->kind = compiled_.kinds[static_cast<std::size_t>(index)];
        runtime->execute = pass_executor(runtime->kind);
        runtime->program = pass.program;
        if (pass.direct_output && srgb_output && !pass.srgb_target_program.empty()) runtime->program = pass.srgb_target_program;
        if (pass.view.kind == ViewRef::Kind::light) {
            runtime->light_view = true;
            runtime->light = pass.view.light;
        }
        for (const GraphEdge& edge : compiled_.edges) {
            if (edge.to != index) continue;
            const PassDesc& from = graph_.passes[static_cast<std::size_t>(edge.from)];
            const ResourceDesc* r = graph_.find_resource(edge.resource);
            if (from.view.kind != ViewRef::Kind::light || !r || !is_depth(r->format)) continue;
            for (std::size_t i = 0; i < pass.read.size(); ++i)
                if (pass.read[i] == edge.resource) runtime->shadow_read = static_cast<int>(i);
        }
        if (!pass.program.empty() && pass.only_in_views.empty()) programs_.get(pass.program, false);
        for (const auto& name : pass.only_in_views) runtime->only_in_views.push_back(*parse_view_mode(name));
        passes_.push_back(std::move(runtime));
    }
    for (const auto& name : graph_.views) views_.push_back(*parse_view_mode(name));
    objects_ = make_frame_objects();
    light_maps_ = std::make_unique<LightMaps>();

    std::vector<std::string> run_order, never_run;
    std::vector<bool> as_declared;
    for (const auto& runtime : passes_) {
        run_order.push_back(runtime->desc->name);
        as_declared.push_back(!runtime->desc->pass_through);
    }
    for (const PassDesc& pass : graph_.passes)
        if (std::find(run_order.begin(), run_order.end(), pass.name) == run_order.end()) never_run.push_back(pass.name);
    timer_.set_passes(std::move(run_order), std::move(as_declared), std::move(never_run));
    ran_.assign(passes_.size(), 0);

    editor_ = has_editor_passes(graph_);
    if (editor_) {
        GLuint buffer = 0;
        glCreateBuffers(1, &buffer);
        selection_ = GlBuffer(buffer);
    }
}

bool GraphExecutor::ran_last_frame(std::string_view name) const {
    for (std::size_t i = 0; i < passes_.size(); ++i)
        if (passes_[i]->desc->name == name) return ran_[i] != 0;
    return false;
}

// The selection as one bit per entity index, sized to the highest selected index; a stale
// handle (its entity destroyed, the slot perhaps reused) outlines nothing.
void GraphExecutor::upload_selection(const Scene& scene, const FrameSettings& settings) {
    selection_words_.assign(1, 0u);
    for (Entity e : settings.selected) {
        if (!scene.world.valid(e)) continue;
        const std::uint32_t word = e.index() / 32u;
        if (selection_words_.size() < word + 2u) selection_words_.resize(word + 2u, 0u);
        selection_words_[1 + word] |= 1u << (e.index() % 32u);
    }
    selection_words_[0] = static_cast<std::uint32_t>(selection_words_.size() - 1);
    glNamedBufferData(selection_.get(), static_cast<GLsizeiptr>(selection_words_.size() * sizeof(std::uint32_t)),
                      selection_words_.data(), GL_STREAM_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSelectionBufferBinding, selection_.get());
}

GraphExecutor::~GraphExecutor() = default;

void GraphExecutor::check_view(ViewMode view) const {
    if (views_.empty() || std::find(views_.begin(), views_.end(), view) != views_.end()) return;
    std::string list;
    for (const auto& v : graph_.views) list += (list.empty() ? "" : ", ") + v;
    throw Error(SourceLocation(graph_.file), "this pipeline cannot show the view '" + view_mode_name(view) + "' (it shows " +
                                                 list + "); forward.json and debug.json show every view");
}

void GraphExecutor::prepare(glm::ivec2 output_size) {
    if (targets_.allocate(graph_, compiled_, output_size)) {
        build_framebuffers(output_size);
        direct_.framebuffer.reset();
    }
}

// The direct path's scene pass draws into the output's own colour buffer with the graph's depth
// texture (graph/direct_path.hpp): a framebuffer of its own holding both, rebuilt when the
// output's colour buffer changes (a headless resize makes a new one).
GLuint GraphExecutor::direct_framebuffer(PassRuntime& runtime, const OutputTarget& output) {
    if (output.framebuffer == 0)
        throw Error(runtime.desc->where.pass, "pass '" + runtime.desc->name +
                                                  "' (direct path) cannot draw into a window's back buffer with a depth "
                                                  "texture; Renderer uses the full graph there");
    const GLuint color = output_color(output.framebuffer).name;
    if (direct_.framebuffer && direct_.output == output.framebuffer && direct_.color == color && direct_.size == output.size)
        return direct_.framebuffer.get();
    const RenderTarget& depth = targets_.at(runtime.desc->depth);
    GLenum attachment = depth.desc->format == Format::depth24_stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    direct_ = make_direct_target(output, depth.texture.get(), attachment, !runtime.desc->srgb_target_program.empty());
    if (glCheckNamedFramebufferStatus(direct_.framebuffer.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE ||
        depth.size != output.size)
        throw Error(runtime.desc->where.pass, "pass '" + runtime.desc->name + "' (direct path): the output and depth '" +
                                                  runtime.desc->depth + "' do not form a complete framebuffer");
    // The program that matches the target: an sRGB view encodes, a plain colour buffer does not.
    runtime.program = direct_.srgb ? runtime.desc->srgb_target_program : runtime.desc->program;
    return direct_.framebuffer.get();
}

std::optional<ShadowPassRequest> GraphExecutor::shadow_pass() const {
    for (const auto& runtime : passes_) {
        if (!runtime->light_view) continue;
        const RenderTarget& map = targets_.at(runtime->desc->depth);
        // Cube faces at half the 2D maps' edge: a point light's six faces then cost 1.5 layers.
        return ShadowPassRequest{runtime->light, map.size, std::max(1, map.desc->layers), std::max(1, map.size.x / 2)};
    }
    return std::nullopt;
}

void GraphExecutor::build_framebuffers(glm::ivec2 output_size) {
    for (auto& runtime : passes_) {
        const PassDesc& pass = *runtime->desc;
        runtime->framebuffer.reset();
        runtime->to_output = false;
        runtime->size = output_size;
        if (runtime->kind == PassKind::blit) {
            GLuint source = 0;
            glCreateFramebuffers(1, &source);
            runtime->blit_source = GlFramebuffer(source);
            glNamedFramebufferTexture(source, GL_COLOR_ATTACHMENT0, targets_.at(pass.read[0]).texture.get(), 0);
            glNamedFramebufferReadBuffer(source, GL_COLOR_ATTACHMENT0);
        }
        if (pass.color.size() == 1 && pass.color[0] == kOutputResource) {
            runtime->to_output = true;
            continue;
        }
        GLuint fbo = 0;
        glCreateFramebuffers(1, &fbo);
        runtime->framebuffer = GlFramebuffer(fbo);
        std::vector<GLenum> draw_buffers;
        for (std::size_t i = 0; i < pass.color.size(); ++i) {
            const RenderTarget& t = targets_.at(pass.color[i]);
            glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), t.texture.get(), 0);
            draw_buffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
            runtime->size = t.size;
        }
        if (!pass.depth.empty()) {
            const RenderTarget& t = targets_.at(pass.depth);
            GLenum attachment = t.desc->format == Format::depth24_stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
            glNamedFramebufferTexture(fbo, attachment, t.texture.get(), 0);
            if (pass.color.empty()) runtime->size = t.size;
        }
        if (draw_buffers.empty()) glNamedFramebufferDrawBuffer(fbo, GL_NONE);
        else glNamedFramebufferDrawBuffers(fbo, static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
        if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error(pass.where.pass, "pass '" + pass.name +
                                             "': its attachments do not form a complete framebuffer "
                                             "(sizes or formats disagree, or out of memory)");
    }
}

void GraphExecutor::bind_reads(PassRuntime& runtime) {
    const PassDesc& pass = *runtime.desc;
    if (!runtime.read_units_known) {
        // A named sampler binds where the program's layout(binding) puts it; a sampler2DShadow
        // also gets the depth-compare sampler object.
        GLuint program = runtime.program.empty() ? 0 : programs_.get(runtime.program, false);
        for (std::size_t i = 0; i < pass.read.size(); ++i) {
            int unit = -1;
            const std::string& name = i < pass.read_samplers.size() ? pass.read_samplers[i] : std::string();
            if (!name.empty()) {
                GLint location = program ? glGetUniformLocation(program, name.c_str()) : -1;
                if (location < 0)
                    throw Error(pass.where.read_samplers[i], "pass '" + pass.name + "' binds '" + pass.read[i] +
                                                                 "' to sampler '" + name + "', which program '" + pass.program +
                                                                 "' does not declare (or never uses)");
                glGetUniformiv(program, location, &unit);
            }
            runtime.read_units.push_back(unit);
        }
        runtime.read_units_known = true;
    }
    bool filmic_unit_taken = false;
    for (std::size_t i = 0; i < pass.read.size(); ++i) {
        GLuint texture = targets_.at(pass.read[i]).texture.get();
        int unit = runtime.read_units[i];
        GLuint target_unit = unit >= 0 ? static_cast<GLuint>(unit) : kUnitPassInput0 + static_cast<GLuint>(i);
        filmic_unit_taken = filmic_unit_taken || target_unit == kUnitFilmicLut;
        glBindTextureUnit(target_unit, texture);
        const bool shadow_unit = target_unit == kUnitShadowMaps || target_unit == kUnitPointShadowMaps;
        glBindSampler(target_unit, shadow_unit ? objects_.shadow_sampler.get() : 0);
    }
    if (runtime.shadow_read >= 0) {
        const RenderTarget& map = targets_.at(pass.read[static_cast<std::size_t>(runtime.shadow_read)]);
        glBindTextureUnit(kUnitShadowMaps, map.texture.get());
        glBindSampler(kUnitShadowMaps, objects_.shadow_sampler.get());
        glBindTextureUnit(kUnitPointShadowMaps, light_maps_->cube_texture());
        glBindSampler(kUnitPointShadowMaps, objects_.shadow_sampler.get());
    }
    // Filmic's tables on their own unit, unless this pass's seventh input took it.
    if (filmic_lut_ && !filmic_unit_taken) {
        glBindTextureUnit(kUnitFilmicLut, filmic_lut_.get());
        glBindSampler(kUnitFilmicLut, 0);
    }
}

void GraphExecutor::execute(const Scene& scene, const FrameSettings& settings, const Frame& frame, GpuScene& gpu,
                            const OutputTarget& output) {
    glNamedBufferSubData(objects_.frame_ubo.get(), 0, sizeof(FrameBlock), &frame.camera);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, objects_.frame_ubo.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kObjectBlockBinding, objects_.object_ubo.get());
    if (editor_) upload_selection(scene, settings);
    if (static_cast<int>(frame.camera.display.y + 0.5f) == static_cast<int>(ToneMapper::filmic) &&
        (!filmic_lut_ || filmic_lut_look_ != frame.filmic_look)) {
        filmic_lut_ = make_filmic_texture(filmic_tables(filmic_look_name(frame.filmic_look)));
        filmic_lut_look_ = frame.filmic_look;
    }

    timer_.collect();
    if (settings.gpu_timings) timer_.begin_frame();
    ran_.assign(passes_.size(), 0);
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        auto& runtime = passes_[i];
        if (!shown_in(*runtime, settings.view)) continue;
        // A shadow pass with no light casting this frame draws nothing; its readers are told
        // (params.z = -1) not to look at the maps.
        if (runtime->light_view && frame.shadow_renders.empty()) continue;
        // The first frame with a shadow allocates the map (render_targets.hpp, "placeholder").
        if (runtime->light_view && targets_.make_real(runtime->desc->depth)) build_framebuffers(output.size);
        ran_[i] = 1;
        if (settings.gpu_timings) timer_.begin_pass(i);
        const GLuint framebuffer = runtime->desc->direct_output ? direct_framebuffer(*runtime, output)
                                   : runtime->to_output         ? output.framebuffer
                                                                : runtime->framebuffer.get();
        const glm::ivec2 size = runtime->to_output ? output.size : runtime->size;
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glViewport(0, 0, size.x, size.y);
        apply_raster_state(runtime->desc->state);
        // Through the sRGB view the target encodes the display colour; a data view's values go
        // out as they are (shaders/include/direct_output.glsl), so the encode stays off there.
        const bool srgb_encode = runtime->desc->direct_output && direct_.srgb && frame.camera.params.z == 0;
        if (srgb_encode) glEnable(GL_FRAMEBUFFER_SRGB);
        // A light-view pass clears the layers it draws, not the whole array (64 MiB for the default
        // 4 × 2048² map, of which a scene with one sun uses a quarter).
        clear_pass_targets(*runtime->desc, graph_, !runtime->light_view);
        if (!runtime->program.empty()) glUseProgram(programs_.get(runtime->program, false));
        bind_reads(*runtime);

        PassContext context{*runtime, framebuffer, size,     scene,    settings,         frame,
                            gpu,      programs_,   targets_, objects_, light_maps_.get()};
        runtime->execute(context);
        if (srgb_encode) glDisable(GL_FRAMEBUFFER_SRGB);
        if (settings.gpu_timings) timer_.end_pass(i);
    }
    if (settings.gpu_timings) {
        timer_.end_frame();
        glFlush();  // so the queries finish while the caller prepares the next frame
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace eclat
