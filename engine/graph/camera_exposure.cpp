#include "graph/camera_exposure.hpp"

#include <charconv>
#include <vector>

#include "graph/tone_mapping.hpp"

namespace eclat {

double ev100(const CameraExposure& c) { return std::log2(c.f_number * c.f_number / c.shutter) - std::log2(c.iso / 100.0); }

double camera_exposure_stops(const CameraExposure& c) { return kEv100AtFilmExposureZero - ev100(c); }

namespace {
// A positive finite number, or "a/b" of two of them.
std::optional<double> positive(std::string text) {
    auto number = [](const std::string& s) -> std::optional<double> {
        double v = 0.0;
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v) || v <= 0.0) return std::nullopt;
        return v;
    };
    std::size_t slash = text.find('/');
    if (slash == std::string::npos) return number(text);
    auto a = number(text.substr(0, slash)), b = number(text.substr(slash + 1));
    if (!a || !b) return std::nullopt;
    return *a / *b;
}
}  // namespace

std::optional<CameraExposure> parse_camera_exposure(const std::string& text, std::string* why) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        std::size_t comma = text.find(',', start);
        parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (parts.size() != 3) {
        *why = "want APERTURE,SHUTTER,ISO (e.g. f/8,1/125,100), got '" + text + "'";
        return std::nullopt;
    }
    std::string aperture = parts[0];
    if (aperture.size() > 2 && (aperture[0] == 'f' || aperture[0] == 'F') && aperture[1] == '/') aperture = aperture.substr(2);
    const char* names[3] = {"aperture (f-number)", "shutter (seconds)", "ISO"};
    std::optional<double> values[3] = {aperture.find('/') == std::string::npos ? positive(aperture) : std::nullopt,
                                       positive(parts[1]),
                                       parts[2].find('/') == std::string::npos ? positive(parts[2]) : std::nullopt};
    for (int i = 0; i < 3; ++i)
        if (!values[i]) {
            *why = std::string(names[i]) + " '" + parts[static_cast<std::size_t>(i)] + "' is not a positive number";
            return std::nullopt;
        }
    CameraExposure camera{*values[0], *values[1], *values[2]};
    const double stops = camera_exposure_stops(camera);
    if (!(std::abs(stops) <= kMaxExposureStops)) {
        *why = "aperture " + parts[0] + ", shutter " + parts[1] + ", ISO " + parts[2] + " is " + std::to_string(stops) +
               " stops, beyond ±" + std::to_string(static_cast<int>(kMaxExposureStops));
        return std::nullopt;
    }
    return camera;
}

float read_exposure_camera(JsonObject& root) {
    if (root.has("exposure")) root.fail("exposure_camera", "set \"exposure\" or \"exposure_camera\", not both");
    JsonObject object = root.object("exposure_camera");
    CameraExposure camera{object.number("aperture", 1e-6, 1e6), object.number("shutter", 1e-12, 1e6),
                          object.number("iso", 1e-6, 1e9)};
    object.finish();
    const double stops = camera_exposure_stops(camera);
    if (!(std::abs(stops) <= kMaxExposureStops))
        root.fail("exposure_camera", "is " + std::to_string(stops) + " stops of exposure, beyond ±" +
                                         std::to_string(static_cast<int>(kMaxExposureStops)));
    return static_cast<float>(stops);
}

}  // namespace eclat
