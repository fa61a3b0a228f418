// Blender 3's Filmic view through OpenColorIO, inside the module: the tables a shader needs to
// repeat it (bake_filmic) and the view itself (apply_filmic, the tests' reference).
//
// Blender's config defines the view's colour space "Filmic sRGB" as a group: Linear → "Filmic
// Log" (an lg2 allocation, a 65³ cube, a uniform allocation), then a 1D base-contrast curve file.
// The tables sample those two stages separately at the nodes of OCIO's own LUTs, so trilinear
// use of the 1D curve and a tetrahedral lookup of the cube (what OCIO does) reproduce the view
// up to float rounding instead of approximating one combined LUT. A look adds one more
// per-channel table between two passes through the cube (FilmicTables::look).
#include <algorithm>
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

// The space a look ends in (its process space), or "" where Blender drops the look: what
// Blender's display processor asks OCIO (LookTransform::GetLooksResultColorSpace).
std::string look_result_space(const OCIO::ConstConfigRcPtr& config, const char* look) {
    if (!look || !*look) return {};
    if (!config->getLook(look)) throw OCIO::Exception((std::string("the config has no look '") + look + "'").c_str());
    const char* space = OCIO::LookTransform::GetLooksResultColorSpace(config, config->getCurrentContext(), look);
    return space ? space : "";
}

// Blender 3.4's display processor (intern/opencolorio/ocio_impl.cc, createDisplayProcessor) with
// exposure 0 and gamma 1: a LookTransform into the look's result space, then the display/view
// from there with the view's own looks bypassed.
OCIO::ConstProcessorRcPtr whole_view(const OCIO::ConstConfigRcPtr& config, const char* look) {
    auto group = OCIO::GroupTransform::Create();
    std::string from = OCIO::ROLE_SCENE_LINEAR;
    const std::string look_space = look_result_space(config, look);
    if (!look_space.empty()) {
        auto look_transform = OCIO::LookTransform::Create();
        look_transform->setSrc(from.c_str());
        look_transform->setDst(look_space.c_str());
        look_transform->setLooks(look);
        group->appendTransform(look_transform);
        from = look_space;
    }
    auto transform = OCIO::DisplayViewTransform::Create();
    transform->setSrc(from.c_str());
    transform->setLooksBypass(!look_space.empty());
    transform->setDisplay(kDisplay);
    transform->setView(kView);
    group->appendTransform(transform);
    return config->getProcessor(group);
}

// A per-channel stage sampled at `size` grey nodes over [0, max] (OCIO's 1D LUTs there are per
// channel and equal on each, so the red output serves all three).
std::vector<float> sample_curve(const OCIO::ConstConfigRcPtr& config, const OCIO::ConstTransformRcPtr& stage, int size,
                                float max = 1.0f) {
    std::vector<float> grey(static_cast<std::size_t>(size) * 3);
    for (int i = 0; i < size; ++i) grey[i * 3] = grey[i * 3 + 1] = grey[i * 3 + 2] = max * float(i) / float(size - 1);
    OCIO::PackedImageDesc line(grey.data(), size, 1, 3);
    config->getProcessor(stage)->getDefaultCPUProcessor()->apply(line);
    std::vector<float> out(static_cast<std::size_t>(size));
    for (int i = 0; i < size; ++i) out[i] = grey[i * 3];
    return out;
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

bool bake_filmic(const char* config_path, const char* look, FilmicTables* tables, std::string* error) {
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

        // The curve at its file's own nodes.
        out.curve = sample_curve(config, curve_file, kCurveSize);

        // A look: from the first cube's output (the look's process space must be that log
        // space) through the look's transform and back to Linear, then the view's lg2 shaper,
        // at the look files' nodes (they are 4096-entry curves over [0, 1] like the base one).
        const std::string look_space = look_result_space(config, look);
        if (!look_space.empty()) {
            if (look_space != to_log->getDst()) {
                *error = std::string("look '") + look + "' works in '" + look_space + "', not the view's '" + to_log->getDst() +
                         "'";
                return false;
            }
            auto shaper = OCIO::DynamicPtrCast<const OCIO::GroupTransform>(
                config->getColorSpace(to_log->getDst())->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE));
            auto middle = OCIO::GroupTransform::Create();
            // "Medium Contrast" has no transform at all; Blender still sends it through.
            if (OCIO::ConstTransformRcPtr look_transform = config->getLook(look)->getTransform())
                middle->appendTransform(look_transform->createEditableCopy());
            auto to_linear = OCIO::ColorSpaceTransform::Create();
            to_linear->setSrc(to_log->getDst());
            to_linear->setDst(OCIO::ROLE_SCENE_LINEAR);
            middle->appendTransform(to_linear);
            middle->appendTransform(shaper->getTransform(0)->createEditableCopy());  // checked lg2 by log_range
            // The cube's outputs reach 1/0.66; a look's first curve clamps them to [0, 1], so its
            // nodes are the table's. Where nothing clamps (an empty look) the table spans them all.
            const float cube_max = *std::max_element(out.cube.begin(), out.cube.end());
            const std::vector<float> ends = sample_curve(config, middle, 2, std::max(cube_max, 1.0f));
            const std::vector<float> at_one = sample_curve(config, middle, 2, 1.0f);
            out.look_max = std::abs(ends[1] - at_one[1]) <= 1e-6f ? 1.0f : std::max(cube_max, 1.0f);
            out.look = sample_curve(config, middle, kCurveSize, out.look_max);
        }
        *tables = std::move(out);
        return true;
    } catch (const std::exception& e) {
        *error = std::string("OpenColorIO: ") + e.what();
        return false;
    }
}

bool apply_filmic(const char* config_path, const char* look, float* rgb, std::size_t count, std::string* error) {
    try {
        OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(config_path);
        OCIO::PackedImageDesc image(rgb, static_cast<long>(count), 1, 3);
        whole_view(config, look)->getDefaultCPUProcessor()->apply(image);
        return true;
    } catch (const std::exception& e) {
        *error = std::string("OpenColorIO: ") + e.what();
        return false;
    }
}

}  // namespace eclat::oiio_module
