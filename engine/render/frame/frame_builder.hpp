#pragma once
// The CPU half of a frame, no GL: the camera's and the shadow pass's FrameBlocks, the map
// switches and the displacement choice every draw packs its ObjectBlock with. The graph executor
// uploads and draws what this builds; unit tests check it without a context.
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "render/frame/frame_settings.hpp"
#include "render/frame/object_block.hpp"
#include "render/frame/shader_interface.hpp"
#include "render/frame/shadow_fit.hpp"
#include "scene/scene.hpp"

namespace eclat {

glm::mat4 camera_view(const CameraSettings& camera);
// Perspective or orthographic, at the output's aspect ratio. A camera with its own aspect ratio
// keeps its field of view along the larger dimension (Blender's sensor fit Auto); one without
// keeps its vertical field of view.
glm::mat4 camera_projection(const CameraSettings& camera, glm::ivec2 output_size);
// tan(half vertical FOV) for perspective, half the view's height for orthographic, at an output
// of `output_aspect` (width / height), by the rule above.
float fitted_half_height(const CameraSettings& camera, float output_aspect);
// The aspect `--size WIDTH` alone keeps: the camera's own, else 16:9.
float camera_aspect(const CameraSettings& camera);

// The graph's light-view pass: "view": "light:N" into a depth map of `map_size`.
struct ShadowPassRequest {
    int light = 0;  // N: the Nth shadow-casting light in scene order
    glm::ivec2 map_size{0};
};

struct Frame {
    FrameBlock camera{};  // what camera-view passes and the shadow pass's readers see
    FrameBlock light{};   // what the light-view pass renders with
    // The fitted shadow view; nullopt when the graph has no light-view pass, its light casts no
    // shadow map this frame, or the scene is empty: the pass is skipped and readers are told
    // (lights[i].params.z = 0) not to sample the map.
    std::optional<LightView> shadow;
    MapSwitches maps{};
    std::optional<Displacement> displacement;  // the frame's override, else the scene's
};

// `graph_display` is the pass graph's "exposure" / "tonemap"; the scene's override it and the
// settings' (command line) override both.
Frame build_frame(const Scene& scene, const FrameSettings& settings, glm::ivec2 output_size,
                  const std::optional<ShadowPassRequest>& shadow_pass, const DisplaySettings& graph_display = {});

// The display block (FrameBlock::display) for the layered settings: 2^exposure and the mapper.
glm::vec4 display_block(const DisplaySettings& display);

}  // namespace eclat
