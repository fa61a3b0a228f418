#version 450 core
// bench/peers/anim.mjs's silhouette: every covered pixel exactly white on mask.json's black
// clear, whatever the material, lights or tone mapping, so its comparison with three.js's
// MeshBasicMaterial white is exact. phong.vert (skinning, morphing) places the vertices.
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(1.0); }
