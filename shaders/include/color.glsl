#ifndef ECLAT_COLOR_GLSL
#define ECLAT_COLOR_GLSL
// The exact sRGB transfer function (IEC 61966-2-1), applied once, in the output pass.
vec3 linear_to_srgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
#endif
