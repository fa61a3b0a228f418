// Vertex-stage model-view transform: the object's, times the per-instance matrix when the draw
// is instanced (u_mode.z, EXT_mesh_gpu_instancing). Uninstanced draws skip the matrix work.
#ifndef ECLAT_INSTANCING_GLSL
#define ECLAT_INSTANCING_GLSL

layout(location = ATTR_INSTANCE0) in mat4 a_instance;

mat4 instance_model_view() { return instanced() ? u_model_view * a_instance : u_model_view; }

// inverse-transpose(MV · I) = inverse-transpose(MV) · inverse-transpose(I).
mat3 instance_normal_matrix() {
    return instanced() ? mat3(u_normal_matrix) * transpose(inverse(mat3(a_instance))) : mat3(u_normal_matrix);
}

#endif
