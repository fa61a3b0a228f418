#version 450 core
#include "include/interface.glsl"

// The editor's selection outline (engine/graph/editor_passes.hpp), drawn onto $output after
// the graph's last pass: a pixel that shows no selected entity, with a selected one within 2
// pixels, gets the outline colour; every other pixel is discarded, so it keeps its bytes (and
// an empty selection changes nothing). The colour is a display colour, after tone mapping, so
// exposure and the tone curve never change it.
layout(binding = UNIT_PASS_INPUT0) uniform usampler2D u_ids;  // entity index + 1, 0 = none

// The selection as a bit set over entity indices, written by the renderer every frame
// (kSelectionBufferBinding in shader_interface.hpp): bit i of word i / 32 = entity index i.
layout(std430, binding = 0) readonly buffer Selection {
    uint u_selection_words;  // 0 = nothing selected
    uint u_selection_bits[];
};

layout(location = 0) out vec4 o_color;

const vec3 OUTLINE_COLOR = vec3(1.0, 0.6, 0.1);
const int RADIUS = 2;

bool selected(uint id) {
    if (id == 0u) return false;
    uint index = id - 1u;
    uint word = index >> 5u;
    return word < u_selection_words && (u_selection_bits[word] & (1u << (index & 31u))) != 0u;
}

void main() {
    if (u_selection_words == 0u) discard;
    ivec2 size = textureSize(u_ids, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (selected(texelFetch(u_ids, p, 0).r)) discard;  // the entity itself stays as drawn
    for (int dy = -RADIUS; dy <= RADIUS; ++dy) {
        for (int dx = -RADIUS; dx <= RADIUS; ++dx) {
            if (dx * dx + dy * dy > RADIUS * RADIUS) continue;
            ivec2 q = p + ivec2(dx, dy);
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
            if (selected(texelFetch(u_ids, q, 0).r)) {
                o_color = vec4(OUTLINE_COLOR, 1.0);
                return;
            }
        }
    }
    discard;
}
