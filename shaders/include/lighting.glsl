// The Phong sum over the frame's lights, shared by the forward fragment shader and the deferred
// lighting pass so both compute the same numbers from the same inputs.
#ifndef ECLAT_LIGHTING_GLSL
#define ECLAT_LIGHTING_GLSL

layout(binding = UNIT_SHADOW_MAP) uniform sampler2DShadow u_shadow_map;

struct PhongTerms {
    vec3 ambient, diffuse, specular;
};

// Fraction of the shadowed light that reaches view-space point P (1 = lit). The lookup point
// moves along the geometric normal by a texel-sized offset and the depth compares with a
// small bias (both against acne); (2r+1)² taps of the hardware's 2×2 compare filter give PCF.
float shadow_visibility(vec3 P, vec3 geometric_n) {
    vec4 s = u_shadow_matrix * vec4(P + geometric_n * u_shadow_params.y, 1.0);
    s.xyz /= s.w;
    if (s.z >= 1.0 || any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 1.0;
    vec2 texel = 1.0 / vec2(textureSize(u_shadow_map, 0));
    int r = int(u_shadow_params.z);
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) sum += texture(u_shadow_map, vec3(s.xy + vec2(x, y) * texel, s.z - u_shadow_params.x));
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// Phong in view space, linear light, as the seed states it:
//   ambient  = k_a · C_mat · C_ambient · mix(1, ao, occlusionStrength)
//   diffuse  = k_d · max(N·L, 0) · C_mat · C_light
//   specular = k_s · max(R·V, 0)^shininess · C_light      (R = reflect(−L, N))
//              (· C_spec for glTF metals; C_spec is white for scene-file materials)
// Specular is dropped where N·L ≤ 0, so a light behind the surface adds nothing. C_light
// includes the spot cone, the glTF range window and the shadow where they apply.
PhongTerms phong_lighting(vec3 P, vec3 N, vec3 geometric_n, vec3 c_mat, vec3 c_spec, vec4 phong, float ao_term) {
    float k_a = phong.x, k_d = phong.y, k_s = phong.z, shininess = phong.w;
    PhongTerms t;
    t.ambient = k_a * c_mat * u_ambient.rgb * ao_term;
    t.diffuse = vec3(0.0);
    t.specular = vec3(0.0);
    vec3 V = normalize(-P);
    for (int i = 0; i < u_frame_params.y; ++i) {
        Light light = u_lights[i];
        vec3 to_light = light.position.xyz - P;
        bool positional = light.position.w != 0.0;
        vec3 L = positional ? normalize(to_light) : light.position.xyz;
        vec3 c_light = light.color.rgb;
        float d2 = dot(to_light, to_light);
        if (positional && light.color.w != 0.0) c_light /= max(d2, 1e-8);
        if (positional && light.params.y > 0.0) {
            // KHR_lights_punctual's recommended window: clamp(1 − (d/range)⁴, 0, 1).
            float q = d2 / (light.params.y * light.params.y);
            c_light *= clamp(1.0 - q * q, 0.0, 1.0);
        }
        if (light.spot.w != 0.0) {
            float cd = dot(light.spot.xyz, -L);
            float a = clamp(cd * light.spot.w + light.params.x, 0.0, 1.0);
            c_light *= a * a;
        }
        if (light.params.z != 0.0) c_light *= shadow_visibility(P, geometric_n);
        float n_dot_l = dot(N, L);
        t.diffuse += k_d * max(n_dot_l, 0.0) * c_mat * c_light;
        if (n_dot_l > 0.0) {
            vec3 R = reflect(-L, N);
            t.specular += k_s * pow(max(dot(R, V), 0.0), shininess) * c_light * c_spec;
        }
    }
    return t;
}

#endif
