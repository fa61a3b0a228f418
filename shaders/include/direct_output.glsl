#ifndef ECLAT_DIRECT_OUTPUT_GLSL
#define ECLAT_DIRECT_OUTPUT_GLSL
// The direct path (engine/graph/direct_path.hpp): the scene pass writes the display colour
// itself, so this is tonemap.frag's formula on the colour the scene pass would have stored in
// the HDR target. Keep the two the same: render.DirectPath.* compares both paths pixel by pixel.
#include "color.glsl"
#include "tonemap.glsl"

vec3 direct_display_color(vec3 hdr) {
    return display_shows_data() ? clamp(hdr, 0.0, 1.0)
                                 : linear_to_srgb(tone_map(display_tone_mapper(), hdr * u_display.x));
}
#endif
