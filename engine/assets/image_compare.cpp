#include "assets/image_compare.hpp"

#include <cstdio>

#include "assets/image.hpp"
#include "assets/oiio_module.hpp"
#include "core/error.hpp"

namespace eclat {

std::string metric_name(CompareMetric metric) { return metric == CompareMetric::yee ? "yee" : "threshold"; }

CompareMetric parse_metric(const std::string& name) {
    if (name == "threshold") return CompareMetric::threshold;
    if (name == "yee") return CompareMetric::yee;
    throw Error("unknown comparison metric '" + name + "'; expected threshold or yee");
}

std::string CompareResult::summary() const {
    if (size_mismatch) return "image sizes differ";
    char text[240];
    std::snprintf(text, sizeof text, "%lld of %lld pixels %s (%.4f%%), max error %.4f (%.1f/255), mean %.6f", failing_pixels,
                  total_pixels, metric == CompareMetric::yee ? "visibly different (yee)" : "over threshold",
                  total_pixels ? 100.0 * failing_pixels / total_pixels : 0.0, max_error, max_error * 255.0, mean_error);
    return text;
}

namespace {
void require_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error({path.string()}, "image file not found");
}

// `actual_rgba8` null: the file `actual`. The heat map, when the module made one, is written
// here (atomically; by its extension, PNG through libspng).
CompareResult compare(const std::filesystem::path& actual, const std::uint8_t* actual_rgba8, int width, int height,
                      const std::filesystem::path& expected, const std::string& actual_name, const CompareTolerance& tolerance,
                      const std::filesystem::path& diff_path) {
    if (!actual_rgba8) require_file(actual);
    require_file(expected);
    const oiio_module::Api& api = load_oiio_module(actual_name);
    oiio_module::CompareRequest request;
    request.threshold = tolerance.threshold;
    request.yee = tolerance.metric == CompareMetric::yee;
    request.want_diff = !diff_path.empty();
    request.max_failing_fraction = tolerance.max_failing_fraction;
    oiio_module::CompareReport report;
    std::string error;
    if (!api.compare(actual.c_str(), actual_rgba8, width, height, expected.c_str(), &request, &report, &error)) {
        // A file that cannot be read is named; a failure of the comparison itself names the render.
        const std::string name = report.unreadable == 1   ? actual.string()
                                 : report.unreadable == 2 ? expected.string()
                                                          : actual_name;
        throw Error({name}, error);
    }
    CompareResult result;
    result.metric = tolerance.metric;
    if (report.size_mismatch) {
        result.size_mismatch = true;
        return result;
    }
    result.max_error = report.max_error;
    result.mean_error = report.mean_error;
    result.failing_pixels = report.failing;
    result.total_pixels = static_cast<long long>(report.width) * report.height;
    result.passed = static_cast<double>(result.failing_pixels) <= tolerance.max_failing_fraction * result.total_pixels;
    if (!result.passed && !report.diff_rgba8.empty()) {
        try {
            save_image_rgba8(diff_path, report.width, report.height, report.diff_rgba8);
        } catch (const Error& e) {
            throw Error({diff_path.string()}, "cannot write diff image: " + e.message());
        }
    }
    return result;
}
}  // namespace

CompareResult compare_images(const std::filesystem::path& actual, const std::filesystem::path& expected,
                             const CompareTolerance& tolerance, const std::filesystem::path& diff_path) {
    return compare(actual, nullptr, 0, 0, expected, actual.string(), tolerance, diff_path);
}

CompareResult compare_rgba8(const std::vector<std::uint8_t>& actual, int width, int height, const std::filesystem::path& expected,
                            const CompareTolerance& tolerance, const std::filesystem::path& diff_path) {
    if (actual.size() != static_cast<std::size_t>(width) * height * 4)
        throw Error({expected.string()}, "compare_rgba8: buffer size does not match " + std::to_string(width) + "x" +
                                             std::to_string(height) + " RGBA8");
    return compare({}, actual.data(), width, height, expected, "render of " + expected.string(), tolerance, diff_path);
}

}  // namespace eclat
