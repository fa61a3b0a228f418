#include "render/renderer.hpp"

#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <future>
#include <set>

#include "core/error.hpp"
#include "core/suggest.hpp"
#include "core/transform.hpp"
#include "assets/mipmaps.hpp"
#include "render/gpu_texture.hpp"
#include "graph/graph_alias.hpp"
#include "graph/pass_through.hpp"
#include "graph/resource_size.hpp"
#include "render/program.hpp"
#include "render/shader_source.hpp"
#include "render/shader_interface.hpp"
#include "scene/bounds.hpp"

namespace eclat {

struct Renderer::Target {
    const ResourceDesc* desc = nullptr;
    GlTexture texture;
    glm::ivec2 size{0};
};

struct Renderer::PassRuntime {
    const PassDesc* desc = nullptr;
    int index = -1;        // into PassGraph::passes and CompiledPassGraph::kinds
    int light = -1;        // "view": "light:N" — a shadow pass rendering from light N
    int shadow_read = -1;  // index into desc->read of a depth map a light pass wrote: bound as the shadow map
    std::string program;  // empty = none
    std::vector<ViewMode> only_in_views;
    GlFramebuffer framebuffer;  // empty when the pass draws to $output
    GlFramebuffer blit_source;  // blit passes: reads its one input
    std::vector<int> read_units;  // per read: the unit its named sampler is bound to (-1 = by position)
    bool read_units_known = false;  // looked up once, at the pass's first run
    bool to_output = false;
    glm::ivec2 size{0};
};

struct Renderer::LightView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    float texel_world = 0.0f;  // world-space size of one shadow-map texel near the scene's centre
};

namespace {

// Depth-buffer texels of a shadow map are compared, not read: see shadow_visibility() in
// shaders/include/lighting.glsl. These keep acne off lit surfaces at the cost of a little
// light leaking into contact shadows.
constexpr float kShadowDepthBias = 0.0005f;
constexpr float kShadowNormalOffsetTexels = 1.5f;
constexpr float kShadowPolygonOffsetFactor = 1.5f, kShadowPolygonOffsetUnits = 2.0f;
constexpr int kShadowPcfRadius = 1;  // 3×3 taps of the 2×2 compare filter

struct GlFormat {
    GLenum internal;
    bool depth;
};

GlFormat gl_format(Format f) {
    switch (f) {
        case Format::rgba8: return {GL_RGBA8, false};
        case Format::srgba8: return {GL_SRGB8_ALPHA8, false};
        case Format::rgba16f: return {GL_RGBA16F, false};
        case Format::rgba32f: return {GL_RGBA32F, false};
        case Format::r8: return {GL_R8, false};
        case Format::r16f: return {GL_R16F, false};
        case Format::rg16f: return {GL_RG16F, false};
        case Format::depth24: return {GL_DEPTH_COMPONENT24, true};
        case Format::depth32f: return {GL_DEPTH_COMPONENT32F, true};
        case Format::depth24_stencil8: return {GL_DEPTH24_STENCIL8, true};
    }
    return {GL_RGBA8, false};
}

GlBuffer make_uniform_buffer(std::size_t bytes) {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
    return GlBuffer(name);
}

GLenum gl_wrap(TextureWrap w) {
    return w == TextureWrap::clamp ? GL_CLAMP_TO_EDGE : w == TextureWrap::mirror ? GL_MIRRORED_REPEAT : GL_REPEAT;
}

SamplerSettings sampler_for(const TextureSlot& slot) {
    SamplerSettings s;
    s.wrap_s = gl_wrap(slot.wrap);
    s.wrap_t = gl_wrap(slot.wrap_t);
    s.mipmaps = slot.mipmaps;
    bool nearest = slot.filter == TextureFilter::nearest;
    s.mag_filter = nearest ? GL_NEAREST : GL_LINEAR;
    s.min_filter = slot.mipmaps ? (nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR)
                                : (nearest ? GL_NEAREST : GL_LINEAR);
    return s;
}

std::vector<std::uint8_t> flip_rows(std::vector<std::uint8_t> pixels, std::size_t row_bytes) {
    std::size_t rows = pixels.size() / row_bytes;
    for (std::size_t y = 0; y < rows / 2; ++y)
        std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row_bytes),
                         pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row_bytes),
                         pixels.begin() + static_cast<std::ptrdiff_t>((rows - 1 - y) * row_bytes));
    return pixels;
}

}  // namespace

std::string resolve_shader_path(const std::string& name, const std::filesystem::path& pipeline_file) {
    if (name.empty()) return name;
    std::filesystem::path p(name);
    bool file_relative = name.rfind("./", 0) == 0 || name.rfind("../", 0) == 0;
    if (p.is_absolute() || !file_relative) return p.is_absolute() ? name : (shader_directory() / p).string();
    return std::filesystem::absolute(pipeline_file.parent_path() / p).lexically_normal().string();
}

namespace {
PassGraph with_pass_throughs(PassGraph pipeline) {
    apply_pass_throughs(pipeline);
    return pipeline;
}
}  // namespace

Renderer::Renderer(GraphicsContext& context, PassGraph pipeline)
    : context_(context), pipeline_(with_pass_throughs(std::move(pipeline))), graph_(compile(pipeline_)) {
    for (const auto& p : pipeline_.programs) programs_[p.name].desc = &p;
    for (int index : graph_.order) {
        const PassDesc& pass = pipeline_.passes[static_cast<std::size_t>(index)];
        for (const auto& c : pass.color) {
            if (c == kOutputResource && !pass.depth.empty())
                throw Error(pass.where.depth, "pass '" + pass.name +
                                                  "' writes $output, which has no depth buffer; draw into a resource "
                                                  "and copy it to $output in a fullscreen pass");
        }
        auto runtime = std::make_unique<PassRuntime>();
        runtime->desc = &pass;
        runtime->index = index;
        runtime->program = pass.program;
        if (pass.view.kind == ViewRef::Kind::light) {
            if (pass.depth.empty())
                throw Error(pass.where.pass, "pass '" + pass.name + "' renders from a light (a shadow map) but has no "
                                             "\"depth\" attachment to render into");
            for (const auto& other : passes_)
                if (other->light >= 0)
                    throw Error(pass.where.pass, "pass '" + pass.name + "': a pipeline has one shadow-map pass for now, "
                                                 "and '" + other->desc->name + "' already renders from a light");
            runtime->light = pass.view.light;
        }
        for (const GraphEdge& edge : graph_.edges) {
            if (edge.to != index) continue;
            const PassDesc& from = pipeline_.passes[static_cast<std::size_t>(edge.from)];
            const ResourceDesc* r = pipeline_.find_resource(edge.resource);
            if (from.view.kind != ViewRef::Kind::light || !r || !is_depth(r->format)) continue;
            for (std::size_t i = 0; i < pass.read.size(); ++i)
                if (pass.read[i] == edge.resource) runtime->shadow_read = static_cast<int>(i);
        }
        if (!pass.program.empty() && pass.only_in_views.empty()) program_variant(pass.program, false);
        for (std::size_t i = 0; i < pass.only_in_views.size(); ++i) {
            auto mode = parse_view_mode(pass.only_in_views[i]);
            if (!mode)
                throw Error(pass.where.views[i], "pass '" + pass.name + "': unknown view '" + pass.only_in_views[i] + "'" +
                                                     did_you_mean(pass.only_in_views[i], view_mode_names()));
            runtime->only_in_views.push_back(*mode);
        }
        passes_.push_back(std::move(runtime));
    }
    for (std::size_t i = 0; i < pipeline_.views.size(); ++i) {
        auto mode = parse_view_mode(pipeline_.views[i]);
        if (!mode)
            throw Error(pipeline_.views_where[i], "unknown view '" + pipeline_.views[i] + "'" +
                                                      did_you_mean(pipeline_.views[i], view_mode_names()));
        views_.push_back(*mode);
    }
    frame_ubo_ = make_uniform_buffer(sizeof(FrameBlock));
    light_frame_ubo_ = make_uniform_buffer(sizeof(FrameBlock));
    object_ubo_ = make_uniform_buffer(sizeof(ObjectBlock));
    identity_instance_ = upload_instance_matrices({glm::mat4(1.0f)});
    GLuint sampler = 0;
    glCreateSamplers(1, &sampler);
    shadow_sampler_ = GlSampler(sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    empty_vao_ = GlVertexArray(vao);
}

Renderer::~Renderer() = default;

GLuint Renderer::program_variant(const std::string& name, bool tessellated) {
    ProgramVariants& v = programs_.at(name);
    GlProgram& slot = tessellated ? v.tessellated : v.plain;
    if (slot) return slot.get();
    const ProgramDesc* p = v.desc;
    if (tessellated && p->tess_control.empty()) return program_variant(name, false);
    auto locate = [&](const std::string& f) { return resolve_shader_path(f, pipeline_.file); };
    ProgramFiles files{p->name, locate(p->vertex), "", "", locate(p->geometry), locate(p->fragment), p->defines};
    if (tessellated) {
        files.tess_control = locate(p->tess_control);
        files.tess_eval = locate(p->tess_eval);
        files.defines["ECLAT_TESSELLATION"] = "1";
    }
    try {
        slot = build_program(files);
    } catch (const Error& e) {
        throw Error(p->where, e.what());
    }
    return slot.get();
}

void Renderer::allocate_targets(glm::ivec2 output_size) {
    if (output_size == allocated_size_) return;
    check_output_size(output_size);
    targets_.clear();
    // Transients whose lifetimes do not overlap share one texture (plan_aliases); imported
    // resources get their own; resources no live pass uses get none.
    alias_plan_ = plan_aliases(pipeline_, graph_, output_size);
    std::map<int, std::shared_ptr<Target>> slots;
    for (std::size_t i = 0; i < pipeline_.resources.size(); ++i) {
        const ResourceDesc& r = pipeline_.resources[i];
        int slot = alias_plan_.slot_of_resource[i];
        if (slot < 0 && !r.imported) continue;
        if (slot >= 0) {
            auto found = slots.find(slot);
            if (found != slots.end()) {
                targets_.emplace(r.name, found->second);
                continue;
            }
        }
        auto target = std::make_shared<Target>();
        target->desc = &r;
        target->size = resolved_size(pipeline_, static_cast<int>(i), output_size);
        check_output_size(target->size);
        GLuint name = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        target->texture = GlTexture(name);
        glTextureStorage2D(name, std::max(1, r.mips), gl_format(r.format).internal, target->size.x, target->size.y);
        // Pass inputs are read texel for texel; filtering would blur the analytic results.
        glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        if (slot >= 0) slots.emplace(slot, target);
        targets_.emplace(r.name, std::move(target));
    }
    for (auto& runtime : passes_) {
        const PassDesc& pass = *runtime->desc;
        runtime->framebuffer.reset();
        runtime->to_output = false;
        runtime->size = output_size;
        if (graph_.kinds[static_cast<std::size_t>(runtime->index)] == PassKind::blit) {
            GLuint source = 0;
            glCreateFramebuffers(1, &source);
            runtime->blit_source = GlFramebuffer(source);
            glNamedFramebufferTexture(source, GL_COLOR_ATTACHMENT0, targets_.at(pass.read[0])->texture.get(), 0);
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
            const Target& t = *targets_.at(pass.color[i]);
            glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), t.texture.get(), 0);
            draw_buffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
            runtime->size = t.size;
        }
        if (!pass.depth.empty()) {
            const Target& t = *targets_.at(pass.depth);
            GLenum attachment = t.desc->format == Format::depth24_stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
            glNamedFramebufferTexture(fbo, attachment, t.texture.get(), 0);
            if (pass.color.empty()) runtime->size = t.size;
        }
        if (draw_buffers.empty()) glNamedFramebufferDrawBuffer(fbo, GL_NONE);
        else glNamedFramebufferDrawBuffers(fbo, static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
        if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error(pass.where.pass, "pass '" + pass.name + "': its attachments do not form a complete framebuffer "
                                         "(sizes or formats disagree, or out of memory)");
    }
    allocated_size_ = output_size;
}

void Renderer::upload(const Scene& scene) { upload_assets(scene, nullptr, UploadOptions{}); }

void Renderer::upload(Scene& scene, const UploadOptions& options) {
    upload_assets(scene, options.release_cpu_copies ? &scene : nullptr, options);
}

void Renderer::upload_assets(const Scene& scene, Scene* release, const UploadOptions& options) {
    auto drop = [](auto& vector) { release_buffer(vector); };  // its pages too, so RSS falls now
    auto buffer_bytes = [](GLuint buffer) {
        GLint64 size = 0;
        glGetNamedBufferParameteri64v(buffer, GL_BUFFER_SIZE, &size);
        return static_cast<std::size_t>(size);
    };
    auto freed_before = [&](const std::string& what) {
        return Error({scene.file.string()}, what + " was freed by an earlier upload (UploadOptions::release_cpu_copies); "
                                                   "load the scene again to upload it again");
    };
    meshes_.clear();
    textures_.clear();
    instance_buffers_.clear();
    gpu_bytes_ = 0;

    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const MeshData& mesh = scene.meshes[i];
        // compute_bounds() leaves an empty mesh at zero bounds; a released one keeps its own.
        if (mesh.positions.empty() && (mesh.bounds_min != glm::vec3(0.0f) || mesh.bounds_max != glm::vec3(0.0f)))
            throw freed_before("mesh " + std::to_string(i));
        meshes_.push_back(upload_mesh(mesh));
        gpu_bytes_ += buffer_bytes(meshes_.back().vertices.get()) + buffer_bytes(meshes_.back().indices.get());
        if (release) {
            // Drawing reads bounds_min/max only (depth sorting, world_bounds()); they stay.
            MeshData& m = release->meshes[i];
            drop(m.positions), drop(m.normals), drop(m.tangents), drop(m.uv0), drop(m.uv1), drop(m.colors), drop(m.indices);
        }
    }
    scene.world.view<Instances>().each([&](Entity e, const Instances& instances) {
        if (instances.matrices.empty()) return;
        GlBuffer& buffer = instance_buffers_.emplace(e.bits(), upload_instance_matrices(instances.matrices)).first->second;
        gpu_bytes_ += buffer_bytes(buffer.get());
    });

    // Every map of every material, once per (image, colour space); every texture gets its full
    // mip chain and the sampler object decides whether to use it.
    std::vector<std::pair<int, bool>> keys;
    std::set<std::pair<int, bool>> queued;
    for (const auto& material : scene.materials)
        for (int k = 0; k < kMapCount; ++k) {
            const TextureSlot& slot = material.maps[k];
            auto key = std::make_pair(slot.image, is_color_map(static_cast<MapKind>(k)));
            if (slot.image < 0 || !queued.insert(key).second) continue;
            const ImageData& image = scene.images.at(static_cast<std::size_t>(slot.image));
            if (image.pixels.empty() && image.width > 0)
                throw freed_before("image " + (static_cast<std::size_t>(slot.image) < scene.image_files.size()
                                                   ? scene.image_files[static_cast<std::size_t>(slot.image)]
                                                   : std::to_string(slot.image)));
            keys.push_back(key);
        }
    // Largest first: the peak of CPU + GPU bytes comes with the last upload, when every other
    // texture is already on the GPU and only the last image is still in memory as well.
    const SamplerSettings sampler;
    auto bytes_of = [&](const std::pair<int, bool>& key) {
        return texture_bytes(scene.images[static_cast<std::size_t>(key.first)], sampler.mipmaps);
    };
    std::stable_sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) { return bytes_of(a) > bytes_of(b); });
    std::map<int, std::size_t> last_use;  // image → its last texture in `keys`
    std::vector<TextureUpload> uploads;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        last_use[keys[i].first] = i;
        uploads.push_back({&scene.images[static_cast<std::size_t>(keys[i].first)],
                           keys[i].second ? ColorSpace::srgb : ColorSpace::linear, sampler});
    }
    upload_textures(uploads, options.mip_chains_ahead, [&](std::size_t i, GlTexture texture) {
        gpu_bytes_ += texture_bytes(*uploads[i].image, uploads[i].sampler.mipmaps);
        textures_.emplace(keys[i], std::move(texture));
        if (release && last_use.at(keys[i].first) == i) drop(release->images[static_cast<std::size_t>(keys[i].first)].pixels);
    });
    // Images no map samples (a metallic-roughness texture stands in through its mean) are never
    // uploaded and nothing reads them after loading.
    if (release)
        for (auto& image : release->images) drop(image.pixels);
}

GLuint Renderer::texture_for(const Scene& scene, const TextureSlot& slot, bool srgb) {
    auto key = std::make_pair(slot.image, srgb);
    auto it = textures_.find(key);
    if (it == textures_.end()) {
        // A map upload() did not see (the materials changed since): upload it now.
        const auto index = static_cast<std::size_t>(slot.image);
        const ImageData& image = scene.images.at(index);
        if (image.pixels.empty() && image.width > 0)
            throw Error({scene.file.string()}, "image " + (index < scene.image_files.size() ? scene.image_files[index] : std::to_string(index)) +
                                                   " was freed after upload (UploadOptions::release_cpu_copies) and is "
                                                   "not on the GPU; upload the scene again after changing its materials");
        const SamplerSettings sampler;
        it = textures_.emplace(key, upload_texture(image, srgb ? ColorSpace::srgb : ColorSpace::linear, sampler)).first;
        gpu_bytes_ += texture_bytes(image, sampler.mipmaps);
    }
    return it->second.get();
}

GLuint Renderer::sampler_object(const TextureSlot& slot) {
    SamplerSettings s = sampler_for(slot);
    auto key = std::make_tuple(s.wrap_s, s.wrap_t, s.min_filter, s.mag_filter);
    auto it = samplers_.find(key);
    if (it == samplers_.end()) {
        GLuint name = 0;
        glCreateSamplers(1, &name);
        glSamplerParameteri(name, GL_TEXTURE_WRAP_S, static_cast<GLint>(s.wrap_s));
        glSamplerParameteri(name, GL_TEXTURE_WRAP_T, static_cast<GLint>(s.wrap_t));
        glSamplerParameteri(name, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(s.min_filter));
        glSamplerParameteri(name, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(s.mag_filter));
        it = samplers_.emplace(key, GlSampler(name)).first;
    }
    return it->second.get();
}

std::vector<std::pair<const Light*, glm::mat4>> Renderer::collect_lights(const Scene& scene) const {
    std::vector<std::tuple<std::uint32_t, const Light*, glm::mat4>> found;
    scene.world.view<Light, WorldTransform>().each([&](Entity e, const Light& light, const WorldTransform& world) {
        found.emplace_back(e.index(), &light, world.matrix);
    });
    // Views iterate their smallest set back to front; people count lights in file order.
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    std::vector<std::pair<const Light*, glm::mat4>> lights;
    for (const auto& [index, light, matrix] : found) lights.emplace_back(light, matrix);
    return lights;
}

std::optional<Renderer::LightView> Renderer::light_view(const Scene& scene, const Light& light, const glm::mat4& world,
                                                        glm::ivec2 map_size) const {
    if (!light.cast_shadows || light.type == LightType::point) return std::nullopt;
    Bounds bounds = world_bounds(scene);
    if (bounds.empty) return std::nullopt;
    glm::vec3 centre = bounds.centre();
    float radius = std::max(bounds.radius(), 1e-3f);
    glm::vec3 dir = glm::normalize(glm::mat3(world) * light.direction);
    glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    LightView v;
    float edge = static_cast<float>(std::max(map_size.x, map_size.y));
    if (light.type == LightType::directional) {
        // An orthographic box around the scene's bounding sphere, seen from outside it.
        glm::vec3 eye = centre - dir * (2.0f * radius);
        v.view = glm::lookAt(eye, centre, up);
        v.projection = glm::ortho(-radius, radius, -radius, radius, 0.5f * radius, 3.5f * radius);
        v.texel_world = 2.0f * radius / edge;
    } else {
        glm::vec3 eye = glm::vec3(world[3]);
        float distance = glm::length(centre - eye);
        float far_plane = distance + radius;
        float near_plane = std::max(distance - radius, far_plane * 1e-3f);
        float fov = std::min(2.0f * light.outer_cone, glm::radians(170.0f));
        v.view = glm::lookAt(eye, eye + dir, up);
        v.projection = glm::perspective(fov, 1.0f, near_plane, far_plane);
        v.texel_world = 2.0f * std::tan(0.5f * fov) * std::max(distance, near_plane) / edge;
    }
    return v;
}

void Renderer::bind_reads(PassRuntime& runtime) {
    const PassDesc& pass = *runtime.desc;
    if (!runtime.read_units_known) {
        // A named sampler binds where the program's layout(binding) puts it; a sampler2DShadow
        // also gets the depth-compare sampler object.
        GLuint program = runtime.program.empty() ? 0 : program_variant(runtime.program, false);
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
    for (std::size_t i = 0; i < pass.read.size(); ++i) {
        GLuint texture = targets_.at(pass.read[i])->texture.get();
        int unit = runtime.read_units[i];
        GLuint target_unit = unit >= 0 ? static_cast<GLuint>(unit) : kUnitPassInput0 + static_cast<GLuint>(i);
        glBindTextureUnit(target_unit, texture);
        glBindSampler(target_unit, target_unit == kUnitShadowMap ? shadow_sampler_.get() : 0);
    }
}

void Renderer::render(const Scene& scene, const FrameSettings& settings) {
    if (!views_.empty() && std::find(views_.begin(), views_.end(), settings.view) == views_.end()) {
        std::string list;
        for (const auto& v : pipeline_.views) list += (list.empty() ? "" : ", ") + v;
        throw Error(SourceLocation(pipeline_.file), "this pipeline cannot show the view '" + view_mode_name(settings.view) +
                                                        "' (it shows " + list + "); forward.json and debug.json show every view");
    }
    OutputTarget output = context_.output();
    allocate_targets(output.size);

    const CameraSettings& cam = scene.camera;
    FrameBlock frame{};
    frame.view = glm::lookAt(cam.position, cam.target, cam.up);
    float aspect = static_cast<float>(output.size.x) / static_cast<float>(output.size.y);
    frame.projection = cam.orthographic
                           ? glm::ortho(-cam.ortho_half_height * aspect, cam.ortho_half_height * aspect,
                                        -cam.ortho_half_height, cam.ortho_half_height, cam.near_plane, cam.far_plane)
                           : glm::perspective(glm::radians(cam.fov_y_degrees), aspect, cam.near_plane, cam.far_plane);
    frame.ambient = glm::vec4(scene.ambient.color * scene.ambient.intensity, 1.0f);
    auto lights = collect_lights(scene);
    int light_count = 0;
    for (const auto& [light, world] : lights) {
        if (light_count >= kMaxLights) break;
        LightBlock& block = frame.lights[light_count++];
        block.color = glm::vec4(light->color * light->intensity, light->inverse_square ? 1.0f : 0.0f);
        glm::vec3 dir = glm::normalize(glm::mat3(frame.view) * (glm::mat3(world) * light->direction));
        if (light->type == LightType::directional) {
            block.position = glm::vec4(-dir, 0.0f);
        } else {
            block.position = glm::vec4(glm::vec3(frame.view * world[3]), 1.0f);
            block.params.y = light->range;
        }
        if (light->type == LightType::spot) {
            // glTF's angular attenuation: clamp(cosθ·scale + offset, 0, 1)², linear in cosθ
            // from the outer cone (0) to the inner (1).
            float cos_outer = std::cos(light->outer_cone), cos_inner = std::cos(light->inner_cone);
            float scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
            block.spot = glm::vec4(dir, scale);
            block.params.x = -cos_outer * scale;
        }
    }

    // The shadow-map pass, if its light casts shadows this frame.
    FrameBlock light_frame = frame;
    std::optional<LightView> shadow;
    // "light:N" counts the lights that cast shadows (castShadows, directional or spot), in scene
    // order: light:0 is the first such light wherever it sits among the others.
    std::vector<int> casters;
    for (int i = 0; i < light_count; ++i)
        if (lights[static_cast<std::size_t>(i)].first->cast_shadows && lights[static_cast<std::size_t>(i)].first->type != LightType::point)
            casters.push_back(i);
    for (auto& runtime : passes_) {
        if (runtime->light < 0) continue;
        int index = -1;
        if (runtime->light < static_cast<int>(casters.size())) {
            index = casters[static_cast<std::size_t>(runtime->light)];
            const auto& [light, world] = lights[static_cast<std::size_t>(index)];
            shadow = light_view(scene, *light, world, targets_.at(runtime->desc->depth)->size);
        }
        if (shadow) {
            light_frame.view = shadow->view;
            light_frame.projection = shadow->projection;
            const glm::mat4 to_texture = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
            frame.shadow_matrix = to_texture * shadow->projection * shadow->view * glm::inverse(frame.view);
            frame.shadow_params = glm::vec4(kShadowDepthBias, kShadowNormalOffsetTexels * shadow->texel_world,
                                            static_cast<float>(kShadowPcfRadius), 1.0f);
            frame.lights[index].params.z = 1.0f;
        }
    }

    frame.params = glm::ivec4(static_cast<int>(settings.view), light_count, is_data_view(settings.view) ? 1 : 0, 0);
    frame.viewport = glm::vec4(output.size.x, output.size.y, settings.tessellation_edge_pixels, settings.tbn_line_length);
    light_frame.params = frame.params;
    glNamedBufferSubData(frame_ubo_.get(), 0, sizeof(FrameBlock), &frame);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, frame_ubo_.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kObjectBlockBinding, object_ubo_.get());
    last_view_ = frame.view;

    for (auto& runtime : passes_) {
        const PassDesc& pass = *runtime->desc;
        if (!runtime->only_in_views.empty() &&
            std::find(runtime->only_in_views.begin(), runtime->only_in_views.end(), settings.view) ==
                runtime->only_in_views.end())
            continue;
        // A shadow pass for a light that casts none this frame draws nothing; its readers are
        // told (params.z) not to look at the map.
        if (runtime->light >= 0 && !shadow) continue;
        glBindFramebuffer(GL_FRAMEBUFFER, runtime->to_output ? output.framebuffer : runtime->framebuffer.get());
        glm::ivec2 size = runtime->to_output ? output.size : runtime->size;
        glViewport(0, 0, size.x, size.y);

        const RasterState& st = pass.state;
        if (st.depth_test) glEnable(GL_DEPTH_TEST);
        else glDisable(GL_DEPTH_TEST);
        glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
        if (st.cull == Cull::none) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(st.cull == Cull::back ? GL_BACK : GL_FRONT);
        }
        if (st.blend == Blend::none) {
            glDisable(GL_BLEND);
        } else {
            glEnable(GL_BLEND);
            if (st.blend == Blend::alpha) glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            else glBlendFunc(GL_ONE, GL_ONE);
        }
        if (pass.clear_color) {
            glm::vec4 c = *pass.clear_color;
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glClearColor(c.r, c.g, c.b, c.a);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        if (pass.clear_depth) {
            glDepthMask(GL_TRUE);
            glClearDepth(*pass.clear_depth);
            glClear(GL_DEPTH_BUFFER_BIT);
            glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
        }
        if (!runtime->program.empty()) glUseProgram(program_variant(runtime->program, false));
        bind_reads(*runtime);
        if (runtime->shadow_read >= 0) {
            glBindTextureUnit(kUnitShadowMap, targets_.at(pass.read[static_cast<std::size_t>(runtime->shadow_read)])->texture.get());
            glBindSampler(kUnitShadowMap, shadow_sampler_.get());
        }

        const PassKind kind = graph_.kinds[static_cast<std::size_t>(runtime->index)];
        if (kind == PassKind::scene || kind == PassKind::debug) {
            if (runtime->light >= 0) {
                glNamedBufferSubData(light_frame_ubo_.get(), 0, sizeof(FrameBlock), &light_frame);
                glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, light_frame_ubo_.get());
                glEnable(GL_POLYGON_OFFSET_FILL);
                glPolygonOffset(kShadowPolygonOffsetFactor, kShadowPolygonOffsetUnits);
                draw_scene(scene, *runtime, settings, shadow->view);
                glDisable(GL_POLYGON_OFFSET_FILL);
                glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, frame_ubo_.get());
            } else {
                draw_scene(scene, *runtime, settings, frame.view);
            }
        } else if (kind == PassKind::fullscreen) {
            glBindVertexArray(empty_vao_.get());
            glDisable(GL_CULL_FACE);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        } else if (kind == PassKind::blit) {
            glm::ivec2 from = targets_.at(pass.read[0])->size;
            glBlitNamedFramebuffer(runtime->blit_source.get(), runtime->to_output ? output.framebuffer : runtime->framebuffer.get(),
                                   0, 0, from.x, from.y, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT,
                                   from == size ? GL_NEAREST : GL_LINEAR);
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::draw_scene(const Scene& scene, const PassRuntime& pass, const FrameSettings& settings, const glm::mat4& view) {
    const bool points = pass.desc->draw == DrawMode::points;
    const bool toggles[kMapCount] = {true, scene.maps.occlusion && settings.maps.occlusion,
                                     scene.maps.normal && settings.maps.normal, scene.maps.height && settings.maps.height,
                                     true};
    // Opaque and masked meshes first, in world order; blended ones after, farthest first.
    struct Draw {
        Entity entity;
        const MeshRenderer* renderer;
        glm::mat4 model_view;
        float depth;
    };
    std::vector<Draw> opaque, blended;
    const DrawFilter filter = pass.desc->filter;
    auto wanted = [filter](AlphaMode a) {
        switch (filter) {
            case DrawFilter::all: return true;
            case DrawFilter::opaque: return a == AlphaMode::opaque;
            case DrawFilter::masked: return a == AlphaMode::mask;
            case DrawFilter::blended: return a == AlphaMode::blend;
            // Blended materials cast no shadow: a shadow map stores one depth, not a coverage.
            case DrawFilter::opaque_and_masked:
            case DrawFilter::shadow_casters: return a != AlphaMode::blend;
        }
        return true;
    };
    scene.world.view<MeshRenderer, WorldTransform>().each([&](Entity e, const MeshRenderer& r, const WorldTransform& world) {
        if (r.mesh >= meshes_.size() || r.material >= scene.materials.size()) return;
        if (!wanted(scene.materials[r.material].alpha_mode)) return;
        glm::mat4 mv = view * world.matrix;
        const MeshData& m = scene.meshes[r.mesh];
        float depth = (mv * glm::vec4(0.5f * (m.bounds_min + m.bounds_max), 1.0f)).z;
        (scene.materials[r.material].alpha_mode == AlphaMode::blend ? blended : opaque).push_back({e, &r, mv, depth});
    });
    std::stable_sort(blended.begin(), blended.end(), [](const Draw& a, const Draw& b) { return a.depth < b.depth; });
    opaque.insert(opaque.end(), blended.begin(), blended.end());

    const RasterState& st = pass.desc->state;
    for (const Draw& d : opaque) {
        const MeshRenderer& renderer = *d.renderer;
        const Material& material = scene.materials[renderer.material];
        auto instances = instance_buffers_.find(d.entity.bits());
        const bool instanced = instances != instance_buffers_.end();
        ObjectBlock object{};
        object.model_view = d.model_view;
        object.normal_matrix = glm::mat4(glm::inverseTranspose(glm::mat3(object.model_view)));
        object.base_color_factor = material.base_color;
        object.phong = {material.phong.ka, material.phong.kd, material.phong.ks, material.phong.shininess};
        object.map_params = {material.occlusion_strength, material.normal_scale, material.height_scale,
                             material.height_offset};
        bool on[kMapCount];
        for (int k = 0; k < kMapCount; ++k) {
            const TextureSlot& slot = material.maps[k];
            on[k] = material.uses(static_cast<MapKind>(k)) && toggles[k];
            object.maps[k].state = glm::ivec4(on[k] ? 1 : 0, slot.uv_set, 0, 0);
            object.maps[k].uv_transform[0] = glm::vec4(slot.uv_transform[0], 0.0f);
            object.maps[k].uv_transform[1] = glm::vec4(slot.uv_transform[1], 0.0f);
            if (on[k]) {
                GLuint unit = kUnitBaseColor + static_cast<GLuint>(k);
                glBindTextureUnit(unit, texture_for(scene, slot, is_color_map(static_cast<MapKind>(k))));
                glBindSampler(unit, sampler_object(slot));
            }
        }
        Displacement mode = settings.displacement.value_or(scene.displacement.value_or(material.displacement));
        if (!on[static_cast<int>(MapKind::height)]) mode = Displacement::off;
        object.mode = glm::ivec4(static_cast<int>(mode), static_cast<int>(material.alpha_mode), instanced ? 1 : 0, 0);
        object.emissive = glm::vec4(material.emissive, material.alpha_cutoff);
        object.specular = glm::vec4(material.specular_tint, 0.0f, 0.0f, 0.0f);
        glNamedBufferSubData(object_ubo_.get(), 0, sizeof(ObjectBlock), &object);

        // Per-material state on top of the pass's: double-sided meshes are never culled,
        // blended ones blend and leave depth alone.
        if (material.double_sided || st.cull == Cull::none) glDisable(GL_CULL_FACE);
        else glEnable(GL_CULL_FACE);
        bool blend = material.alpha_mode == AlphaMode::blend && !points;
        if (blend) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }

        const GpuMesh& mesh = meshes_[renderer.mesh];
        glBindVertexArray(mesh.vao.get());
        glVertexArrayVertexBuffer(mesh.vao.get(), attribute::instance_binding,
                                  instanced ? instances->second.get() : identity_instance_.get(), 0, sizeof(glm::mat4));
        const GLsizei count = instanced ? static_cast<GLsizei>(scene.world.get<Instances>(d.entity).matrices.size()) : 1;
        const bool tessellate = !points && mode == Displacement::tessellated &&
                                !programs_.at(pass.program).desc->tess_control.empty();
        glUseProgram(program_variant(pass.program, tessellate));
        if (points) {
            glDrawArraysInstanced(GL_POINTS, 0, mesh.vertex_count, count);
        } else if (tessellate) {
            glPatchParameteri(GL_PATCH_VERTICES, 3);
            glDrawElementsInstanced(GL_PATCHES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
        } else {
            glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
        }
        if (blend) {
            if (st.blend == Blend::none) glDisable(GL_BLEND);
            glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
        }
    }
}

std::vector<std::uint8_t> Renderer::read_output() const {
    OutputTarget output = context_.output();
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(output.size.x) * output.size.y * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, output.framebuffer);
    if (output.framebuffer == 0) glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, output.size.x, output.size.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return flip_rows(std::move(pixels), static_cast<std::size_t>(output.size.x) * 4);
}

std::vector<float> Renderer::read_linear_output() const {
    if (pipeline_.linear_output.empty())
        throw Error(SourceLocation(pipeline_.file), "this pipeline declares no \"linearOutput\" resource, so there is "
                                                    "no linear HDR image to save");
    const Target& t = *targets_.at(pipeline_.linear_output);
    std::vector<float> pixels(static_cast<std::size_t>(t.size.x) * t.size.y * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(t.texture.get(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)),
                      pixels.data());
    std::vector<std::uint8_t> bytes(pixels.size() * sizeof(float));
    std::memcpy(bytes.data(), pixels.data(), bytes.size());
    bytes = flip_rows(std::move(bytes), static_cast<std::size_t>(t.size.x) * 4 * sizeof(float));
    std::memcpy(pixels.data(), bytes.data(), bytes.size());
    return pixels;
}

}  // namespace eclat
