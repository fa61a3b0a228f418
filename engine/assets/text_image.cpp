#include "assets/text_image.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "assets/oiio_module.hpp"
#include "core/error.hpp"

namespace eclat {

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

// As OpenImageIO stores a float in an 8-bit channel (ImageBufAlgo::fill did this before).
std::uint8_t to_u8(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }
}  // namespace

TextBand render_text_band(const std::string& text, int width, int font_px) {
    width = std::max(width, 1);
    font_px = std::clamp(font_px, 6, 256);
    const int height = static_cast<int>(std::lround(font_px * 1.6));
    TextBand out;
    out.image.width = width;
    out.image.height = height;
    out.image.source_channels = 4;
    out.image.type = PixelType::u8;
    out.image.pixels.resize(static_cast<std::size_t>(width) * height * 4);
    for (std::size_t i = 0; i < out.image.pixels.size(); ++i) out.image.pixels[i] = to_u8(kBackground[i % 4]);
    if (text.empty()) return out;  // no glyph to draw, so no need of OpenImageIO
    try {
        std::string error;
        out.text_drawn = load_oiio_module("the viewer's error line")
                             .draw_text(out.image.pixels.data(), width, height, font_px / 2, height / 2, text.c_str(), font_px,
                                        font_name().c_str(), kText, 4, /*centre_y=*/true, &error);
    } catch (const Error&) {
        // Without the module the band stays plain; the viewer shows the error in its title too.
        out.text_drawn = false;
    }
    return out;
}

}  // namespace eclat
