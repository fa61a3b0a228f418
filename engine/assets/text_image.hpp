#pragma once
// One line of text drawn into an RGBA8 band, for the viewer's error overlay. Glyphs come from
// OpenImageIO's text renderer (FreeType, which OIIO links already; through its module,
// assets/oiio_module.hpp) with DejaVu Sans Mono (fonts-dejavu-core, in scripts/install-deps.sh),
// so no font code of our own is needed.
#include <string>

#include "assets/image.hpp"

namespace eclat {

struct TextBand {
    ImageData image;          // RGBA8, top row first: light text on an opaque dark red band
    bool text_drawn = false;  // false when no font could be found (the band is then plain)
};

// A band `width` pixels wide and about 1.6 × `font_px` high; text that does not fit is cut at
// the right edge. Never throws for any text (non-ASCII bytes draw as the font has them); an
// empty line, or one drawn where the module is missing, is the plain band.
TextBand render_text_band(const std::string& text, int width, int font_px = 14);

}  // namespace eclat
