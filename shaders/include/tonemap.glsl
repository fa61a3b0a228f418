#ifndef ECLAT_TONEMAP_GLSL
#define ECLAT_TONEMAP_GLSL
// Tone-mapping curves for the output pass (include interface.glsl first: Filmic reads u_display
// and its table's unit); engine/render/frame/tone_curves.cpp is their CPU
// mirror (same constants; the unit and render tests compare the two). Input is linear RGB with
// the exposure applied, output linear display RGB in [0, 1], sRGB-encoded afterwards.
#define TONEMAP_NONE 0
#define TONEMAP_NEUTRAL 1
#define TONEMAP_ACES 2
#define TONEMAP_AGX 3
#define TONEMAP_FILMIC 4

// The frame's tone mapper and whether its view shows data. A variant that carries the display
// (ECLAT_VARIANT_DISPLAY, engine/render/frame/shader_variant.hpp) has them as constants, so only
// its own curve is compiled: llvmpipe would run every curve's code, Filmic's texel fetches
// included, for every fragment. Without it (the all-features program) they read the block.
#ifdef ECLAT_VARIANT_DISPLAY
int display_tone_mapper() { return ECLAT_TONEMAP; }
bool display_shows_data() { return ECLAT_DATA_VIEW != 0; }
#else
int display_tone_mapper() { return int(u_display.y + 0.5); }
bool display_shows_data() { return u_frame_params.z != 0; }
#endif

// The exposure (u_display.x = 2^stops) applied. A variant keyed on a factor of exactly 1 (the
// default, ECLAT_UNIT_EXPOSURE) leaves the multiply out, which changes no value: on llvmpipe the
// uniform's load and multiply per fragment were ~4 % of phong.json's direct frame.
vec3 exposed(vec3 hdr) {
#if defined(ECLAT_VARIANT_DISPLAY) && defined(ECLAT_UNIT_EXPOSURE)
    return hdr;
#else
    return hdr * u_display.x;
#endif
}

// Khronos PBR Neutral.
vec3 tonemap_neutral(vec3 c) {
    const float start_compression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(c.r, min(c.g, c.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    c -= offset;
    float peak = max(c.r, max(c.g, c.b));
    if (peak < start_compression) return c;
    const float d = 1.0 - start_compression;
    float new_peak = 1.0 - d * d / (peak + d - start_compression);
    c *= new_peak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(c, vec3(new_peak), g);
}

// Stephen Hill's ACES fit (no 1/0.6 pre-scale).
vec3 tonemap_aces(vec3 c) {
    const mat3 input_mat = mat3(vec3(0.59719, 0.07600, 0.02840), vec3(0.35458, 0.90834, 0.13383), vec3(0.04823, 0.01566, 0.83777));
    const mat3 output_mat =
        mat3(vec3(1.60475, -0.10208, -0.00327), vec3(-0.53108, 1.10813, -0.07276), vec3(-0.07367, -0.00605, 1.07602));
    vec3 v = input_mat * c;
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return clamp(output_mat * (a / b), 0.0, 1.0);
}

// AgX base contrast (Filament / three.js r165 fit of Blender's AgX).
vec3 tonemap_agx(vec3 c) {
    const mat3 srgb_to_2020 = mat3(vec3(0.6274, 0.0691, 0.0164), vec3(0.3293, 0.9195, 0.0880), vec3(0.0433, 0.0113, 0.8956));
    const mat3 rec2020_to_srgb = mat3(vec3(1.6605, -0.1246, -0.0182), vec3(-0.5876, 1.1329, -0.1006), vec3(-0.0728, -0.0083, 1.1187));
    const mat3 inset = mat3(vec3(0.856627153315983, 0.137318972929847, 0.11189821299995),
                            vec3(0.0951212405381588, 0.761241990602591, 0.0767994186031903),
                            vec3(0.0482516061458583, 0.101439036467562, 0.811302368396859));
    const mat3 outset = mat3(vec3(1.1271005818144368, -0.1413297634984383, -0.14132976349843826),
                             vec3(-0.11060664309660323, 1.157823702216272, -0.11060664309660294),
                             vec3(-0.016493938717834573, -0.016493938717834257, 1.2519364065950405));
    const float min_ev = -12.47393, max_ev = 4.026069;
    vec3 v = inset * (srgb_to_2020 * c);
    v = max(v, vec3(1e-10));
    v = clamp((log2(v) - min_ev) / (max_ev - min_ev), 0.0, 1.0);
    vec3 x2 = v * v, x4 = x2 * x2;
    v = 15.5 * x4 * x2 - 40.14 * x4 * v + 31.96 * x4 - 6.868 * x2 * v + 0.4298 * x2 + 0.1191 * v - 0.00232;
    v = outset * v;
    v = pow(max(vec3(0.0), v), vec3(2.2));
    return clamp(rec2020_to_srgb * v, 0.0, 1.0);
}

// Blender 3's Filmic view, OpenColorIO's stages from its tables (assets/filmic_tables.hpp),
// repeated as OCIO runs them so the result is OCIO's, not a fit: slices 0–64 of u_filmic_lut
// hold the 65³ cube (Linear → Filmic Log at the nodes of a log2 shaper over `log2_range` stops),
// slice 65 the 4096-entry base-contrast curve, entry i at texel (i % 65, i / 65), slice 66 the
// look's table alike (over [0, look_max], look_max at texel (63, 64)) and at (64, 64) 1 when a
// look is baked in (render/filmic_texture.hpp).
// Tetrahedral cube interpolation and linear curves, OCIO's choices; texelFetch throughout, so no
// texture filtering's reduced-precision weights enter.
layout(binding = UNIT_FILMIC_LUT) uniform sampler3D u_filmic_lut;

vec3 filmic_cube_node(ivec3 i) { return texelFetch(u_filmic_lut, i, 0).rgb; }

// Entry i of the 4096-entry table in `slice` (65: base curve, 66: look), linearly over [0, 1].
float filmic_table(int slice, float x) {
    float p = clamp(x, 0.0, 1.0) * 4095.0;
    int i = min(int(p), 4094);
    float a = texelFetch(u_filmic_lut, ivec3(i % 65, i / 65, slice), 0).r;
    float b = texelFetch(u_filmic_lut, ivec3((i + 1) % 65, (i + 1) / 65, slice), 0).r;
    return mix(a, b, p - float(i));
}

// The cube at shaper coordinates `t` in [0, 1]³, tetrahedrally.
vec3 filmic_cube(vec3 t) {
    vec3 s = clamp(t, 0.0, 1.0) * 64.0;
    ivec3 i = min(ivec3(s), ivec3(63));
    vec3 f = s - vec3(i);
    vec3 c000 = filmic_cube_node(i), c111 = filmic_cube_node(i + ivec3(1));
    if (f.r > f.g) {
        if (f.g > f.b)
            return (1.0 - f.r) * c000 + (f.r - f.g) * filmic_cube_node(i + ivec3(1, 0, 0)) +
                   (f.g - f.b) * filmic_cube_node(i + ivec3(1, 1, 0)) + f.b * c111;
        if (f.r > f.b)
            return (1.0 - f.r) * c000 + (f.r - f.b) * filmic_cube_node(i + ivec3(1, 0, 0)) +
                   (f.b - f.g) * filmic_cube_node(i + ivec3(1, 0, 1)) + f.g * c111;
        return (1.0 - f.b) * c000 + (f.b - f.r) * filmic_cube_node(i + ivec3(0, 0, 1)) +
               (f.r - f.g) * filmic_cube_node(i + ivec3(1, 0, 1)) + f.g * c111;
    }
    if (f.b > f.g)
        return (1.0 - f.b) * c000 + (f.b - f.g) * filmic_cube_node(i + ivec3(0, 0, 1)) +
               (f.g - f.r) * filmic_cube_node(i + ivec3(0, 1, 1)) + f.r * c111;
    if (f.b > f.r)
        return (1.0 - f.g) * c000 + (f.g - f.b) * filmic_cube_node(i + ivec3(0, 1, 0)) +
               (f.b - f.r) * filmic_cube_node(i + ivec3(0, 1, 1)) + f.r * c111;
    return (1.0 - f.g) * c000 + (f.g - f.r) * filmic_cube_node(i + ivec3(0, 1, 0)) +
           (f.r - f.b) * filmic_cube_node(i + ivec3(1, 1, 0)) + f.b * c111;
}

vec3 tonemap_filmic(vec3 c, vec2 log2_range) {
    vec3 v = filmic_cube((log2(max(c, vec3(1e-10))) - log2_range.x) / (log2_range.y - log2_range.x));
    // A look (Blender puts its LookTransform before the view): its curves, back to Linear and
    // through the view's shaper per channel (slice 66), then the cube once more.
    if (texelFetch(u_filmic_lut, ivec3(64, 64, 66), 0).r > 0.5) {
        vec3 t = v / texelFetch(u_filmic_lut, ivec3(63, 64, 66), 0).r;
        v = filmic_cube(vec3(filmic_table(66, t.r), filmic_table(66, t.g), filmic_table(66, t.b)));
    }
    // The curve's output is the display value (sRGB-encoded); decoded here so the caller's
    // sRGB encoding gives it back, as for the other curves.
    vec3 display = clamp(vec3(filmic_table(65, v.r), filmic_table(65, v.g), filmic_table(65, v.b)), 0.0, 1.0);
    return mix(pow((display + 0.055) / 1.055, vec3(2.4)), display / 12.92, lessThanEqual(display, vec3(0.04045)));
}

vec3 tone_map(int mapper, vec3 c) {
    if (mapper == TONEMAP_NEUTRAL) return clamp(tonemap_neutral(c), 0.0, 1.0);
    if (mapper == TONEMAP_ACES) return tonemap_aces(c);
    if (mapper == TONEMAP_AGX) return tonemap_agx(c);
    if (mapper == TONEMAP_FILMIC) return tonemap_filmic(c, u_display.zw);
    return clamp(c, 0.0, 1.0);
}
#endif
