#version 450 core
#include "include/interface.glsl"
#include "include/material.glsl"
#include "include/lighting.glsl"
#ifdef ECLAT_DIRECT_OUTPUT
#include "include/direct_output.glsl"
#endif

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;

#ifdef ECLAT_GBUFFER
// The G-buffer of pipelines/deferred.json (rgba16f each): what phong_lighting() needs.
layout(location = 0) out vec4 o_gbuffer_color;     // rgb C_mat (linear), a = mix(1, ao, occlusionStrength)
layout(location = 1) out vec4 o_gbuffer_normal;    // xyz shading normal (view space), w = specular tint
layout(location = 2) out vec4 o_gbuffer_phong;     // k_a, k_d, k_s, shininess
layout(location = 3) out vec4 o_gbuffer_geometry;  // xyz geometric normal (view space)
layout(location = 4) out vec4 o_gbuffer_emission;  // rgb emission
#else
layout(location = 0) out vec4 o_color;
#endif

struct Frame3 {
    vec3 T, B, N;  // view space, orthonormal (Gram–Schmidt), B = cross(N, T) · w
};

Frame3 tangent_frame(vec3 geometric_n) {
    Frame3 f;
    f.N = normalize(v_normal);
    if (!gl_FrontFacing) f.N = -f.N;
    if (dot(f.N, f.N) < 0.5) f.N = geometric_n;
    vec3 t = v_tangent.xyz - f.N * dot(f.N, v_tangent.xyz);
    f.T = dot(t, t) > 1e-12 ? normalize(t) : normalize(cross(f.N, abs(f.N.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0)));
    f.B = cross(f.N, f.T) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
    return f;
}

// Normal of the displaced surface P + N·s·h from the height field's surface gradient
// (Mikkelsen 2020): ∇h = h_u·∇u + h_v·∇v, with ∇u, ∇v from the screen-space derivatives of
// position and UV; n' = normalize(N − s·∇h). Exact for the displacement the vertex stage applied
// (up to the curvature term), whatever the UV layout's handedness.
vec3 height_gradient_normal(vec3 N, vec2 uv) {
    vec3 dp_dx = dFdx(v_position), dp_dy = dFdy(v_position);
    vec2 duv_dx = dFdx(uv), duv_dy = dFdy(uv);
    vec3 r1 = cross(dp_dy, N), r2 = cross(N, dp_dx);
    float det = dot(dp_dx, r1);
    if (abs(det) < 1e-20) return N;
    vec3 grad_u = (r1 * duv_dx.x + r2 * duv_dy.x) / det;  // ∇u on the surface
    vec3 grad_v = (r1 * duv_dx.y + r2 * duv_dy.y) / det;  // ∇v
    vec2 texel = 1.0 / vec2(textureSize(u_height_texture, 0));
    float h_u = (height_at(uv + vec2(texel.x, 0)) - height_at(uv - vec2(texel.x, 0))) / (2.0 * texel.x);
    float h_v = (height_at(uv + vec2(0, texel.y)) - height_at(uv - vec2(0, texel.y))) / (2.0 * texel.y);
    vec3 surface_gradient = u_map_params.z * (h_u * grad_u + h_v * grad_v);
    return normalize(N - surface_gradient);
}

// The surface at this fragment (maps applied), then either lit here (forward) or written to
// the G-buffer for the deferred lighting pass (ECLAT_GBUFFER), which calls the same
// phong_lighting() on what is stored.
void main() {
    vec2 uv_base = map_uv(MAP_BASE_COLOR, v_uv0, v_uv1);
    vec2 uv_ao = map_uv(MAP_OCCLUSION, v_uv0, v_uv1);
    vec2 uv_normal = map_uv(MAP_NORMAL, v_uv0, v_uv1);
    vec2 uv_height = map_uv(MAP_HEIGHT, v_uv0, v_uv1);

    vec4 base = u_base_color_factor * v_color;  // vertex colour is white unless the mesh has COLOR_0
    if (map_on(MAP_BASE_COLOR)) base *= texture(u_base_color_texture, uv_base);
    if (alpha_mode() == ALPHA_MASK && base.a < u_emissive.a) discard;
    if (alpha_mode() == ALPHA_OPAQUE) base.a = 1.0;
    vec3 c_mat = base.rgb;
    float ao = map_on(MAP_OCCLUSION) ? texture(u_occlusion_texture, uv_ao).r : 1.0;
    float height = map_on(MAP_HEIGHT) ? height_at(uv_height) : 0.0;  // data for the height view
    vec3 emission = u_emissive.rgb;
    if (map_on(MAP_EMISSIVE)) emission *= texture(u_emissive_texture, map_uv(MAP_EMISSIVE, v_uv0, v_uv1)).rgb;

    vec3 geometric_n = normalize(cross(dFdx(v_position), dFdy(v_position)));
    Frame3 f = tangent_frame(geometric_n);
    vec3 N = f.N;
    if (map_on(MAP_NORMAL)) {
        vec3 n_ts = texture(u_normal_texture, uv_normal).xyz * 2.0 - 1.0;  // OpenGL convention: +Y up
        n_ts.xy *= u_map_params.y;
        N = normalize(mat3(f.T, f.B, f.N) * n_ts);
    } else if (displacement_on()) {
        N = height_gradient_normal(f.N, uv_height);
    }
    vec3 c_spec = mix(vec3(1.0), c_mat, u_specular.x);  // white unless a glTF metal tints it
    float ao_term = mix(1.0, ao, u_map_params.x);

#ifdef ECLAT_GBUFFER
    o_gbuffer_color = vec4(c_mat, ao_term);
    o_gbuffer_normal = vec4(N, u_specular.x);
    o_gbuffer_phong = u_phong;
    o_gbuffer_geometry = vec4(geometric_n, 0.0);
    o_gbuffer_emission = vec4(emission, 0.0);
#else
    PhongTerms t = phong_lighting(v_position, N, geometric_n, c_mat, c_spec, u_phong, ao_term);
    vec3 color;
#ifdef ECLAT_FORCE_VIEW
    const int view = ECLAT_FORCE_VIEW;  // debug.json: one program per view, chosen as a pass
#elif defined(ECLAT_VIEW_LIT)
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
        case VIEW_TANGENT: color = f.T * 0.5 + 0.5; break;
        case VIEW_BITANGENT: color = f.B * 0.5 + 0.5; break;
        case VIEW_UV: color = vec3(fract(v_uv0), 0.0); break;
        case VIEW_AO: color = vec3(ao); break;
        case VIEW_HEIGHT: color = vec3(height); break;
        case VIEW_BASE_COLOR: color = c_mat; break;
        default: color = t.ambient + t.diffuse + t.specular + emission; break;
    }
#ifdef ECLAT_DIRECT_OUTPUT
    o_color = vec4(direct_display_color(color), 1.0);  // opaque and masked only: blending needs the HDR target
#else
    o_color = vec4(color, base.a);
#endif
#endif
}
