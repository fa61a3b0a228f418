#pragma once
// A scene, its pipeline and the renderer drawing them, reloadable while a window shows them:
// the reload logic of `eclat view` without the window, so the reload benchmark runs it too.
// A reload that fails (a syntax error, a missing file, a shader that does not compile) leaves
// the last good scene and renderer in place, and the caller keeps drawing them.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "platform/graphics_context.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace eclat::cli {

struct LiveSceneOptions {
    std::filesystem::path scene_file;
    std::optional<std::filesystem::path> pipeline;  // overrides the scene's (--pipeline)
    std::map<std::string, bool> pass_enabled;       // --pass NAME=on|off
    // Applies the verb's scene options to a freshly loaded scene and returns its frame settings.
    std::function<FrameSettings(Scene&)> prepare = [](Scene&) { return FrameSettings{}; };
    // Loads the scene (default: load_any_scene(scene_file)); the editor loads its unsaved document.
    std::function<Scene(const std::filesystem::path&)> load;
    // Applied to each pass graph after --pass and before it compiles (the editor adds its passes).
    std::function<PassGraph(PassGraph)> adapt_graph;
    // Frees the scene's CPU copies (image pixels, mesh arrays) as they reach the GPU
    // (UploadOptions::release_cpu_copies): `eclat view`. Nothing here needs them again: a scene
    // edit loads the scene from disk, a pass-graph edit hands the upload to the new renderer, and
    // going back to the state before a reload takes back its upload. The editor keeps them: it
    // patches materials in place, and a map no upload saw is uploaded from its pixels.
    bool release_cpu_copies = false;
};

struct ReloadResult {
    bool scene = false;     // the scene was loaded again
    bool pipeline = false;  // the pass graph was loaded again and its programs rebuilt
    bool ok = true;
    std::string error;          // what failed, as `eclat: error:` prints it (empty when ok)
    std::string error_file;     // the file the error names, watched until it is fixed
    double ms = 0;              // load + build + upload time
};

class LiveScene {
public:
    // The first load: throws Error as `eclat view` always has (exit 2).
    LiveScene(GraphicsContext& context, LiveSceneOptions options);
    ~LiveScene();

    Scene& scene() { return *scene_; }
    const Scene& scene() const { return *scene_; }
    const FrameSettings& settings() const { return settings_; }
    // The editor changes the view, map switches and selection between frames; a scene reload
    // replaces them with what `prepare` returns.
    FrameSettings& settings() { return settings_; }
    Renderer& renderer() { return *renderer_; }
    // Changes whenever scene() becomes another Scene (a reload, or the one before coming back):
    // what holds a reference into the scene compares it to know when to let go.
    std::uint64_t scene_version() const { return scene_version_; }

    // Every file the current scene and pipeline were made from (what to watch).
    std::vector<std::filesystem::path> dependencies() const;

    // Loads again what `changed` touches: the scene when one of its files changed, the pass graph
    // and its programs when one of the pipeline's files or shaders did (or the scene now names
    // another pipeline). On failure everything stays as it was and the result says why.
    ReloadResult reload(const std::vector<std::filesystem::path>& changed);

    // Draws a frame. If the first frame after a reload fails (a program variant built on first
    // use does not compile), the state before the reload comes back and draws instead; the
    // error is returned. A failure with no earlier state to go back to throws.
    std::optional<ReloadResult> render();

    // Builds the renderer again for another pipeline (nullopt: the scene's own) or other --pass
    // switches: the editor's pass-graph picker and per-pass toggles. On failure the renderer and
    // the earlier choice stay, and the result says why.
    ReloadResult choose_pipeline(std::optional<std::filesystem::path> pipeline, std::map<std::string, bool> pass_enabled);
    std::filesystem::path pipeline_path() const { return pipeline_path_; }
    const std::map<std::string, bool>& pass_enabled() const { return options_.pass_enabled; }

private:
    struct Previous {
        std::unique_ptr<Scene> scene;  // null when the reload kept the scene
        FrameSettings settings;
        std::unique_ptr<Renderer> renderer;  // null when the reload kept the renderer
        std::vector<std::filesystem::path> pipeline_files;
        std::filesystem::path pipeline_path;
        // The kept renderer's upload of the scene before (a scene reload with the same renderer).
        std::unique_ptr<GpuScene> upload;
        // The new renderer drew the kept scene with the earlier renderer's upload (a pass-graph
        // reload): going back hands it back.
        bool upload_handed_over = false;
    };
    std::filesystem::path pipeline_path_for(const Scene& scene) const;
    std::unique_ptr<Renderer> build_renderer(const std::filesystem::path& pipeline) const;
    void upload();
    void restore_previous();

    GraphicsContext& context_;
    LiveSceneOptions options_;
    std::unique_ptr<Scene> scene_;
    FrameSettings settings_;
    std::unique_ptr<Renderer> renderer_;
    std::filesystem::path pipeline_path_;
    std::vector<std::filesystem::path> pipeline_files_;
    std::optional<Previous> previous_;  // until the first frame after a reload has drawn
    bool rebuild_renderer_ = false;     // inside choose_pipeline()
    std::uint64_t scene_version_ = 0;
};

}  // namespace eclat::cli
