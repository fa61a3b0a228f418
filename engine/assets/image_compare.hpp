#pragma once
// Snapshot comparison through OpenImageIO's ImageBufAlgo::compare: a pixel fails when any
// channel differs by more than `threshold`; the images match when the failing fraction is at
// most `max_failing_fraction`.
#include <filesystem>
#include <string>

namespace eclat {

struct CompareTolerance {
    double threshold = 2.0 / 255.0;      // per channel, in [0, 1]
    double max_failing_fraction = 0.0;   // of all pixels
};

struct CompareResult {
    bool size_mismatch = false;
    bool passed = false;
    double max_error = 0.0;
    double mean_error = 0.0;
    long long failing_pixels = 0;
    long long total_pixels = 0;
    std::string summary() const;
};

// Compares two image files; when they differ and `diff_path` is not empty, writes a diff image
// there (absolute difference, scaled ×8 so small errors are visible).
CompareResult compare_images(const std::filesystem::path& actual, const std::filesystem::path& expected,
                             const CompareTolerance& tolerance, const std::filesystem::path& diff_path = {});

}  // namespace eclat
