#include "assets/image_compare.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/file_io.hpp"

namespace eclat {

namespace OIIO = OIIO_NAMESPACE;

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
OIIO::ImageBuf read(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error({path.string()}, "image file not found");
    // Read through an ImageInput, not ImageBuf(path): that one registers every file in OIIO's
    // process-wide ImageCache, which keeps each file's record (and up to 100 open readers),
    // so a snapshot run of N goldens grew by ~17 KiB per golden (issue 16, bench/README.md).
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw Error({path.string()}, "cannot read image: " + OIIO::geterror());
    // The file's own pixel type: compare() normalises any type, and an 8-bit golden read as
    // 8 bits is a quarter of the memory and conversion of float.
    const OIIO::ImageSpec spec = in->spec();
    OIIO::ImageBuf buf(spec, OIIO::InitializePixels::No);
    if (!in->read_image(0, 0, 0, spec.nchannels, spec.format, buf.localpixels()))
        throw Error({path.string()}, "cannot read image: " + in->geterror());
    return buf;
}

// sRGB-encoded RGB → roughly linear light (gamma 2.2), what Yee's model expects; alpha dropped.
OIIO::ImageBuf linear_rgb(const OIIO::ImageBuf& encoded) {
    OIIO::ImageBuf rgb;
    rgb.copy(OIIO::ImageBufAlgo::channels(encoded, 3, {0, 1, 2}), OIIO::TypeDesc::FLOAT);  // pow of 8-bit values would round
    return OIIO::ImageBufAlgo::pow(rgb, 2.2f);
}

// A heat map of the difference: pixels within the threshold show the expected image dimmed to
// a quarter (so the eye finds its place), failing pixels go red → yellow → white as the largest
// channel difference grows from the threshold to 1/2.
void write_diff_heat_map(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, double threshold,
                         const std::filesystem::path& diff_path) {
    const OIIO::ImageSpec& spec = a.spec();
    const int w = spec.width, h = spec.height, n = spec.nchannels;
    std::vector<float> pa(static_cast<std::size_t>(w) * h * n), pb(pa.size());
    a.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pa.data());
    b.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pb.data());
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t p = 0; p < static_cast<std::size_t>(w) * h; ++p) {
        float e = 0;
        for (int c = 0; c < n; ++c) e = std::max(e, std::abs(pa[p * n + c] - pb[p * n + c]));
        float r, g, bl;
        if (e <= threshold) {
            const float y = n >= 3 ? 0.25f * (0.2126f * pb[p * n] + 0.7152f * pb[p * n + 1] + 0.0722f * pb[p * n + 2])
                                   : 0.25f * pb[p * n];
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
    OIIO::ImageBuf diff(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::UINT8), out.data());
    write_atomically(diff_path, [&](const std::filesystem::path& tmp) {
        if (!diff.write(tmp.string(), OIIO::TypeDesc::UINT8))
            throw Error({diff_path.string()}, "cannot write diff image: " + diff.geterror());
    });
}

CompareResult compare_buffers(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const std::string& actual_name,
                              const CompareTolerance& tolerance, const std::filesystem::path& diff_path) {
    CompareResult result;
    result.metric = tolerance.metric;
    const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        result.size_mismatch = true;
        return result;
    }
    // failthresh = threshold: pixels above it count as failures; warnthresh unused. The
    // threshold compare runs for the yee metric too: its max and mean errors go in the report.
    auto cmp = OIIO::ImageBufAlgo::compare(a, b, static_cast<float>(tolerance.threshold),
                                           static_cast<float>(tolerance.threshold));
    // CompareResults::error is also set when pixels fail, so ask the buffers about real errors.
    if (a.has_error() || b.has_error()) throw Error({actual_name}, "image comparison failed: " + a.geterror() + b.geterror());
    result.max_error = cmp.maxerror;
    result.mean_error = cmp.meanerror;
    result.failing_pixels = static_cast<long long>(cmp.nfail);
    result.total_pixels = static_cast<long long>(sa.width) * sa.height;
    if (tolerance.metric == CompareMetric::yee) {
        OIIO::ImageBufAlgo::CompareResults yee;
        int failing = OIIO::ImageBufAlgo::compare_Yee(linear_rgb(a), linear_rgb(b), yee);
        if (failing < 0) throw Error({actual_name}, "perceptual (yee) comparison failed");
        result.failing_pixels = failing;
    }
    result.passed = static_cast<double>(result.failing_pixels) <= tolerance.max_failing_fraction * result.total_pixels;
    if (!result.passed && !diff_path.empty()) write_diff_heat_map(a, b, tolerance.threshold, diff_path);
    return result;
}
}  // namespace

CompareResult compare_images(const std::filesystem::path& actual, const std::filesystem::path& expected,
                             const CompareTolerance& tolerance, const std::filesystem::path& diff_path) {
    OIIO::ImageBuf a = read(actual);
    OIIO::ImageBuf b = read(expected);
    return compare_buffers(a, b, actual.string(), tolerance, diff_path);
}

CompareResult compare_rgba8(const std::vector<std::uint8_t>& actual, int width, int height, const std::filesystem::path& expected,
                            const CompareTolerance& tolerance, const std::filesystem::path& diff_path) {
    if (actual.size() != static_cast<std::size_t>(width) * height * 4)
        throw Error({expected.string()}, "compare_rgba8: buffer size does not match " + std::to_string(width) + "x" +
                                             std::to_string(height) + " RGBA8");
    OIIO::ImageBuf b = read(expected);
    // Wraps the caller's pixels (no copy); compare reads them as normalised floats.
    OIIO::ImageBuf a(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8), const_cast<std::uint8_t*>(actual.data()));
    return compare_buffers(a, b, "render of " + expected.string(), tolerance, diff_path);
}

}  // namespace eclat
