// Vertex-stage skinning and morph targets (glTF 2.0 "Skins", "Morph Targets"): morph deltas
// first (weights × deltas of each target), then the joint matrices, in the mesh's own space, so
// the model-view (and the instance matrix) applies after, as for any mesh. Positions, normals
// and tangents all deform, so normal mapping stays right on a moving character.
#ifndef ECLAT_DEFORM_GLSL
#define ECLAT_DEFORM_GLSL

layout(location = ATTR_JOINTS0) in uvec4 a_joints0;
layout(location = ATTR_WEIGHTS0) in vec4 a_weights0;
layout(location = ATTR_JOINTS1) in uvec4 a_joints1;
layout(location = ATTR_WEIGHTS1) in vec4 a_weights1;

layout(binding = UNIT_JOINT_MATRICES) uniform samplerBuffer u_joint_matrices;
// Texel (target × 3 + k) × vertex count + vertex: k = 0 position, 1 normal, 2 tangent delta.
layout(binding = UNIT_MORPH_TARGETS) uniform samplerBuffer u_morph_targets;

struct Deformed {
    vec3 position;
    vec3 normal;
    vec3 tangent;
    mat3 normal_skin;  // what the skin does to a normal (identity when unskinned; unnormalised)
};

mat4 joint_matrix(uint joint) {
    int base = int(joint) * 4;
    return mat4(texelFetch(u_joint_matrices, base), texelFetch(u_joint_matrices, base + 1),
                texelFetch(u_joint_matrices, base + 2), texelFetch(u_joint_matrices, base + 3));
}

float morph_weight(int target) {
    return texelFetch(u_joint_matrices, u_deform.x * 4 + target / 4)[target % 4];
}

Deformed deform(vec3 position, vec3 normal, vec3 tangent) {
    Deformed d = Deformed(position, normal, tangent, mat3(1.0));
    int targets = morphed() ? u_deform.z : 0;
    int stride = u_deform.w;
    for (int t = 0; t < targets; ++t) {
        float w = morph_weight(t);
        if (w == 0.0) continue;
        int base = t * 3 * stride + gl_VertexID;
        d.position += w * texelFetch(u_morph_targets, base).xyz;
        d.normal += w * texelFetch(u_morph_targets, base + stride).xyz;
        d.tangent += w * texelFetch(u_morph_targets, base + 2 * stride).xyz;
    }
    if (skinned()) {
        mat4 skin = a_weights0.x * joint_matrix(a_joints0.x) + a_weights0.y * joint_matrix(a_joints0.y) +
                    a_weights0.z * joint_matrix(a_joints0.z) + a_weights0.w * joint_matrix(a_joints0.w);
        if (eight_influences())
            skin += a_weights1.x * joint_matrix(a_joints1.x) + a_weights1.y * joint_matrix(a_joints1.y) +
                    a_weights1.z * joint_matrix(a_joints1.z) + a_weights1.w * joint_matrix(a_joints1.w);
        d.position = (skin * vec4(d.position, 1.0)).xyz;
        // Normals by the inverse transpose, as its cofactor matrix (det × inverse transpose: the
        // same direction for det > 0, flipped back otherwise; the caller normalises): three cross
        // products instead of a 3×3 inverse per vertex, right under non-uniform scale too.
        mat3 linear = mat3(skin);
        mat3 cofactor = mat3(cross(linear[1], linear[2]), cross(linear[2], linear[0]), cross(linear[0], linear[1]));
        d.normal_skin = sign(dot(linear[0], cofactor[0])) * cofactor;
        d.normal = d.normal_skin * d.normal;
        d.tangent = linear * d.tangent;
    }
    return d;
}

#endif
