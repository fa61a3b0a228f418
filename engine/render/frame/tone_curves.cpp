#include "render/frame/tone_curves.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/mat3x3.hpp>

namespace eclat {

namespace {
// GLSL's mat3(c0, c1, c2) takes columns; glm's constructor does too, so the constants below read
// exactly as in tonemap.glsl.
glm::mat3 columns(glm::vec3 c0, glm::vec3 c1, glm::vec3 c2) { return glm::mat3(c0, c1, c2); }
}  // namespace

glm::vec3 tone_map_neutral(glm::vec3 c) {
    // Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral): identity below 0.76 apart from
    // a small black offset, then the peak channel compresses towards 1 and desaturates.
    const float start_compression = 0.8f - 0.04f, desaturation = 0.15f;
    float x = std::min(c.r, std::min(c.g, c.b));
    float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    c -= offset;
    float peak = std::max(c.r, std::max(c.g, c.b));
    if (peak < start_compression) return c;
    const float d = 1.0f - start_compression;
    float new_peak = 1.0f - d * d / (peak + d - start_compression);
    c *= new_peak / peak;
    float g = 1.0f - 1.0f / (desaturation * (peak - new_peak) + 1.0f);
    return glm::mix(c, glm::vec3(new_peak), g);
}

glm::vec3 tone_map_aces(glm::vec3 c) {
    // Stephen Hill's fit of the ACES RRT + sRGB ODT (BakingLab ACES.hlsl): sRGB → AP1 with the
    // RRT's saturation, a rational fit of RRT∘ODT, back to sRGB. (three.js multiplies by 1/0.6
    // first; we do not: exposure is the user's.)
    const glm::mat3 input = columns({0.59719f, 0.07600f, 0.02840f}, {0.35458f, 0.90834f, 0.13383f},
                                    {0.04823f, 0.01566f, 0.83777f});
    const glm::mat3 output = columns({1.60475f, -0.10208f, -0.00327f}, {-0.53108f, 1.10813f, -0.07276f},
                                     {-0.07367f, -0.00605f, 1.07602f});
    glm::vec3 v = input * c;
    glm::vec3 a = v * (v + 0.0245786f) - 0.000090537f;
    glm::vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return glm::clamp(output * (a / b), 0.0f, 1.0f);
}

glm::vec3 tone_map_agx(glm::vec3 c) {
    // AgX base contrast, no look: Blender's AgX in Rec.2020 as fitted by Filament and three.js
    // (r165 AgXToneMapping): inset, log2 encoding over [-12.47, 4.03] EV, a sixth-order sigmoid,
    // outset, a 2.2 power back to linear.
    const glm::mat3 srgb_to_2020 = columns({0.6274f, 0.0691f, 0.0164f}, {0.3293f, 0.9195f, 0.0880f}, {0.0433f, 0.0113f, 0.8956f});
    const glm::mat3 rec2020_to_srgb = columns({1.6605f, -0.1246f, -0.0182f}, {-0.5876f, 1.1329f, -0.1006f},
                                              {-0.0728f, -0.0083f, 1.1187f});
    const glm::mat3 inset = columns({0.856627153315983f, 0.137318972929847f, 0.11189821299995f},
                                    {0.0951212405381588f, 0.761241990602591f, 0.0767994186031903f},
                                    {0.0482516061458583f, 0.101439036467562f, 0.811302368396859f});
    const glm::mat3 outset = columns({1.1271005818144368f, -0.1413297634984383f, -0.14132976349843826f},
                                     {-0.11060664309660323f, 1.157823702216272f, -0.11060664309660294f},
                                     {-0.016493938717834573f, -0.016493938717834257f, 1.2519364065950405f});
    const float min_ev = -12.47393f, max_ev = 4.026069f;
    glm::vec3 v = inset * (srgb_to_2020 * c);
    v = glm::max(v, glm::vec3(1e-10f));
    v = glm::clamp((glm::log2(v) - min_ev) / (max_ev - min_ev), 0.0f, 1.0f);
    glm::vec3 x2 = v * v, x4 = x2 * x2;
    v = 15.5f * x4 * x2 - 40.14f * x4 * v + 31.96f * x4 - 6.868f * x2 * v + 0.4298f * x2 + 0.1191f * v - 0.00232f;
    v = outset * v;
    v = glm::pow(glm::max(glm::vec3(0.0f), v), glm::vec3(2.2f));
    return glm::clamp(rec2020_to_srgb * v, 0.0f, 1.0f);
}

namespace {

// The cube at shaper coordinates `t` in [0, 1]³, tetrahedrally (tonemap.glsl's filmic_cube).
glm::vec3 filmic_cube(const FilmicTables& tables, glm::vec3 t) {
    const int n = tables.cube_size;
    auto node = [&](glm::ivec3 i) {
        const float* p = &tables.cube[((static_cast<std::size_t>(i.z) * n + i.y) * n + i.x) * 3];
        return glm::vec3(p[0], p[1], p[2]);
    };
    glm::vec3 s = glm::clamp(t, 0.0f, 1.0f) * float(n - 1);
    glm::ivec3 i = glm::min(glm::ivec3(s), glm::ivec3(n - 2));
    glm::vec3 f = s - glm::vec3(i);
    glm::vec3 c000 = node(i), c111 = node(i + glm::ivec3(1));
    // The six tetrahedra of the cell, as OCIO's Lut3D "best" interpolation picks them.
    glm::ivec3 a, b;
    glm::vec3 w;  // weights of c000, a, b (c111 takes the last)
    float w111;
    if (f.x > f.y) {
        if (f.y > f.z) a = {1, 0, 0}, b = {1, 1, 0}, w = {1 - f.x, f.x - f.y, f.y - f.z}, w111 = f.z;
        else if (f.x > f.z) a = {1, 0, 0}, b = {1, 0, 1}, w = {1 - f.x, f.x - f.z, f.z - f.y}, w111 = f.y;
        else a = {0, 0, 1}, b = {1, 0, 1}, w = {1 - f.z, f.z - f.x, f.x - f.y}, w111 = f.y;
    } else {
        if (f.z > f.y) a = {0, 0, 1}, b = {0, 1, 1}, w = {1 - f.z, f.z - f.y, f.y - f.x}, w111 = f.x;
        else if (f.z > f.x) a = {0, 1, 0}, b = {0, 1, 1}, w = {1 - f.y, f.y - f.z, f.z - f.x}, w111 = f.x;
        else a = {0, 1, 0}, b = {1, 1, 0}, w = {1 - f.y, f.y - f.x, f.x - f.z}, w111 = f.z;
    }
    return w.x * c000 + w.y * node(i + a) + w.z * node(i + b) + w111 * c111;
}

// A table over [0, 1], linearly, input clamped.
float filmic_table(const std::vector<float>& table, float x) {
    const int m = static_cast<int>(table.size());
    float p = std::clamp(x, 0.0f, 1.0f) * float(m - 1);
    int j = std::min(static_cast<int>(p), m - 2);
    return glm::mix(table[j], table[j + 1], p - float(j));
}

}  // namespace

glm::vec3 tone_map_filmic(const FilmicTables& t, glm::vec3 c) {
    glm::vec3 v = filmic_cube(t, (glm::log2(glm::max(c, glm::vec3(1e-10f))) - t.log2_min) / (t.log2_max - t.log2_min));
    if (!t.look.empty())  // the look's curves, back to Linear, the shaper; then the cube again
        v = filmic_cube(t, {filmic_table(t.look, v.x / t.look_max), filmic_table(t.look, v.y / t.look_max),
                            filmic_table(t.look, v.z / t.look_max)});
    glm::vec3 display;
    for (int k = 0; k < 3; ++k) display[k] = std::clamp(filmic_table(t.curve, v[k]), 0.0f, 1.0f);
    glm::vec3 linear;
    for (int k = 0; k < 3; ++k)
        linear[k] = display[k] <= 0.04045f ? display[k] / 12.92f : std::pow((display[k] + 0.055f) / 1.055f, 2.4f);
    return linear;
}

glm::vec3 tone_map(ToneMapper mapper, glm::vec3 c, FilmicLook look) {
    switch (mapper) {
        case ToneMapper::neutral: return glm::clamp(tone_map_neutral(c), 0.0f, 1.0f);
        case ToneMapper::aces: return tone_map_aces(c);
        case ToneMapper::agx: return tone_map_agx(c);
        case ToneMapper::filmic: return tone_map_filmic(filmic_tables(filmic_look_name(look)), c);
        case ToneMapper::none: break;
    }
    return glm::clamp(c, 0.0f, 1.0f);
}

glm::vec3 linear_to_srgb(glm::vec3 c) {
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        float v = std::clamp(c[i], 0.0f, 1.0f);
        out[i] = v < 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    }
    return out;
}

glm::vec3 display_encode(glm::vec3 linear, float exposure_stops, ToneMapper mapper, FilmicLook look) {
    return linear_to_srgb(tone_map(mapper, linear * std::exp2(exposure_stops), look));
}

}  // namespace eclat
