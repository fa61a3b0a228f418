// Material map sampling shared by the vertex, tessellation and fragment stages.
#ifndef ECLAT_MATERIAL_GLSL
#define ECLAT_MATERIAL_GLSL

layout(binding = UNIT_BASE_COLOR) uniform sampler2D u_base_color_texture;
layout(binding = UNIT_OCCLUSION) uniform sampler2D u_occlusion_texture;
layout(binding = UNIT_NORMAL) uniform sampler2D u_normal_texture;
layout(binding = UNIT_HEIGHT) uniform sampler2D u_height_texture;
layout(binding = UNIT_EMISSIVE) uniform sampler2D u_emissive_texture;

bool displacement_on() { return map_on(MAP_HEIGHT) && displacement_mode() != DISPLACEMENT_OFF; }

// The UV set a map samples, through its texture transform (identity unless the glTF says so).
// A variant whose maps all read UV set 0 untransformed returns it as it is: the dot products
// below give the same value (1·u + 0·v + 0 = u for finite UVs), without the per-map loads.
vec2 map_uv(int map, vec2 uv0, vec2 uv1) {
    if (uv0_identity()) return uv0;
    vec3 uv = vec3(map_uv_set(map) == 1 ? uv1 : uv0, 1.0);
    return vec2(dot(u_material_maps[map].uv_transform[0].xyz, uv), dot(u_material_maps[map].uv_transform[1].xyz, uv));
}


// Raw height (red channel) at `uv`, from the top mip level: geometry must not change with the
// distance to the camera.
float height_at(vec2 uv) { return textureLod(u_height_texture, uv, 0.0).r; }

// How far the surface moves along its normal.
float displacement_at(vec2 uv) { return (height_at(uv) - u_map_params.w) * u_map_params.z; }

#endif
