#include "render/readback.hpp"

#include <algorithm>
#include <cstring>

namespace eclat {

namespace {

std::vector<std::uint8_t> flip_rows(std::vector<std::uint8_t> pixels, std::size_t row_bytes) {
    std::size_t rows = pixels.size() / row_bytes;
    for (std::size_t y = 0; y < rows / 2; ++y)
        std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row_bytes),
                         pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row_bytes),
                         pixels.begin() + static_cast<std::ptrdiff_t>((rows - 1 - y) * row_bytes));
    return pixels;
}

}  // namespace

std::vector<std::uint8_t> read_output_rgba8(const OutputTarget& output) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(output.size.x) * output.size.y * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, output.framebuffer);
    if (output.framebuffer == 0) glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, output.size.x, output.size.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return flip_rows(std::move(pixels), static_cast<std::size_t>(output.size.x) * 4);
}

std::vector<float> read_target_rgba32f(const RenderTarget& t) {
    std::vector<float> pixels(static_cast<std::size_t>(t.size.x) * t.size.y * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(t.texture.get(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)), pixels.data());
    std::vector<std::uint8_t> bytes(pixels.size() * sizeof(float));
    std::memcpy(bytes.data(), pixels.data(), bytes.size());
    bytes = flip_rows(std::move(bytes), static_cast<std::size_t>(t.size.x) * 4 * sizeof(float));
    std::memcpy(pixels.data(), bytes.data(), bytes.size());
    return pixels;
}

}  // namespace eclat
