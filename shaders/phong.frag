#version 450 core
#include "include/interface.glsl"

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv0;

layout(binding = UNIT_BASE_COLOR) uniform sampler2D u_base_color_texture;

layout(location = 0) out vec4 o_color;

// Phong in view space, linear light, as the seed states it:
//   ambient  = k_a · C_mat · C_ambient
//   diffuse  = k_d · max(N·L, 0) · C_mat · C_light
//   specular = k_s · max(R·V, 0)^shininess · C_light      (R = reflect(−L, N))
// Specular is dropped where N·L ≤ 0, so a light behind the surface adds nothing.
void main() {
    vec4 base = u_base_color_factor;
    if (u_maps.x != 0) base *= texture(u_base_color_texture, v_uv0);
    vec3 c_mat = base.rgb;

    vec3 N = normalize(v_normal);
    if (!gl_FrontFacing) N = -N;
    vec3 V = normalize(-v_position);

    float k_a = u_phong.x, k_d = u_phong.y, k_s = u_phong.z, shininess = u_phong.w;
    vec3 ambient = k_a * c_mat * u_ambient.rgb;
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
    for (int i = 0; i < u_frame_params.y; ++i) {
        Light light = u_lights[i];
        vec3 L = light.position.w == 0.0 ? light.position.xyz : normalize(light.position.xyz - v_position);
        float n_dot_l = dot(N, L);
        diffuse += k_d * max(n_dot_l, 0.0) * c_mat * light.color.rgb;
        if (n_dot_l > 0.0) {
            vec3 R = reflect(-L, N);
            specular += k_s * pow(max(dot(R, V), 0.0), shininess) * light.color.rgb;
        }
    }

    vec3 color;
    switch (u_frame_params.x) {
        case VIEW_AMBIENT: color = ambient; break;
        case VIEW_DIFFUSE: color = diffuse; break;
        case VIEW_SPECULAR: color = specular; break;
        case VIEW_NORMAL: color = N * 0.5 + 0.5; break;
        case VIEW_UV: color = vec3(fract(v_uv0), 0.0); break;
        case VIEW_BASE_COLOR: color = c_mat; break;
        default: color = ambient + diffuse + specular; break;
    }
    o_color = vec4(color, base.a);
}
