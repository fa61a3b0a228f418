// Material map sampling shared by the vertex, tessellation and fragment stages.
#ifndef ECLAT_MATERIAL_GLSL
#define ECLAT_MATERIAL_GLSL

layout(binding = UNIT_BASE_COLOR) uniform sampler2D u_base_color_texture;
layout(binding = UNIT_OCCLUSION) uniform sampler2D u_occlusion_texture;
layout(binding = UNIT_NORMAL) uniform sampler2D u_normal_texture;
layout(binding = UNIT_HEIGHT) uniform sampler2D u_height_texture;
layout(binding = UNIT_EMISSIVE) uniform sampler2D u_emissive_texture;

#define MAP_BASE_COLOR 0
#define MAP_OCCLUSION 1
#define MAP_NORMAL 2
#define MAP_HEIGHT 3
#define MAP_EMISSIVE 4

bool displacement_on() { return u_maps.w != 0 && u_mode.x != DISPLACEMENT_OFF; }

// The UV set a map samples, through its texture transform (identity unless the glTF says so).
vec2 map_uv(int map, vec2 uv0, vec2 uv1) {
    int uv_set = map == MAP_EMISSIVE ? u_mode.w - 1 : u_uv_sets[map];
    vec3 uv = vec3(uv_set == 1 ? uv1 : uv0, 1.0);
    return vec2(dot(u_uv_transform[2 * map].xyz, uv), dot(u_uv_transform[2 * map + 1].xyz, uv));
}


// Raw height (red channel) at `uv`, from the top mip level: geometry must not change with the
// distance to the camera.
float height_at(vec2 uv) { return textureLod(u_height_texture, uv, 0.0).r; }

// How far the surface moves along its normal.
float displacement_at(vec2 uv) { return (height_at(uv) - u_map_params.w) * u_map_params.z; }

#endif
