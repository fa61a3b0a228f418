#pragma once
// Filmic's OpenColorIO tables (assets/filmic_tables.hpp) as the one RGB32F 3D texture
// include/tonemap.glsl samples on UNIT_FILMIC_LUT: slices 0…n−1 the n³ cube, slice n the curve
// (entry i at texel (i mod n, i div n); it needs curve size ≤ n², 4096 ≤ 65²).
#include "assets/filmic_tables.hpp"
#include "render/gl_object.hpp"

namespace eclat {

GlTexture make_filmic_texture(const FilmicTables& tables);

}  // namespace eclat
