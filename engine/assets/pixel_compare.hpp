#pragma once
// The threshold comparison of two RGBA8 images in process, for snapshot goldens that are
// 8-bit PNGs: the numbers OpenImageIO's ImageBufAlgo::compare gives for the same pixels
// (OpenImageIO 2.4's algorithm: each 8-bit value read as float v × (1/255), the absolute
// difference per channel, summed in double in batches of 4096 pixels; a pixel fails when any
// channel's difference is above the threshold as a float), so a comparison needs no
// OpenImageIO module (its load is ~0.6 s of CPU per process). tests/unit/pixel_compare_test.cpp
// checks the two agree.
#include <cstddef>
#include <cstdint>

namespace eclat {

struct PixelCompareStats {
    double max_error = 0.0;
    double mean_error = 0.0;  // over every channel of every pixel
    long long failing = 0;    // pixels with a channel difference above the threshold
};

// The comparison fed in pieces, in pixel order (a golden compared row by row as it decodes):
// the batches and the order of the sums are those of one whole comparison, so the numbers are
// the same to the last bit however the pixels are split.
class PixelCompareAccumulator {
public:
    explicit PixelCompareAccumulator(double threshold);
    // The next `pixels` RGBA8 pixels of each image.
    void add(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels);
    // The statistics of every pixel added so far.
    PixelCompareStats stats() const;

private:
    double fail_above_;
    std::size_t pixels_ = 0;  // added so far
    double total_ = 0;        // of the finished batches
    double batch_ = 0;        // of the batch under way
    PixelCompareStats stats_;
};

// `a`, `b`: `pixels` RGBA8 pixels each.
PixelCompareStats compare_rgba8_pixels(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, double threshold);

// The heat map of assets/diff_heat_map.hpp for two RGBA8 images: `out` gets `pixels` × 4 bytes.
void rgba8_diff_heat_map(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, double threshold, std::uint8_t* out);

}  // namespace eclat
