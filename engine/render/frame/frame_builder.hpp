#pragma once
// The CPU half of a frame, no GL: the camera's and the shadow pass's FrameBlocks, the map
// switches and the displacement choice every draw packs its ObjectBlock with. The graph executor
// uploads and draws what this builds; unit tests check it without a context.
#include <optional>
#include <vector>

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

// The graph's light-view pass: "view": "lights" (every shadow-casting light) or "light:N" (the
// Nth alone) into the layers of a depth-map array of `map_size` and, for point lights, the cubes
// of a cube-map array with faces of `cube_size`.
struct ShadowPassRequest {
    int light = -1;  // N: the Nth shadow-casting light in scene order; -1 = all of them
    glm::ivec2 map_size{0};
    int layers = kMaxShadowedLights;  // of the 2D array: sun and spot maps beyond it are dropped
    int cube_size = 0;
};

// One depth image the light-view pass renders: a layer of the 2D array or a face of a cube.
struct ShadowRender {
    FrameBlock block{};  // the camera's, with the light's (or the face's) view and projection
    bool cube = false;
    int layer = 0;       // 2D: the array layer; cube: cube × 6 + face (GL's layer-face order)
};

struct Frame {
    FrameBlock camera{};  // what camera-view passes and the shadow pass's readers see
    // What the light-view pass renders, 2D layers first; empty when the graph has none, shadows
    // are off or no light casts one: the pass is skipped and every light's params.z is -1.
    std::vector<ShadowRender> shadow_renders;
    int shadow_cubes = 0;    // cubes of the cube-map array those renders need
    int dropped_shadows = 0; // lights that ask for a shadow beyond kMaxShadowedLights (or the array's layers)
    MapSwitches maps{};
    std::optional<Displacement> displacement;  // the frame's override, else the scene's
    FilmicLook filmic_look = FilmicLook::none;  // the look Filmic's tables are baked for (display.y filmic)
};

// `graph_display` is the pass graph's "exposure" / "tonemap"; the scene's override it and the
// settings' (command line) override both.
Frame build_frame(const Scene& scene, const FrameSettings& settings, glm::ivec2 output_size,
                  const std::optional<ShadowPassRequest>& shadow_pass, const DisplaySettings& graph_display = {});

// The display block (FrameBlock::display) for the layered settings: 2^exposure and the mapper.
// Throws Error (at the look's source) for a Filmic look with another tone mapper.
glm::vec4 display_block(const DisplaySettings& display);

}  // namespace eclat
