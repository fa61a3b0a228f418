#include "assets/image_compare.hpp"

#include <cstdio>
#include <fstream>
#include <optional>

#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "assets/oiio_module.hpp"
#include "assets/pixel_compare.hpp"
#include "assets/png_inflate.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"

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

// The heat map, when the comparison made one, goes here (atomically; by its extension, PNG
// through libspng).
void save_diff(const std::filesystem::path& diff_path, int width, int height, const std::vector<std::uint8_t>& rgba8) {
    try {
        save_image_rgba8(diff_path, width, height, rgba8);
    } catch (const Error& e) {
        throw Error({diff_path.string()}, "cannot write diff image: " + e.message());
    }
}

// `file` decoded by libspng when OpenImageIO would read the very same values: an 8-bit RGBA
// PNG with every pixel opaque. (OpenImageIO premultiplies a PNG's colour by its alpha on read,
// and reads grey or RGB files with fewer channels, which compare() calls a size mismatch.)
// Empty otherwise, and for a file libspng refuses: OpenImageIO then reads it, or says why.
std::optional<ImageData> opaque_rgba8_png(const std::filesystem::path& file) {
    std::uint8_t head[8] = {};
    {
        std::ifstream in(file, std::ios::binary);
        in.read(reinterpret_cast<char*>(head), sizeof head);
        if (!has_png_signature(head, static_cast<std::size_t>(in.gcount()))) return std::nullopt;
    }
    std::optional<ImageData> image;
    try {
        image = load_image(file);
    } catch (const Error&) {
        return std::nullopt;
    }
    if (image->type != PixelType::u8 || image->source_channels != 4) return std::nullopt;
    for (std::size_t i = 3; i < image->pixels.size(); i += 4)
        if (image->pixels[i] != 255) return std::nullopt;
    return image;
}

// `file`'s bytes in `bytes`, whose capacity is kept between calls: a golden read into memory
// already resident costs no fresh pages. False when it cannot be read (the whole-image path
// then says why).
bool read_into(const std::filesystem::path& file, std::vector<std::uint8_t>& bytes) {
    try {
        check_file_size(file);
    } catch (const Error&) {
        return false;
    }
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in) return false;
    const auto size = static_cast<std::size_t>(in.tellg());
    if (size > bytes.capacity()) {
        std::vector<std::uint8_t>().swap(bytes);  // no copy of the old contents
        bytes.reserve(size + size / 4);          // room for the next, slightly larger golden
    }
    bytes.resize(size);
    in.seekg(0);
    return static_cast<bool>(in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)));
}

CompareResult finished(const CompareTolerance& tolerance, CompareBackend backend, int width, int height, double max_error,
                       double mean_error, long long failing) {
    CompareResult result;
    result.metric = tolerance.metric;
    result.backend = backend;
    result.max_error = max_error;
    result.mean_error = mean_error;
    result.failing_pixels = failing;
    result.total_pixels = static_cast<long long>(width) * height;
    result.passed = static_cast<double>(result.failing_pixels) <= tolerance.max_failing_fraction * result.total_pixels;
    return result;
}

// The threshold comparison of a render with a golden decoded row by row into one row buffer,
// each row compared as it comes (PixelCompareAccumulator: the numbers of a whole comparison):
// a 1280x720 golden then needs no 3.7 MB of fresh pages and no second pass over its alpha.
// Empty where the whole-image path must decide: the golden is not an opaque 8-bit RGBA PNG in
// rows (opaque_rgba8_png's test, applied as rows come; interlaced files are decoded whole), its
// size differs, or libspng refuses it. The render must be `width` x `height` RGBA8.
std::optional<CompareResult> compare_golden_rows(const std::uint8_t* actual, int width, int height,
                                                 const std::filesystem::path& expected, const CompareTolerance& tolerance) {
    // One per thread (the snapshot finisher's), kept: the golden's bytes and one decoded row.
    thread_local std::vector<std::uint8_t> bytes, row;
    if (!read_into(expected, bytes) || !has_png_signature(bytes.data(), bytes.size())) return std::nullopt;
    try {
        PngRows rows(bytes.data(), bytes.size(), expected.string());
        const ImageData& header = rows.header();
        if (!rows.rows_in_order() || header.source_channels != 4 || header.width != width || header.height != height)
            return std::nullopt;
        const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
        PixelCompareAccumulator accumulator(tolerance.threshold);
        // The plainest files (every golden eclat writes) decode whole through libdeflate into
        // a buffer kept for the next golden; the others row by row.
        thread_local std::vector<std::uint8_t> whole;
        if (whole.size() < plain_png_work_bytes(width, height)) {
            std::vector<std::uint8_t>().swap(whole);
            whole.resize(plain_png_work_bytes(width, height));
        }
        if (rows.decode_plain(whole.data())) {
            for (std::size_t i = 3; i < row_bytes * static_cast<std::size_t>(height); i += 4)
                if (whole[i] != 255) return std::nullopt;
            accumulator.add(actual, whole.data(), static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
            const PixelCompareStats stats = accumulator.stats();
            return finished(tolerance, CompareBackend::in_process, width, height, stats.max_error, stats.mean_error,
                            stats.failing);
        }
        row.resize(row_bytes);
        for (int y = 0; y < height; ++y) {
            rows.next_rgba8(row.data());
            for (std::size_t i = 3; i < row_bytes; i += 4)
                if (row[i] != 255) return std::nullopt;
            accumulator.add(actual + static_cast<std::size_t>(y) * row_bytes, row.data(), static_cast<std::size_t>(width));
        }
        const PixelCompareStats stats = accumulator.stats();
        return finished(tolerance, CompareBackend::in_process, width, height, stats.max_error, stats.mean_error, stats.failing);
    } catch (const Error&) {
        return std::nullopt;
    }
}

// The threshold metric without OpenImageIO, when both images qualify (opaque_rgba8_png).
std::optional<CompareResult> compare_in_process(const std::filesystem::path& actual, const std::uint8_t* actual_rgba8, int width,
                                                int height, const std::filesystem::path& expected,
                                                const CompareTolerance& tolerance, const std::filesystem::path& diff_path) {
    std::optional<ImageData> actual_file;
    if (!actual_rgba8) {
        actual_file = opaque_rgba8_png(actual);
        if (!actual_file) return std::nullopt;
        actual_rgba8 = actual_file->pixels.data();
        width = actual_file->width;
        height = actual_file->height;
    }
    // A failing comparison that wants its heat map needs the whole golden: it is decoded again
    // below (the same numbers), which only failures pay.
    if (std::optional<CompareResult> result = compare_golden_rows(actual_rgba8, width, height, expected, tolerance))
        if (result->passed || diff_path.empty()) return result;
    std::optional<ImageData> golden = opaque_rgba8_png(expected);
    if (!golden) return std::nullopt;
    if (golden->width != width || golden->height != height) {
        CompareResult result;
        result.metric = tolerance.metric;
        result.backend = CompareBackend::in_process;
        result.size_mismatch = true;
        return result;
    }
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    const PixelCompareStats stats = compare_rgba8_pixels(actual_rgba8, golden->pixels.data(), pixels, tolerance.threshold);
    CompareResult result = finished(tolerance, CompareBackend::in_process, width, height, stats.max_error, stats.mean_error,
                                    stats.failing);
    if (!result.passed && !diff_path.empty()) {
        std::vector<std::uint8_t> heat(pixels * 4);
        rgba8_diff_heat_map(actual_rgba8, golden->pixels.data(), pixels, tolerance.threshold, heat.data());
        save_diff(diff_path, width, height, heat);
    }
    return result;
}

// `actual_rgba8` null: the file `actual`.
CompareResult compare(const std::filesystem::path& actual, const std::uint8_t* actual_rgba8, int width, int height,
                      const std::filesystem::path& expected, const std::string& actual_name, const CompareTolerance& tolerance,
                      const std::filesystem::path& diff_path, CompareBackend backend) {
    if (!actual_rgba8) require_file(actual);
    require_file(expected);
    // Yee's perceptual metric stays OpenImageIO's (compare_Yee); so does any golden whose
    // values only OpenImageIO's reader gives.
    if (backend != CompareBackend::oiio && tolerance.metric == CompareMetric::threshold)
        if (std::optional<CompareResult> result = compare_in_process(actual, actual_rgba8, width, height, expected, tolerance,
                                                                     diff_path))
            return *result;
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
    if (report.size_mismatch) {
        CompareResult result;
        result.metric = tolerance.metric;
        result.backend = CompareBackend::oiio;
        result.size_mismatch = true;
        return result;
    }
    CompareResult result = finished(tolerance, CompareBackend::oiio, report.width, report.height, report.max_error,
                                    report.mean_error, report.failing);
    if (!result.passed && !report.diff_rgba8.empty()) save_diff(diff_path, report.width, report.height, report.diff_rgba8);
    return result;
}
}  // namespace

CompareResult compare_images(const std::filesystem::path& actual, const std::filesystem::path& expected,
                             const CompareTolerance& tolerance, const std::filesystem::path& diff_path, CompareBackend backend) {
    return compare(actual, nullptr, 0, 0, expected, actual.string(), tolerance, diff_path, backend);
}

CompareResult compare_rgba8(std::span<const std::uint8_t> actual, int width, int height, const std::filesystem::path& expected,
                            const CompareTolerance& tolerance, const std::filesystem::path& diff_path, CompareBackend backend) {
    if (actual.size() != static_cast<std::size_t>(width) * height * 4)
        throw Error({expected.string()}, "compare_rgba8: buffer size does not match " + std::to_string(width) + "x" +
                                             std::to_string(height) + " RGBA8");
    return compare({}, actual.data(), width, height, expected, "render of " + expected.string(), tolerance, diff_path, backend);
}

}  // namespace eclat
