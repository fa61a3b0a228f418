#pragma once
// Filmic's OpenColorIO tables (assets/filmic_tables.hpp) as the one RGB32F 3D texture
// include/tonemap.glsl samples on UNIT_FILMIC_LUT: slices 0…n−1 the n³ cube, slice n the curve
// (entry i at texel (i mod n, i div n); it needs curve size ≤ n², 4096 ≤ 65²), slice n+1 the
// look's table laid out alike, its last texel (n−1, n−1) 1 when there is a look, else 0, and
// the one before it the table's domain end look_max (so the table needs fewer than n² − 1 entries).
#include "assets/filmic_tables.hpp"
#include "render/gl_object.hpp"

namespace eclat {

GlTexture make_filmic_texture(const FilmicTables& tables);

}  // namespace eclat
