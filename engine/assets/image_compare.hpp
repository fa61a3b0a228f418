#pragma once
// Snapshot comparison: with the threshold metric (ImageBufAlgo::compare's numbers) a pixel
// fails when any channel differs by more than `threshold`; with the yee metric
// (ImageBufAlgo::compare_Yee, Hector Yee's perceptual test) a pixel fails when a viewer would
// see the difference. The images match when the failing fraction is at most
// `max_failing_fraction`.
//
// Where it runs: the threshold metric on opaque 8-bit RGBA PNGs (every golden eclat writes) is
// computed in process (assets/pixel_compare.hpp: libspng decodes, the same numbers as
// OpenImageIO); the yee metric and any other golden go through OpenImageIO's module, loaded on
// the first such comparison, so a run of PNG goldens never loads it.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace eclat {

enum class CompareMetric { threshold, yee };

// automatic: in process when that gives OpenImageIO's result (above), else the module; oiio:
// the module always (tests check the two agree). A result says which one compared.
enum class CompareBackend { automatic, in_process, oiio };

struct CompareTolerance {
    double threshold = 2.0 / 255.0;  // per channel, in [0, 1]
    double max_failing_fraction = 0.0;  // of all pixels
    CompareMetric metric = CompareMetric::threshold;
};

struct CompareResult {
    CompareMetric metric = CompareMetric::threshold;
    CompareBackend backend = CompareBackend::automatic;  // in_process or oiio once compared
    bool size_mismatch = false;
    bool passed = false;
    double max_error = 0.0;
    double mean_error = 0.0;
    long long failing_pixels = 0;
    long long total_pixels = 0;
    std::string summary() const;
};

// Compares two image files; when they differ and `diff_path` is not empty, writes a diff heat
// map there (see write_diff_heat_map).
CompareResult compare_images(const std::filesystem::path& actual, const std::filesystem::path& expected,
                             const CompareTolerance& tolerance, const std::filesystem::path& diff_path = {},
                             CompareBackend backend = CompareBackend::automatic);

// The same for a render still in memory (RGBA8, top row first), so a passing snapshot is never
// encoded to PNG at all.
CompareResult compare_rgba8(std::span<const std::uint8_t> actual, int width, int height, const std::filesystem::path& expected,
                            const CompareTolerance& tolerance, const std::filesystem::path& diff_path = {},
                            CompareBackend backend = CompareBackend::automatic);

// "threshold" / "yee" and back; parse throws Error naming the accepted names.
std::string metric_name(CompareMetric metric);
CompareMetric parse_metric(const std::string& name);

}  // namespace eclat
