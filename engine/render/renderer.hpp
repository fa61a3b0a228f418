#pragma once
// Executes a compiled pass graph against a scene: allocates the graph's textures for the
// output size, builds its programs, uploads the scene's meshes and textures once, and draws.
#include <chrono>
#include <filesystem>
#include <cstdint>
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <glm/mat4x4.hpp>

#include "platform/graphics_context.hpp"
#include "render/gl_object.hpp"
#include "render/gpu_mesh.hpp"
#include "graph/graph_alias.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph.hpp"
#include "scene/components.hpp"
#include "scene/scene.hpp"

namespace eclat {

// Shader names in a pipeline: plain names ("phong.frag") come from the shader library
// (shaders/); names starting with ./ or ../ (or absolute) are relative to the pipeline file.
std::string resolve_shader_path(const std::string& name, const std::filesystem::path& pipeline_file);

struct FrameSettings {
    ViewMode view = ViewMode::lit;
    MapToggles maps;                            // ANDed with the scene's toggles
    std::optional<Displacement> displacement;   // overrides scene and materials when set
    float tessellation_edge_pixels = 8.0f;      // target on-screen edge length when tessellating
    float tbn_line_length = 0.06f;              // view-space length of the TBN debug lines
};

struct UploadOptions {
    // Frees each image's pixels right after its last texture is uploaded and each mesh's vertex
    // and index arrays after its buffers, keeping what is read later (image sizes and type,
    // mesh bounds). For one-shot renders (`eclat render`): uploading the scene again throws.
    bool release_cpu_copies = false;
    // Mip chains built ahead of the texture being uploaded, on worker threads; more keeps the
    // cores busy, fewer keeps fewer CPU bytes alive. 0 = one per hardware thread.
    unsigned mip_chains_ahead = 0;
};

class Renderer {
public:
    // Builds every program of the live passes; a shader error throws with file:line.
    Renderer(GraphicsContext& context, PassGraph pipeline);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Uploads meshes and textures (call again after the scene's assets change). The scene keeps
    // its CPU copies, so it can be uploaded again (tests, snapshot batches, the viewer).
    void upload(const Scene& scene);
    // The same, and with options.release_cpu_copies it frees the scene's CPU copies as they
    // reach the GPU (see UploadOptions). A separate overload because only it may change the
    // scene: a const Scene can never lose its pixels by accident.
    void upload(Scene& scene, const UploadOptions& options);
    // Bytes of what upload() and lazily uploaded textures put on the GPU: textures with their
    // mip chains, vertex, index and instance buffers (not the pipeline's render targets).
    std::size_t gpu_bytes() const { return gpu_bytes_; }
    // Draws one frame into the context's output.
    void render(const Scene& scene, const FrameSettings& settings);

    // The output image as RGBA8, top row first. Waits for the GPU.
    std::vector<std::uint8_t> read_output() const;
    // The pipeline's linearOutput resource as RGBA float, top row first.
    std::vector<float> read_linear_output() const;
    glm::ivec2 output_size() const { return context_.output().size; }

    const PassGraph& pipeline() const { return pipeline_; }
    const CompiledPassGraph& graph() const { return graph_; }
    // Which transients share a texture at the current output size, and the bytes saved.
    const AliasPlan& alias_plan() const { return alias_plan_; }

private:
    struct Target;
    struct PassRuntime;
    void allocate_targets(glm::ivec2 output_size);
    void bind_reads(PassRuntime& runtime);
    struct LightView;
    // The frame's lights in scene order (entity creation order), as `light:N` counts them.
    std::vector<std::pair<const Light*, glm::mat4>> collect_lights(const Scene& scene) const;
    // The view and projection a shadow pass renders `light` with, fitted to the scene's bounds;
    // nullopt for lights that cast no shadows (or cannot: point lights need cube maps).
    std::optional<LightView> light_view(const Scene& scene, const Light& light, const glm::mat4& world,
                                        glm::ivec2 map_size) const;
    void draw_scene(const Scene& scene, const PassRuntime& pass, const FrameSettings& settings, const glm::mat4& view);
    GLuint texture_for(const Scene& scene, const TextureSlot& slot, bool srgb);
    // Both upload() overloads: `release` is the scene itself when its CPU copies may go.
    void upload_assets(const Scene& scene, Scene* release, const UploadOptions& options);
    // Sampling state lives in sampler objects, not in textures: one image may be sampled
    // several ways (glTF samplers are per texture, images are shared).
    GLuint sampler_object(const TextureSlot& slot);

    GraphicsContext& context_;
    PassGraph pipeline_;
    CompiledPassGraph graph_;
    // Variants are built on first use: a tessellated variant only when a material asks for
    // tessellation, a view-only pass's program only when that view is shown (each costs
    // 8-65 ms of compile time on llvmpipe). Passes that always run are built up front, so their
    // shader errors surface before the first frame.
    struct ProgramVariants {
        const ProgramDesc* desc = nullptr;
        GlProgram plain;        // stages as listed, tessellation stages left out
        GlProgram tessellated;  // with the tessellation stages
    };
    GLuint program_variant(const std::string& name, bool tessellated);
    std::vector<ViewMode> views_;  // the pipeline's "views"; empty = every view
    std::map<std::string, ProgramVariants> programs_;
    std::map<std::string, std::shared_ptr<Target>> targets_;  // by resource name; aliased resources share one
    AliasPlan alias_plan_;
    std::vector<std::unique_ptr<PassRuntime>> passes_;  // same order as graph_.order
    glm::ivec2 allocated_size_{0};
    glm::mat4 last_view_{1.0f};

    std::vector<GpuMesh> meshes_;
    std::map<std::pair<int, bool>, GlTexture> textures_;  // (Scene::images index, sRGB) → texture, full mip chain
    std::size_t gpu_bytes_ = 0;
    std::map<std::tuple<GLenum, GLenum, GLenum, GLenum>, GlSampler> samplers_;  // wrap s, wrap t, min, mag
    std::map<std::uint32_t, GlBuffer> instance_buffers_;  // by entity bits: EXT_mesh_gpu_instancing matrices
    GlBuffer identity_instance_;                          // bound for uninstanced draws
    GlBuffer frame_ubo_;        // the camera's view
    GlBuffer light_frame_ubo_;  // a shadow pass's light view
    GlBuffer object_ubo_;
    GlVertexArray empty_vao_;
    GlSampler shadow_sampler_;  // depth compare, linear: the hardware's 2×2 PCF tap
};

}  // namespace eclat
