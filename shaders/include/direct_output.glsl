#ifndef ECLAT_DIRECT_OUTPUT_GLSL
#define ECLAT_DIRECT_OUTPUT_GLSL
// The direct path (engine/graph/direct_path.hpp): the scene pass writes the display colour
// itself, so this is tonemap.frag's formula on the colour the scene pass would have stored in
// the HDR target. Keep the two the same: render.DirectPath.* compares both paths pixel by pixel.
#include "color.glsl"
#include "tonemap.glsl"

//
// ECLAT_SRGB_TARGET: the output is drawn through an sRGB view with GL_FRAMEBUFFER_SRGB on
// (render/direct_target.hpp), so the target encodes, as the minimal-GL floor's sRGB8 target does
// (on llvmpipe the three pow() here cost ~5 % of phong.json's frame); the executor leaves the
// encode off for a data view, whose values go out as they are. The driver's encode may round a
// value one step away from the exact formula: render.DirectPath.* bound the two by 1/255.
vec3 direct_display_color(vec3 hdr) {
#ifdef ECLAT_SRGB_TARGET
    return display_shows_data() ? clamp(hdr, 0.0, 1.0)
                                 : clamp(tone_map(display_tone_mapper(), exposed(hdr)), 0.0, 1.0);
#else
    return display_shows_data() ? clamp(hdr, 0.0, 1.0)
                                 : linear_to_srgb(tone_map(display_tone_mapper(), exposed(hdr)));
#endif
}
#endif
