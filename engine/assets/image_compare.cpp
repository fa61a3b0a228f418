#include "assets/image_compare.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>

#include "core/error.hpp"
#include "core/file_io.hpp"

namespace eclat {

namespace OIIO = OIIO_NAMESPACE;

std::string CompareResult::summary() const {
    if (size_mismatch) return "image sizes differ";
    char text[200];
    std::snprintf(text, sizeof text, "%lld of %lld pixels over threshold (%.4f%%), max error %.4f (%.1f/255), mean %.6f",
                  failing_pixels, total_pixels, total_pixels ? 100.0 * failing_pixels / total_pixels : 0.0, max_error,
                  max_error * 255.0, mean_error);
    return text;
}

namespace {
OIIO::ImageBuf read(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error({path.string()}, "image file not found");
    OIIO::ImageBuf buf(path.string());
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw Error({path.string()}, "cannot read image: " + buf.geterror());
    return buf;
}
}  // namespace

CompareResult compare_images(const std::filesystem::path& actual, const std::filesystem::path& expected,
                             const CompareTolerance& tolerance, const std::filesystem::path& diff_path) {
    OIIO::ImageBuf a = read(actual);
    OIIO::ImageBuf b = read(expected);
    CompareResult result;
    const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        result.size_mismatch = true;
        return result;
    }
    // failthresh = threshold: pixels above it count as failures; warnthresh unused.
    auto cmp = OIIO::ImageBufAlgo::compare(a, b, static_cast<float>(tolerance.threshold),
                                           static_cast<float>(tolerance.threshold));
    // CompareResults::error is also set when pixels fail, so ask the buffers about real errors.
    if (a.has_error() || b.has_error()) throw Error({actual.string()}, "image comparison failed: " + a.geterror() + b.geterror());
    result.max_error = cmp.maxerror;
    result.mean_error = cmp.meanerror;
    result.failing_pixels = static_cast<long long>(cmp.nfail);
    result.total_pixels = static_cast<long long>(sa.width) * sa.height;
    result.passed = static_cast<double>(result.failing_pixels) <= tolerance.max_failing_fraction * result.total_pixels;
    if (!result.passed && !diff_path.empty()) {
        OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
        diff = OIIO::ImageBufAlgo::mul(diff, 8.0f);
        // Keep alpha opaque so the diff is visible in any viewer.
        if (diff.nchannels() == 4) {
            const float one = 1.0f;
            diff = OIIO::ImageBufAlgo::channels(diff, 4, {0, 1, 2, -1}, {0.0f, 0.0f, 0.0f, one});
        }
        write_atomically(diff_path, [&](const std::filesystem::path& tmp) {
            if (!diff.write(tmp.string(), OIIO::TypeDesc::UINT8))
                throw Error({diff_path.string()}, "cannot write diff image: " + diff.geterror());
        });
    }
    return result;
}

}  // namespace eclat
