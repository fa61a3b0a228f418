#version 450 core
#include "no-such-include.glsl"
void main() {}
