#version 450 core
#include "include/interface.glsl"
#include "include/color.glsl"

// The output pass: linear HDR → display. EXPOSURE scales, values above 1 clip (no curve), so a
// pixel equals the Phong formula sRGB-encoded — what the analytic tests check.
#ifndef EXPOSURE
#define EXPOSURE 1.0
#endif

layout(binding = UNIT_PASS_INPUT0) uniform sampler2D u_hdr;
layout(location = 0) out vec4 o_color;

void main() {
    vec3 hdr = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0).rgb;
    o_color = vec4(linear_to_srgb(hdr * EXPOSURE), 1.0);
}
