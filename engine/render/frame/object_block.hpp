#pragma once
// One mesh draw's ObjectBlock (std140, shaders/include/interface.glsl) from its material.
#include <array>
#include <optional>

#include <glm/mat4x4.hpp>

#include "assets/material.hpp"
#include "render/frame/shader_interface.hpp"
#include "scene/scene.hpp"

namespace eclat {

// Per map (MapKind order): false switches it off for the whole frame.
using MapSwitches = std::array<bool, kMapCount>;

// The scene's toggles ANDed with the frame's; base colour and emissive have no switch.
MapSwitches frame_map_switches(const MapToggles& scene, const MapToggles& frame);

struct ObjectDraw {
    ObjectBlock block{};
    MapSwitches bound{};  // the maps the draw samples: bind their textures (MapKind order)
    Displacement displacement = Displacement::off;  // what the draw does with its height map
};

// Everything the shaders read about one draw of `material` at `model_view`. A map is on where the
// material uses it and `switches` allows it. `displacement` (the frame's override, else the
// scene's) wins over the material's mode; without a height map on there is none.
ObjectDraw pack_object_block(const Material& material, const glm::mat4& model_view, const MapSwitches& switches,
                             std::optional<Displacement> displacement, bool instanced);

}  // namespace eclat
