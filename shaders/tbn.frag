#version 450 core
layout(location = 0) in vec3 g_color;
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(g_color, 1.0); }
