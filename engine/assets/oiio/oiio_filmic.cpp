// Blender 3's Filmic view through OpenColorIO, inside the module: the tables a shader needs to
// repeat it (bake_filmic) and the view itself (apply_filmic, the tests' reference).
//
// Blender's config defines the view's colour space "Filmic sRGB" as a group: Linear → "Filmic
// Log" (an lg2 allocation, a 65³ cube, a uniform allocation), then a 1D base-contrast curve file.
// The tables sample those two stages separately at the nodes of OCIO's own LUTs, so trilinear
// use of the 1D curve and a tetrahedral lookup of the cube (what OCIO does) reproduce the view
// up to float rounding instead of approximating one combined LUT.
#include <cmath>
#include <exception>

#include <OpenColorIO/OpenColorIO.h>

#include "assets/oiio/oiio_parts.hpp"

namespace eclat::oiio_module {

namespace OCIO = OCIO_NAMESPACE;

namespace {
constexpr const char* kDisplay = "sRGB";
constexpr const char* kView = "Filmic";
constexpr int kCubeSize = 65;     // filmic_desat65cube.spi3d's size: the nodes are OCIO's own
constexpr int kCurveSize = 4096;  // the base-contrast .spi1d's length over [0, 1]

OCIO::ConstProcessorRcPtr whole_view(const OCIO::ConstConfigRcPtr& config) {
    auto transform = OCIO::DisplayViewTransform::Create();
    transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
    transform->setDisplay(kDisplay);
    transform->setView(kView);
    return config->getProcessor(transform);
}

// The allocation's range from the log space's first transform: lg2 over [vars[0], vars[1]].
bool log_range(const OCIO::ConstConfigRcPtr& config, const char* log_space, float* lo, float* hi, std::string* error) {
    OCIO::ConstColorSpaceRcPtr space = config->getColorSpace(log_space);
    auto group = space
                     ? OCIO::DynamicPtrCast<const OCIO::GroupTransform>(space->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE))
                     : nullptr;
    auto allocation = group && group->getNumTransforms() > 0
                          ? OCIO::DynamicPtrCast<const OCIO::AllocationTransform>(group->getTransform(0))
                          : nullptr;
    if (!allocation || allocation->getAllocation() != OCIO::ALLOCATION_LG2 || allocation->getNumVars() < 2) {
        *error = std::string("colour space '") + log_space + "' does not start with an lg2 allocation";
        return false;
    }
    float vars[3] = {0, 0, 0};
    allocation->getVars(vars);
    *lo = vars[0];
    *hi = vars[1];
    return true;
}
}  // namespace

bool bake_filmic(const char* config_path, FilmicTables* tables, std::string* error) {
    try {
        OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(config_path);
        const char* view_space = config->getDisplayViewColorSpaceName(kDisplay, kView);
        OCIO::ConstColorSpaceRcPtr space = view_space && *view_space ? config->getColorSpace(view_space) : nullptr;
        if (!space) {
            *error = "no view 'Filmic' on display 'sRGB'";
            return false;
        }
        auto group = OCIO::DynamicPtrCast<const OCIO::GroupTransform>(space->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE));
        auto to_log = group && group->getNumTransforms() == 2
                          ? OCIO::DynamicPtrCast<const OCIO::ColorSpaceTransform>(group->getTransform(0))
                          : nullptr;
        auto curve_file = to_log ? OCIO::DynamicPtrCast<const OCIO::FileTransform>(group->getTransform(1)) : nullptr;
        if (!curve_file) {
            *error = std::string("view colour space '") + view_space +
                     "' is not Blender 3's two stages (a log colour space, then a curve file)";
            return false;
        }
        FilmicTables out;
        if (!log_range(config, to_log->getDst(), &out.log2_min, &out.log2_max, error)) return false;

        // The cube: Linear → log space at the lg2 shaper's nodes.
        const int n = kCubeSize;
        out.cube_size = n;
        out.cube.resize(static_cast<std::size_t>(n) * n * n * 3);
        auto node = [&](int i) { return std::exp2(out.log2_min + (out.log2_max - out.log2_min) * float(i) / float(n - 1)); };
        for (int b = 0; b < n; ++b)
            for (int g = 0; g < n; ++g)
                for (int r = 0; r < n; ++r) {
                    float* p = &out.cube[((static_cast<std::size_t>(b) * n + g) * n + r) * 3];
                    p[0] = node(r), p[1] = node(g), p[2] = node(b);
                }
        auto log_stage = OCIO::ColorSpaceTransform::Create();
        log_stage->setSrc(OCIO::ROLE_SCENE_LINEAR);
        log_stage->setDst(to_log->getDst());
        OCIO::PackedImageDesc cube(out.cube.data(), static_cast<long>(n) * n * n, 1, 3);
        config->getProcessor(log_stage)->getDefaultCPUProcessor()->apply(cube);

        // The curve at its file's own nodes (grey triples; the curve is the same on each channel).
        std::vector<float> grey(kCurveSize * 3);
        for (int i = 0; i < kCurveSize; ++i) grey[i * 3] = grey[i * 3 + 1] = grey[i * 3 + 2] = float(i) / float(kCurveSize - 1);
        OCIO::PackedImageDesc line(grey.data(), kCurveSize, 1, 3);
        config->getProcessor(curve_file)->getDefaultCPUProcessor()->apply(line);
        out.curve.resize(kCurveSize);
        for (int i = 0; i < kCurveSize; ++i) out.curve[i] = grey[i * 3];
        *tables = std::move(out);
        return true;
    } catch (const std::exception& e) {
        *error = std::string("OpenColorIO: ") + e.what();
        return false;
    }
}

bool apply_filmic(const char* config_path, float* rgb, std::size_t count, std::string* error) {
    try {
        OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(config_path);
        OCIO::PackedImageDesc image(rgb, static_cast<long>(count), 1, 3);
        whole_view(config)->getDefaultCPUProcessor()->apply(image);
        return true;
    } catch (const std::exception& e) {
        *error = std::string("OpenColorIO: ") + e.what();
        return false;
    }
}

}  // namespace eclat::oiio_module
