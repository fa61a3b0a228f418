#pragma once
// The heat map a failed snapshot comparison writes, as pixels. One definition for both
// comparisons, the in-process one (image_compare.cpp, 8-bit PNG goldens) and OpenImageIO's
// (oiio/oiio_compare.cpp, every other golden), so the two draw the same image. Header-only:
// the module links nothing of ours.
//
// Pixels within the threshold show the expected image dimmed to a quarter (so the eye finds
// its place); failing pixels go red → yellow → white as the largest channel difference grows
// from the threshold to 1/2.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace eclat {

// `a`, `b`: `pixels` × `channels` normalised floats; `out`: `pixels` × 4 RGBA8.
inline void diff_heat_map(const float* a, const float* b, std::size_t pixels, int channels, double threshold, std::uint8_t* out) {
    const std::size_t n = static_cast<std::size_t>(channels);
    for (std::size_t p = 0; p < pixels; ++p) {
        float e = 0;
        for (std::size_t c = 0; c < n; ++c) e = std::max(e, std::abs(a[p * n + c] - b[p * n + c]));
        float r, g, bl;
        if (e <= threshold) {
            const float y = n >= 3 ? 0.25f * (0.2126f * b[p * n] + 0.7152f * b[p * n + 1] + 0.0722f * b[p * n + 2])
                                   : 0.25f * b[p * n];
            r = g = bl = y;
        } else {
            const float t = std::sqrt(
                std::clamp((e - static_cast<float>(threshold)) / (0.5f - static_cast<float>(threshold)), 0.0f, 1.0f));
            r = std::min(1.0f, 0.5f + 1.5f * t);
            g = std::clamp(2.0f * t - 0.3f, 0.0f, 1.0f);
            bl = std::clamp(3.0f * t - 2.0f, 0.0f, 1.0f);
        }
        out[p * 4 + 0] = static_cast<std::uint8_t>(std::lround(r * 255.0f));
        out[p * 4 + 1] = static_cast<std::uint8_t>(std::lround(g * 255.0f));
        out[p * 4 + 2] = static_cast<std::uint8_t>(std::lround(bl * 255.0f));
        out[p * 4 + 3] = 255;
    }
}

}  // namespace eclat
