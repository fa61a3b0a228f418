#include "assets/pixel_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "assets/diff_heat_map.hpp"

namespace eclat {

namespace {
// OpenImageIO's convert_type<uint8_t, float>: a float multiply by the float 1/255 (not a
// division), so every value here is the float it reads.
constexpr float kScale = 1.0f / 255.0f;

float normalised(std::uint8_t v) { return static_cast<float>(v) * kScale; }
}  // namespace

PixelCompareStats compare_rgba8_pixels(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, double threshold) {
    // ImageBufAlgo::compare takes the threshold as a float.
    const double fail_above = static_cast<float>(threshold);
    constexpr std::size_t kBatch = 4096;  // OpenImageIO's batch: the sums must round as its do
    PixelCompareStats stats;
    double total = 0;
    for (std::size_t begin = 0; begin < pixels; begin += kBatch) {
        const std::size_t end = std::min(pixels, begin + kBatch);
        // Equal pixels add exactly 0 to the sums, never fail and never raise the maximum, so
        // skipping them (a passing snapshot is mostly equal bytes) changes no number.
        if (std::memcmp(a + begin * 4, b + begin * 4, (end - begin) * 4) == 0) continue;
        double batch = 0;
        for (std::size_t p = begin; p < end; ++p) {
            if (std::memcmp(a + p * 4, b + p * 4, 4) == 0) continue;
            bool failed = false;
            for (std::size_t c = p * 4; c < p * 4 + 4; ++c) {
                const double f = std::fabs(normalised(a[c]) - normalised(b[c]));
                batch += f;
                if (!(f <= stats.max_error)) stats.max_error = f;
                if (!failed && !(f <= fail_above)) {
                    ++stats.failing;
                    failed = true;
                }
            }
        }
        total += batch;
    }
    stats.mean_error = pixels ? total / static_cast<double>(pixels * 4) : 0.0;
    return stats;
}

void rgba8_diff_heat_map(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, double threshold, std::uint8_t* out) {
    std::vector<float> fa(pixels * 4), fb(pixels * 4);
    std::transform(a, a + pixels * 4, fa.begin(), normalised);
    std::transform(b, b + pixels * 4, fb.begin(), normalised);
    diff_heat_map(fa.data(), fb.data(), pixels, 4, threshold, out);
}

}  // namespace eclat
