#version 450 core
#include "include/interface.glsl"
#include "include/color.glsl"
#include "include/tonemap.glsl"

// The output pass: linear HDR → display. The exposure (exposed(): u_display.x = 2^stops) scales, the tone
// mapper (display_tone_mapper()) maps to [0, 1], then sRGB encodes. With the defaults (0 stops, "none")
// values above 1 clip, so a pixel equals the Phong formula sRGB-encoded — what the analytic
// tests check. Data views (normals, UVs, map values) are written unencoded, so their values read
// back as they are.
layout(binding = UNIT_PASS_INPUT0) uniform sampler2D u_hdr;
layout(location = 0) out vec4 o_color;

void main() {
    vec3 hdr = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0).rgb;
#ifdef ECLAT_DATA_OUTPUT
    vec3 display = clamp(hdr, 0.0, 1.0);  // debug.json's data views: the values as they are
#else
    vec3 display = display_shows_data() ? clamp(hdr, 0.0, 1.0)
                                         : linear_to_srgb(tone_map(display_tone_mapper(), exposed(hdr)));
#endif
    o_color = vec4(display, 1.0);
}
