#version 450 core
#include "../../../../shaders/include/interface.glsl"
layout(location = 0) out vec4 o_color;
void main() {
    o_color = vec4(undefined_thing, 1.0);
}
