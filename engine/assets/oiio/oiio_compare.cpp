// Snapshot comparison inside the module: ImageBufAlgo::compare for the threshold metric and
// compare_Yee for the perceptual one, and the diff heat map (assets/diff_heat_map.hpp), as
// assets/image_compare.hpp describes; 8-bit PNG goldens under the threshold metric are compared
// in process instead (assets/pixel_compare.hpp). The caller checks the files exist and writes the heat map (atomically).
#include <algorithm>
#include <cmath>
#include <exception>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "assets/diff_heat_map.hpp"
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

std::vector<std::uint8_t> diff_heat_map(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, double threshold) {
    const OIIO::ImageSpec& spec = a.spec();
    const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
    std::vector<float> pa(pixels * spec.nchannels), pb(pa.size());
    a.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pa.data());
    b.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pb.data());
    std::vector<std::uint8_t> out(pixels * 4);
    eclat::diff_heat_map(pa.data(), pb.data(), pixels, spec.nchannels, threshold, out.data());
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
