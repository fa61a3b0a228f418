#pragma once
// CPU mirror of shaders/include/tonemap.glsl: the same curves, the same constants, so unit tests
// check the formulas without GL and render tests compare a pixel with them.
#include <glm/vec3.hpp>

#include "assets/filmic_tables.hpp"
#include "graph/tone_mapping.hpp"

namespace eclat {

// Linear scene-referred RGB (exposure already applied) → linear display RGB in [0, 1].
// `look` matters to filmic only.
glm::vec3 tone_map(ToneMapper mapper, glm::vec3 linear, FilmicLook look = FilmicLook::none);
glm::vec3 tone_map_neutral(glm::vec3 c);
glm::vec3 tone_map_aces(glm::vec3 c);
glm::vec3 tone_map_agx(glm::vec3 c);
// Blender's Filmic from its OCIO tables, as include/tonemap.glsl's tonemap_filmic runs it
// (tetrahedral cube, linear curves; with a look, its table then the cube again); tone_map(filmic,
// …) bakes the look's tables on first use.
glm::vec3 tone_map_filmic(const FilmicTables& tables, glm::vec3 c);

// The exact sRGB transfer function (IEC 61966-2-1) on [0, 1]-clamped input.
glm::vec3 linear_to_srgb(glm::vec3 c);

// What the output pass writes for a lit pixel: sRGB(tone_map(linear · 2^exposure)).
glm::vec3 display_encode(glm::vec3 linear, float exposure_stops, ToneMapper mapper, FilmicLook look = FilmicLook::none);

}  // namespace eclat
