// Snapshot comparison inside the module: ImageBufAlgo::compare for the threshold metric and
// compare_Yee for the perceptual one, and the diff heat map, as assets/image_compare.hpp
// describes. The caller checks the files exist and writes the heat map (atomically).
#include <algorithm>
#include <cmath>
#include <exception>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "assets/oiio/oiio_parts.hpp"

namespace eclat::oiio_module {

namespace OIIO = OIIO_NAMESPACE;

namespace {
bool read(const char* path, OIIO::ImageBuf& buf, std::string& error) {
    // Read through an ImageInput, not ImageBuf(path): that one registers every file in OIIO's
    // process-wide ImageCache, which keeps each file's record (and up to 100 open readers),
    // so a snapshot run of N goldens grew by ~17 KiB per golden (issue 16, bench/README.md).
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        error = "cannot read image: " + OIIO::geterror();
        return false;
    }
    // The file's own pixel type: compare() normalises any type, and an 8-bit golden read as
    // 8 bits is a quarter of the memory and conversion of float.
    const OIIO::ImageSpec spec = in->spec();
    buf.reset(spec, OIIO::InitializePixels::No);
    if (in->read_image(0, 0, 0, spec.nchannels, spec.format, buf.localpixels())) return true;
    error = "cannot read image: " + in->geterror();
    return false;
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
std::vector<std::uint8_t> diff_heat_map(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, double threshold) {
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
    return out;
}

bool compare_buffers(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const CompareRequest& request, CompareReport& report,
                     std::string& error) {
    const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
    report.width = sa.width;
    report.height = sa.height;
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        report.size_mismatch = true;
        return true;
    }
    // failthresh = threshold: pixels above it count as failures; warnthresh unused. The
    // threshold compare runs for the yee metric too: its max and mean errors go in the report.
    auto cmp = OIIO::ImageBufAlgo::compare(a, b, static_cast<float>(request.threshold), static_cast<float>(request.threshold));
    // CompareResults::error is also set when pixels fail, so ask the buffers about real errors.
    if (a.has_error() || b.has_error()) {
        error = "image comparison failed: " + a.geterror() + b.geterror();
        return false;
    }
    report.max_error = cmp.maxerror;
    report.mean_error = cmp.meanerror;
    report.failing = static_cast<long long>(cmp.nfail);
    if (request.yee) {
        OIIO::ImageBufAlgo::CompareResults yee;
        const int failing = OIIO::ImageBufAlgo::compare_Yee(linear_rgb(a), linear_rgb(b), yee);
        if (failing < 0) {
            error = "perceptual (yee) comparison failed";
            return false;
        }
        report.failing = failing;
    }
    const double total = static_cast<double>(static_cast<long long>(sa.width) * sa.height);
    if (request.want_diff && static_cast<double>(report.failing) > request.max_failing_fraction * total)
        report.diff_rgba8 = diff_heat_map(a, b, request.threshold);
    return true;
}
}  // namespace

bool compare_images(const char* actual_path, const std::uint8_t* actual_rgba8, int width, int height, const char* expected_path,
                    const CompareRequest* request, CompareReport* report, std::string* error) {
    try {
        OIIO::ImageBuf a, b;
        if (actual_rgba8) {
            // Wraps the caller's pixels (no copy); compare reads them as normalised floats.
            a.reset(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8), const_cast<std::uint8_t*>(actual_rgba8));
        } else if (!read(actual_path, a, *error)) {
            report->unreadable = 1;
            return false;
        }
        if (!read(expected_path, b, *error)) {
            report->unreadable = 2;
            return false;
        }
        return compare_buffers(a, b, *request, *report, *error);
    } catch (const std::exception& e) {
        *error = std::string("image comparison failed: ") + e.what();
        return false;
    }
}

}  // namespace eclat::oiio_module
