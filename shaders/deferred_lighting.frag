#version 450 core
#include "include/interface.glsl"
#include "include/lighting.glsl"

// Deferred lighting: one fullscreen pass reading the G-buffer that phong.frag wrote with
// ECLAT_GBUFFER, calling the same phong_lighting() the forward pass calls. View-space position
// comes back from depth through the inverse projection.
layout(binding = UNIT_PASS_INPUT0 + 0) uniform sampler2D u_gbuffer_color;
layout(binding = UNIT_PASS_INPUT0 + 1) uniform sampler2D u_gbuffer_normal;
layout(binding = UNIT_PASS_INPUT0 + 2) uniform sampler2D u_gbuffer_phong;
layout(binding = UNIT_PASS_INPUT0 + 3) uniform sampler2D u_gbuffer_geometry;
layout(binding = UNIT_PASS_INPUT0 + 4) uniform sampler2D u_gbuffer_emission;
layout(binding = UNIT_PASS_INPUT0 + 5) uniform sampler2D u_depth;

layout(location = 0) out vec4 o_color;

vec3 view_position(ivec2 pixel, float depth) {
    vec2 ndc = (vec2(pixel) + 0.5) / u_viewport.xy * 2.0 - 1.0;
    vec4 p = inverse(u_projection) * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_depth, pixel, 0).r;
    if (depth >= 1.0) discard;  // background: keep the clear colour
    vec4 g_color = texelFetch(u_gbuffer_color, pixel, 0);
    vec4 g_normal = texelFetch(u_gbuffer_normal, pixel, 0);
    vec4 g_phong = texelFetch(u_gbuffer_phong, pixel, 0);
    vec3 geometric_n = texelFetch(u_gbuffer_geometry, pixel, 0).xyz;
    vec3 emission = texelFetch(u_gbuffer_emission, pixel, 0).rgb;
    vec3 P = view_position(pixel, depth);
    vec3 N = normalize(g_normal.xyz);
    vec3 c_mat = g_color.rgb;
    vec3 c_spec = mix(vec3(1.0), c_mat, g_normal.w);
    PhongTerms t = phong_lighting(P, N, geometric_n, c_mat, c_spec, g_phong, g_color.a);
    vec3 color;
#ifdef ECLAT_VIEW_LIT
    const int view = VIEW_LIT;  // the lit view's variant: no debug view compiled in
#else
    const int view = u_frame_params.x;
#endif
    switch (view) {
        case VIEW_AMBIENT: color = t.ambient; break;
        case VIEW_DIFFUSE: color = t.diffuse; break;
        case VIEW_SPECULAR: color = t.specular; break;
        case VIEW_NORMAL: color = N * 0.5 + 0.5; break;
        case VIEW_GEOMETRIC_NORMAL: color = geometric_n * 0.5 + 0.5; break;
        case VIEW_BASE_COLOR: color = c_mat; break;
        case VIEW_AO: color = vec3(g_color.a); break;  // the ambient factor: ao where occlusionStrength is 1
        default: color = t.ambient + t.diffuse + t.specular + emission; break;
    }
    o_color = vec4(color, 1.0);
}
