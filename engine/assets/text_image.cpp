#include "assets/text_image.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace eclat {

namespace OIIO = OIIO_NAMESPACE;

namespace {
// A full path when the Debian font is there (no search of font directories), else a name OIIO
// looks for in its font search path.
std::string font_name() {
    const char* debian = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
    std::error_code ec;
    return std::filesystem::is_regular_file(debian, ec) ? debian : "DejaVuSansMono";
}

constexpr float kBackground[4] = {0.35f, 0.03f, 0.03f, 1.0f};
constexpr float kText[4] = {1.0f, 0.92f, 0.85f, 1.0f};
}  // namespace

TextBand render_text_band(const std::string& text, int width, int font_px) {
    width = std::max(width, 1);
    font_px = std::clamp(font_px, 6, 256);
    const int height = static_cast<int>(std::lround(font_px * 1.6));
    OIIO::ImageBuf band(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8));
    OIIO::ImageBufAlgo::fill(band, kBackground);
    TextBand out;
    // OIIO reports a missing font on its global error queue; take it off so it cannot surface
    // with an unrelated later OIIO error.
    out.text_drawn = !text.empty() && OIIO::ImageBufAlgo::render_text(band, font_px / 2, height / 2, text, font_px, font_name(),
                                                                      kText, OIIO::ImageBufAlgo::TextAlignX::Left,
                                                                      OIIO::ImageBufAlgo::TextAlignY::Center);
    if (!out.text_drawn) (void)band.geterror(), (void)OIIO::geterror();
    out.image.width = width;
    out.image.height = height;
    out.image.source_channels = 4;
    out.image.type = PixelType::u8;
    out.image.pixels.resize(static_cast<std::size_t>(width) * height * 4);
    band.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8, out.image.pixels.data());
    return out;
}

}  // namespace eclat
