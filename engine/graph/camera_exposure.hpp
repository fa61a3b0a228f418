#pragma once
// A physical camera's exposure (f-number, shutter time, ISO) as the display's exposure in stops,
// the unit of Blender's Film ▸ Exposure: stops = kEv100AtFilmExposureZero − EV100, with
// EV100 = log2(N²/t) − log2(ISO/100).
//
// The constant: Éclat's (and Blender's) linear pixel value 1 is a radiance of 1 W/(m²·sr), i.e.
// 683 cd/m² at 683 lm/W (the factor docs/gltf.md's light units use), and a camera at EV100 just
// saturates (ISO 12232's saturation-based sensitivity, K = 12.5, q = 0.65) at 1.2 · 2^EV100 cd/m²
// (78 / (ISO · q) · N²/t at ISO 100). So the camera scales the image by 683 / (1.2 · 2^EV100), and
// Film exposure 0 is EV100 = log2(683 / 1.2) ≈ 9.15 (f/4, 1/35 s, ISO 100).
#include <cmath>
#include <optional>
#include <string>

#include "core/json.hpp"

namespace eclat {

struct CameraExposure {
    double f_number = 0.0;  // N, the aperture
    double shutter = 0.0;   // t, seconds
    double iso = 0.0;
};

inline const double kEv100AtFilmExposureZero = std::log2(683.0 / 1.2);

double ev100(const CameraExposure& camera);
// kEv100AtFilmExposureZero − ev100(camera).
double camera_exposure_stops(const CameraExposure& camera);

// "f/8,1/125,100" (also "8,0.008,100"): aperture, shutter (a fraction or seconds), ISO. Nullopt
// with `why` set when a part is missing, not a positive finite number, or the result is beyond
// ±kMaxExposureStops.
std::optional<CameraExposure> parse_camera_exposure(const std::string& text, std::string* why);

// A scene's or pass graph's top-level "exposure_camera": {"aperture": N, "shutter": t, "iso": S}
// (all three), as stops. Refused, with its pointer, beside "exposure" or beyond ±kMaxExposureStops.
float read_exposure_camera(JsonObject& root);

}  // namespace eclat
