#pragma once
// Renders scenes to images with no window: one EGL context kept across calls, so a batch of
// snapshots pays for context creation once.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "assets/image_handoff.hpp"
#include "platform/graphics_context.hpp"
#include "render/output_texture.hpp"
#include "render/renderer.hpp"
#include "scene/scene_load_options.hpp"

namespace eclat {

struct PhaseTimes {
    double context_ms = 0, pipeline_ms = 0, shaders_ms = 0, upload_ms = 0, draw_ms = 0, readback_ms = 0;
    // Of upload_while_loading(), before this render: textures uploaded while the scene loaded,
    // and how many of them this render's upload adopted (the others were freed unused).
    double early_upload_ms = 0;
    int early_textures = 0;
    int early_adopted = 0;
};

struct RenderedImage {
    glm::ivec2 size{0};
    std::vector<std::uint8_t> rgba8;  // top row first
    std::vector<float> linear_rgba;   // filled when asked for
    PhaseTimes times;
    std::vector<double> frame_ms;  // every frame after the first when OffscreenRequest::frames > 1
    std::size_t gpu_bytes = 0;  // what the upload put on the GPU (Renderer::gpu_bytes)
    bool direct = false;        // the last frame took the pass graph's direct path (graph/direct_path.hpp)
};

struct OffscreenRequest {
    glm::ivec2 size{1280, 720};
    FrameSettings frame;
    std::optional<std::filesystem::path> pipeline;  // overrides the scene's
    bool want_linear = false;
    // Switches passes on or off by name before the pipeline compiles (`--pass NAME=on|off`).
    std::map<std::string, bool> pass_enabled;
    // Frees the scene's image pixels and mesh arrays as they reach the GPU
    // (UploadOptions::release_cpu_copies), for a scene drawn once (`eclat render`). Only the
    // render(Scene&) overload can; batches and tests that draw a scene again leave it off.
    bool release_cpu_copies = false;
    // Frames drawn (each finished with glFinish); the image is the last. The first frame is
    // PhaseTimes::draw_ms, the others go to RenderedImage::frame_ms, so a user can profile the
    // steady frame of their own scene (`eclat render --frames N --timings`).
    int frames = 1;
    // Nonzero: the caller's promise that the same id always means the same, unchanged Scene
    // object. A renderer whose last upload had this id draws without uploading again (a
    // snapshot batch drawing one cached scene with several views or cameras).
    std::uint64_t scene_id = 0;
};

class OffscreenRenderer {
public:
    explicit OffscreenRenderer(const HeadlessOptions& options = {});
    // request.release_cpu_copies needs the overload below; here it throws std::invalid_argument.
    RenderedImage render(const Scene& scene, const OffscreenRequest& request);
    RenderedImage render(Scene& scene, const OffscreenRequest& request);
    // Builds (parses, compiles, links) the pass graph's programs ahead, so a render that comes
    // while something else was loading finds them ready (eclat render does this while the scene
    // loads on another thread). False, and nothing cached, when the pipeline fails: render()
    // then reports that error itself.
    bool prepare(const std::filesystem::path& pipeline, const std::map<std::string, bool>& pass_enabled = {});
    // Accepts and serves `handoff` (assets/image_handoff.hpp) until its load finishes (images
    // decoded before this call were declined and upload with the scene): each image offered
    // is uploaded as a texture now, while the others still decode, and the next render() of
    // that scene adopts it (UploadOptions::early) instead of uploading it then. A texture no
    // map of that scene samples is freed by that render. On error, closes the handoff.
    void upload_while_loading(ImageHandoff& handoff);
    // `load(options)` on a worker thread, with a handoff in `options` that this thread serves
    // meanwhile (upload_while_loading); the scene's next render() adopts what was uploaded. A
    // load error is thrown before an upload error (it names the user's file). `free_taken`:
    // ImageHandoff's, for a bare glTF file whose CPU copies the render releases anyway.
    Scene load_uploading(const std::function<Scene(const SceneLoadOptions&)>& load, SceneLoadOptions options,
                         bool free_taken = false);
    std::string description() const { return context_->description(); }
    double context_ms() const { return context_ms_; }
    // The headless context, for callers that drive a Renderer of their own on it (the editor
    // passes' tests build graphs in code). Its own output (a renderbuffer) is theirs: render()
    // draws into an output texture of its own (output_), which the direct path views as sRGB.
    HeadlessContext& context() { return *context_; }

private:
    // `release` is the scene itself when request.release_cpu_copies allows freeing its copies.
    RenderedImage render_scene(const Scene& scene, Scene* release, const OffscreenRequest& request);
    // The cache's key for a pipeline and its switches; `file` gets the absolute pipeline path.
    static std::string cache_key(const std::filesystem::path& pipeline, const std::map<std::string, bool>& pass_enabled,
                                 std::filesystem::path& file);
    // The cached Renderer, built first (timed into `times`) when there is none.
    Renderer& renderer_for(const std::filesystem::path& pipeline, const std::map<std::string, bool>& pass_enabled,
                           PhaseTimes& times);
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<OutputTexture> output_;  // what the renderers draw into, at the request's size
    std::map<std::string, std::unique_ptr<Renderer>> renderers_;  // by pipeline file
    std::map<std::string, std::uint64_t> uploaded_ids_;            // by pipeline file: scene_id of its last upload
    double context_ms_ = 0;
    EarlyTextures early_;  // from upload_while_loading(), for the next render
    double early_upload_ms_ = 0;
    int early_textures_ = 0;
    std::map<std::string, PhaseTimes> prepared_times_;  // by key: what prepare() took, until a render reports it
};

}  // namespace eclat
