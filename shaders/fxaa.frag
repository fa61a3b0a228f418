#version 450 core
#include "include/interface.glsl"

// FXAA after Lottes (NVIDIA, 2009), the compact variant: find the local edge direction from
// the luma of the four diagonal neighbours, blend two taps along it (and two farther ones when
// they stay within the local luma range). Runs on the display-encoded image, as FXAA expects:
// luma is perceptual there.
layout(binding = UNIT_PASS_INPUT0) uniform sampler2D u_ldr;
layout(location = 0) out vec4 o_color;

const float REDUCE_MIN = 1.0 / 128.0;
const float REDUCE_MUL = 1.0 / 8.0;
const float SPAN_MAX = 8.0;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

// Pass inputs are bound with nearest filtering (most passes read texel for texel), so the
// bilinear taps FXAA relies on are done here.
vec3 bilinear(vec2 uv) {
    ivec2 size = textureSize(u_ldr, 0);
    vec2 p = uv * vec2(size) - 0.5;
    ivec2 i = ivec2(floor(p));
    vec2 f = p - vec2(i);
    ivec2 hi = size - 1;
    vec3 a = texelFetch(u_ldr, clamp(i, ivec2(0), hi), 0).rgb;
    vec3 b = texelFetch(u_ldr, clamp(i + ivec2(1, 0), ivec2(0), hi), 0).rgb;
    vec3 c = texelFetch(u_ldr, clamp(i + ivec2(0, 1), ivec2(0), hi), 0).rgb;
    vec3 d = texelFetch(u_ldr, clamp(i + ivec2(1, 1), ivec2(0), hi), 0).rgb;
    return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

void main() {
    vec2 texel = 1.0 / vec2(textureSize(u_ldr, 0));
    vec2 uv = gl_FragCoord.xy * texel;
    vec3 rgb_m = bilinear(uv);
    float l_nw = luma(bilinear(uv + vec2(-1, -1) * texel));
    float l_ne = luma(bilinear(uv + vec2(1, -1) * texel));
    float l_sw = luma(bilinear(uv + vec2(-1, 1) * texel));
    float l_se = luma(bilinear(uv + vec2(1, 1) * texel));
    float l_m = luma(rgb_m);
    float l_min = min(l_m, min(min(l_nw, l_ne), min(l_sw, l_se)));
    float l_max = max(l_m, max(max(l_nw, l_ne), max(l_sw, l_se)));

    vec2 dir = vec2(-((l_nw + l_ne) - (l_sw + l_se)), (l_nw + l_sw) - (l_ne + l_se));
    float reduce = max((l_nw + l_ne + l_sw + l_se) * 0.25 * REDUCE_MUL, REDUCE_MIN);
    float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * scale, vec2(-SPAN_MAX), vec2(SPAN_MAX)) * texel;

    vec3 rgb_a = 0.5 * (bilinear(uv + dir * (1.0 / 3.0 - 0.5)) +
                        bilinear(uv + dir * (2.0 / 3.0 - 0.5)));
    vec3 rgb_b = rgb_a * 0.5 + 0.25 * (bilinear(uv - dir * 0.5) + bilinear(uv + dir * 0.5));
    float l_b = luma(rgb_b);
    o_color = vec4((l_b < l_min || l_b > l_max) ? rgb_a : rgb_b, 1.0);
}
