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
    filmic = 4,   // Blender 3's Filmic view, look None: OpenColorIO tables (assets/filmic_tables.hpp)
};

const std::vector<std::string>& tone_mapper_names();  // "none", "neutral", "aces", "agx", "filmic"
std::optional<ToneMapper> parse_tone_mapper(const std::string& name);
std::string tone_mapper_name(ToneMapper mapper);

// A pure function of the pixel (no table): these may be merged into another pass's shader.
// Filmic samples its OpenColorIO table on a texture unit of its own, so it keeps the separate
// tone-map pass.
inline bool tone_mapper_is_analytic(ToneMapper mapper) { return mapper != ToneMapper::filmic; }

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
