// Text through OpenImageIO's renderer (FreeType, which OIIO links already), inside the module:
// the viewer's error line (assets/text_image) and contact-sheet labels.
#include <exception>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "assets/oiio/oiio_parts.hpp"

namespace eclat::oiio_module {

namespace OIIO = OIIO_NAMESPACE;

bool draw_text(std::uint8_t* rgba8, int width, int height, int x, int y, const char* text, int font_px, const char* font,
               const float* colour, int colour_channels, bool centre_y, std::string* error) {
    try {
        // Wraps the caller's pixels: render_text blends the glyphs into them in place.
        OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8), rgba8);
        const bool drawn = OIIO::ImageBufAlgo::render_text(image, x, y, text, font_px, font,
                                                           OIIO::cspan<float>(colour, static_cast<std::size_t>(colour_channels)),
                                                           OIIO::ImageBufAlgo::TextAlignX::Left,
                                                           centre_y ? OIIO::ImageBufAlgo::TextAlignY::Center
                                                                    : OIIO::ImageBufAlgo::TextAlignY::Baseline);
        // OIIO reports a missing font on its global error queue; take it off so it cannot surface
        // with an unrelated later OIIO error.
        if (!drawn) (void)image.geterror(), (void)OIIO::geterror();
        return drawn;
    } catch (const std::exception& e) {
        *error = std::string("cannot draw text: ") + e.what();
        return false;
    }
}

}  // namespace eclat::oiio_module
