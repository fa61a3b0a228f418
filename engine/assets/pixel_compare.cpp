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
constexpr std::size_t kBatch = 4096;  // OpenImageIO's batch: the sums must round as its do

float normalised(std::uint8_t v) { return static_cast<float>(v) * kScale; }
}  // namespace

// ImageBufAlgo::compare takes the threshold as a float.
PixelCompareAccumulator::PixelCompareAccumulator(double threshold) : fail_above_(static_cast<float>(threshold)) {}

void PixelCompareAccumulator::add(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels) {
    while (pixels > 0) {
        // The rest of the batch under way, or less.
        const std::size_t n = std::min(pixels, kBatch - pixels_ % kBatch);
        // Equal pixels add exactly 0 to the sums, never fail and never raise the maximum, so
        // skipping them (a passing snapshot is mostly equal bytes) changes no number.
        if (std::memcmp(a, b, n * 4) != 0) {
            for (std::size_t p = 0; p < n; ++p) {
                if (std::memcmp(a + p * 4, b + p * 4, 4) == 0) continue;
                bool failed = false;
                for (std::size_t c = p * 4; c < p * 4 + 4; ++c) {
                    const double f = std::fabs(normalised(a[c]) - normalised(b[c]));
                    batch_ += f;
                    if (!(f <= stats_.max_error)) stats_.max_error = f;
                    if (!failed && !(f <= fail_above_)) {
                        ++stats_.failing;
                        failed = true;
                    }
                }
            }
        }
        a += n * 4;
        b += n * 4;
        pixels -= n;
        pixels_ += n;
        if (pixels_ % kBatch == 0) {  // a batch ends: its sum joins the total, as OpenImageIO adds it
            total_ += batch_;
            batch_ = 0;
        }
    }
}

PixelCompareStats PixelCompareAccumulator::stats() const {
    PixelCompareStats out = stats_;
    // The last batch, whole or not, joins the total the same way (adding 0 changes nothing).
    out.mean_error = pixels_ ? (total_ + batch_) / static_cast<double>(pixels_ * 4) : 0.0;
    return out;
}

PixelCompareStats compare_rgba8_pixels(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, double threshold) {
    PixelCompareAccumulator accumulator(threshold);
    accumulator.add(a, b, pixels);
    return accumulator.stats();
}

void rgba8_diff_heat_map(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, double threshold, std::uint8_t* out) {
    std::vector<float> fa(pixels * 4), fb(pixels * 4);
    std::transform(a, a + pixels * 4, fa.begin(), normalised);
    std::transform(b, b + pixels * 4, fb.begin(), normalised);
    diff_heat_map(fa.data(), fb.data(), pixels, 4, threshold, out);
}

}  // namespace eclat
