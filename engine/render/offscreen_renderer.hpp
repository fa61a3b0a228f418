#pragma once
// Renders scenes to images with no window: one EGL context kept across calls, so a batch of
// snapshots pays for context creation once.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "platform/graphics_context.hpp"
#include "render/renderer.hpp"

namespace eclat {

struct PhaseTimes {
    double context_ms = 0, pipeline_ms = 0, shaders_ms = 0, upload_ms = 0, draw_ms = 0, readback_ms = 0;
};

struct RenderedImage {
    glm::ivec2 size{0};
    std::vector<std::uint8_t> rgba8;  // top row first
    std::vector<float> linear_rgba;   // filled when asked for
    PhaseTimes times;
};

struct OffscreenRequest {
    glm::ivec2 size{1280, 720};
    FrameSettings frame;
    std::optional<std::filesystem::path> pipeline;  // overrides the scene's
    bool want_linear = false;
    // Switches passes on or off by name before the pipeline compiles (`--pass NAME=on|off`).
    std::map<std::string, bool> pass_enabled;
};

// Sets PassDesc::enabled of the named passes; an unknown name throws with a suggestion.
void set_passes_enabled(PipelineDesc& pipeline, const std::map<std::string, bool>& enabled);

class OffscreenRenderer {
public:
    explicit OffscreenRenderer(const HeadlessOptions& options = {});
    RenderedImage render(const Scene& scene, const OffscreenRequest& request);
    std::string description() const { return context_->description(); }
    double context_ms() const { return context_ms_; }

private:
    std::unique_ptr<HeadlessContext> context_;
    std::map<std::string, std::unique_ptr<Renderer>> renderers_;  // by pipeline file
    double context_ms_ = 0;
};

}  // namespace eclat
