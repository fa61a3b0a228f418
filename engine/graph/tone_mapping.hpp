#pragma once
// The display transform's choices: exposure in stops and a tone-mapping curve, settable by the
// pass graph, the scene and the command line (CLI over scene over pass graph). Names only; the
// curves live in render/frame/tone_curves.hpp (CPU mirror) and shaders/include/tonemap.glsl.
#include <optional>
#include <string>
#include <vector>

namespace eclat {

// The TONEMAP_* values of shaders/include/tonemap.glsl.
enum class ToneMapper {
    none = 0,     // clamp to [0, 1]: Blender's Standard view; the lab's analytic default
    neutral = 1,  // Khronos PBR Neutral
    aces = 2,     // ACES RRT + ODT, Stephen Hill's fit
    agx = 3,      // AgX base contrast (Blender 4's default view), the Filament/three.js fit
};

const std::vector<std::string>& tone_mapper_names();  // "none", "neutral", "aces", "agx"
std::optional<ToneMapper> parse_tone_mapper(const std::string& name);
std::string tone_mapper_name(ToneMapper mapper);

// Whether the curve is a pure function of the pixel (tonemap.glsl), so the direct path can merge
// it into the scene pass (graph/direct_path.hpp); a curve that needs a LUT keeps its own pass.
bool tone_mapper_is_analytic(ToneMapper mapper);

// What one layer (pass graph, scene or command line) says; unset = the layer below decides.
struct DisplaySettings {
    std::optional<float> exposure;  // stops, like Blender's Film ▸ Exposure: linear × 2^exposure
    std::optional<ToneMapper> tonemap;
};

// `over` where it says something, else `under`.
DisplaySettings layered(const DisplaySettings& over, const DisplaySettings& under);

// Exposure values are bounded so 2^exposure stays a finite, non-zero float16-safe factor.
inline constexpr double kMaxExposureStops = 24.0;

}  // namespace eclat
