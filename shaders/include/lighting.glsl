// The Phong sum over the frame's lights, shared by the forward fragment shader and the deferred
// lighting pass so both compute the same numbers from the same inputs.
#ifndef ECLAT_LIGHTING_GLSL
#define ECLAT_LIGHTING_GLSL

layout(binding = UNIT_SHADOW_MAPS) uniform sampler2DArrayShadow u_shadow_maps;
layout(binding = UNIT_POINT_SHADOW_MAPS) uniform samplerCubeArrayShadow u_point_shadow_maps;

struct PhongTerms {
    vec3 ambient, diffuse, specular;
};

// Shadow lookups return the fraction of the light that reaches view-space point P (1 = lit).
// Against acne the lookup point moves along the geometric normal by about a texel and a light
// map is rendered with slope-scaled polygon offset (passes/light_view_pass.cpp); the compare
// takes a small constant bias on top. PCF: (2r+1)² taps one texel apart, each the hardware's
// bilinear 2×2 compare, so r = 1 weighs a 4×4 texel footprint with a tent (for the 2D maps
// drawn as (r+1)² bilinear taps of the same weights, layer_shadow_visibility()).

// Sun and spot: layer `layer` of u_shadow_maps.
float layer_shadow_visibility(int layer, vec3 P, vec3 geometric_n, vec3 light_position) {
    vec4 params = u_shadow_params[layer];
    vec3 lookup = P;
    if (params.w != 0.0) {
        // A perspective map's depth is far from linear (its near plane may sit close to the light),
        // so its bias is a distance: the lookup also moves towards the light by the offset.
        float offset = params.y * length(light_position - P);
        lookup += geometric_n * offset + normalize(light_position - P) * offset;
    } else {
        lookup += geometric_n * params.y;
    }
    vec4 s = u_shadow_matrices[layer] * vec4(lookup, 1.0);
    s.xyz /= s.w;
    if (s.z >= 1.0 || any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 1.0;
#ifdef ECLAT_PCF_REFERENCE
    // The taps one by one, as the weights below are derived from: only the test that checks the
    // paired taps against it (render.Shadows.PairedPcfTapsEqualTheTapByTapSum) defines this.
    vec2 texel = 1.0 / vec2(textureSize(u_shadow_maps, 0).xy);
    int r = int(params.z);
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(u_shadow_maps, vec4(s.xy + vec2(x, y) * texel, float(layer), s.z - params.x));
#else
    // The (2r+1)² taps one texel apart weigh the 2r+2 texels per axis around the lookup by
    // (1 − f, 1, …, 1, f), f the lookup's bilinear fraction. Pairs of neighbouring texels are
    // one bilinear tap each, placed between the pair by the ratio of its weights: (r+1)² taps
    // (4 instead of 9 for r = 1) give the same sum, up to float rounding.
    vec2 size = vec2(textureSize(u_shadow_maps, 0).xy);
    vec2 u = s.xy * size - 0.5;  // texel space: texel i's centre at i
    vec2 base = floor(u);
    vec2 f = u - base;
    int r = int(params.z);
    float sum = 0.0;
    for (int y = 0; y <= r; ++y) {
        float wy0 = y == 0 ? 1.0 - f.y : 1.0, wy1 = y == r ? f.y : 1.0;
        float py = base.y - float(r) + float(2 * y) + wy1 / (wy0 + wy1);
        for (int x = 0; x <= r; ++x) {
            float wx0 = x == 0 ? 1.0 - f.x : 1.0, wx1 = x == r ? f.x : 1.0;
            float px = base.x - float(r) + float(2 * x) + wx1 / (wx0 + wx1);
            sum += (wx0 + wx1) * (wy0 + wy1) *
                   texture(u_shadow_maps, vec4((vec2(px, py) + 0.5) / size, float(layer), s.z - params.x));
        }
    }
#endif
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// Point: cube `cube` of u_point_shadow_maps, whose faces look along the view-space axes from the
// light, each a 90° perspective from near to far: the depth a face stored for a point is its
// perspective depth along the face's axis, the largest component of the light-to-point vector.
float point_depth(float axis_distance, float near_plane, float far_plane) {
    float ndc = (far_plane + near_plane) / (far_plane - near_plane) -
                2.0 * far_plane * near_plane / ((far_plane - near_plane) * axis_distance);
    return 0.5 * ndc + 0.5;
}

float cube_shadow_visibility(int cube, vec3 P, vec3 geometric_n, vec3 light_position) {
    vec4 params = u_point_shadow_params[cube];
    vec3 v = P + geometric_n * (params.w * length(P - light_position)) - light_position;
    vec3 a = abs(v);
    float axis_distance = max(a.x, max(a.y, a.z));
    if (axis_distance >= params.y) return 1.0;
    // Two directions across the face the lookup lands on, one texel (at that distance) long.
    vec3 major = a.x >= a.y && a.x >= a.z ? vec3(1, 0, 0) : (a.y >= a.z ? vec3(0, 1, 0) : vec3(0, 0, 1));
    vec3 across_u = major.x != 0.0 ? vec3(0, 1, 0) : vec3(1, 0, 0);
    vec3 across_v = cross(major, across_u);
    float texel = 2.0 * axis_distance / float(textureSize(u_point_shadow_maps, 0).x);
    // No constant bias: the faces' polygon offset and the normal offset keep lit surfaces lit.
    float reference = point_depth(axis_distance, params.x, params.y);
    int r = int(params.z);
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(u_point_shadow_maps, vec4(v + (float(x) * across_u + float(y) * across_v) * texel, float(cube)),
                           reference);
    return sum / float((2 * r + 1) * (2 * r + 1));
}

float shadow_visibility(Light light, vec3 P, vec3 geometric_n) {
    int layer = int(light.params.z);
    if (layer < 0) return 1.0;
    bool point = light.position.w != 0.0 && light.spot.w == 0.0;
    return point ? cube_shadow_visibility(layer, P, geometric_n, light.position.xyz)
                 : layer_shadow_visibility(layer, P, geometric_n, light.position.xyz);
}

// A light's kind and shadow kind, as a shader variant fixes them per light slot
// (ECLAT_LIGHT0 … ECLAT_LIGHT7, engine/render/frame/shader_variant.hpp): bits of LIGHT_*, or
// LIGHT_RUNTIME to read them from the light as the all-features program does.
#define LIGHT_RUNTIME -1
#define LIGHT_POSITIONAL 1    // position.w != 0
#define LIGHT_SPOT 2          // spot.w != 0
#define LIGHT_LAYER_SHADOW 4  // params.z >= 0, not a point light: a layer of u_shadow_maps
#define LIGHT_CUBE_SHADOW 8   // params.z >= 0, a point light: a cube of u_point_shadow_maps

// Phong in view space, linear light, as the seed states it:
//   ambient  = k_a · C_mat · C_ambient · mix(1, ao, occlusionStrength)
//   diffuse  = k_d · max(N·L, 0) · C_mat · C_light
//   specular = k_s · max(R·V, 0)^shininess · C_light      (R = reflect(−L, N))
//              (· C_spec for glTF metals; C_spec is white for scene-file materials)
// Specular is dropped where N·L ≤ 0, so a light behind the surface adds nothing. C_light
// includes the spot cone, the glTF range window and the shadow where they apply.
void add_light(inout PhongTerms t, Light light, int code, vec3 P, vec3 N, vec3 V, vec3 geometric_n, vec3 c_mat,
               vec3 c_spec, vec4 phong) {
    float k_d = phong.y, k_s = phong.z, shininess = phong.w;
    vec3 to_light = light.position.xyz - P;
    bool positional = code == LIGHT_RUNTIME ? light.position.w != 0.0 : (code & LIGHT_POSITIONAL) != 0;
    bool spot = code == LIGHT_RUNTIME ? light.spot.w != 0.0 : (code & LIGHT_SPOT) != 0;
    vec3 L = positional ? normalize(to_light) : light.position.xyz;
    vec3 c_light = light.color.rgb;
    float d2 = dot(to_light, to_light);
    if (positional && light.color.w != 0.0) c_light /= max(d2, 1e-8);
    if (positional && light.params.y > 0.0) {
        // KHR_lights_punctual's recommended window: clamp(1 − (d/range)⁴, 0, 1).
        float q = d2 / (light.params.y * light.params.y);
        c_light *= clamp(1.0 - q * q, 0.0, 1.0);
    }
    if (spot) {
        float cd = dot(light.spot.xyz, -L);
        float a = clamp(cd * light.spot.w + light.params.x, 0.0, 1.0);
        c_light *= a * a;
    }
    if (code == LIGHT_RUNTIME) c_light *= shadow_visibility(light, P, geometric_n);
    else if ((code & LIGHT_LAYER_SHADOW) != 0)
        c_light *= layer_shadow_visibility(int(light.params.z), P, geometric_n, light.position.xyz);
    else if ((code & LIGHT_CUBE_SHADOW) != 0)
        c_light *= cube_shadow_visibility(int(light.params.z), P, geometric_n, light.position.xyz);
    float n_dot_l = dot(N, L);
    t.diffuse += k_d * max(n_dot_l, 0.0) * c_mat * c_light;
    if (n_dot_l > 0.0) {
        vec3 R = reflect(-L, N);
        t.specular += k_s * pow(max(dot(R, V), 0.0), shininess) * c_light * c_spec;
    }
}

PhongTerms phong_lighting(vec3 P, vec3 N, vec3 geometric_n, vec3 c_mat, vec3 c_spec, vec4 phong, float ao_term) {
    float k_a = phong.x;
    PhongTerms t;
    t.ambient = k_a * c_mat * u_ambient.rgb * ao_term;
    t.diffuse = vec3(0.0);
    t.specular = vec3(0.0);
    vec3 V = normalize(-P);
#ifdef ECLAT_VARIANT_LIGHTS
    // The frame's lights, one slot each with its kind fixed: nothing runs for a kind or a
    // shadow the frame does not have, nor for slots past the light count.
#if ECLAT_LIGHT_COUNT > 0
    add_light(t, u_lights[0], ECLAT_LIGHT0, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#if ECLAT_LIGHT_COUNT > 1
    add_light(t, u_lights[1], ECLAT_LIGHT1, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#if ECLAT_LIGHT_COUNT > 2
    add_light(t, u_lights[2], ECLAT_LIGHT2, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#if ECLAT_LIGHT_COUNT > 3
    add_light(t, u_lights[3], ECLAT_LIGHT3, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#if ECLAT_LIGHT_COUNT > 4
    add_light(t, u_lights[4], ECLAT_LIGHT4, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#if ECLAT_LIGHT_COUNT > 5
    add_light(t, u_lights[5], ECLAT_LIGHT5, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#if ECLAT_LIGHT_COUNT > 6
    add_light(t, u_lights[6], ECLAT_LIGHT6, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#if ECLAT_LIGHT_COUNT > 7
    add_light(t, u_lights[7], ECLAT_LIGHT7, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
#else
    for (int i = 0; i < u_frame_params.y; ++i)
        add_light(t, u_lights[i], LIGHT_RUNTIME, P, N, V, geometric_n, c_mat, c_spec, phong);
#endif
    return t;
}

#endif
