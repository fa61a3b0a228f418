#include "assets/animation_clip.hpp"

#include <algorithm>
#include <cmath>

namespace eclat {

namespace {

// Spherical linear interpolation of unit quaternions a → b along the shorter arc, as the glTF
// spec's reference implementation: nearly parallel keys fall back to a normalised lerp.
void slerp(const float* a, const float* b, float s, float* out) {
    float d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    float sign = 1.0f;
    if (d < 0.0f) {
        d = -d;
        sign = -1.0f;
    }
    float wa, wb;
    if (d > 0.9995f) {
        wa = 1.0f - s;
        wb = s;
    } else {
        const float theta = std::acos(d);
        const float inv_sin = 1.0f / std::sin(theta);
        wa = std::sin((1.0f - s) * theta) * inv_sin;
        wb = std::sin(s * theta) * inv_sin;
    }
    for (int c = 0; c < 4; ++c) out[c] = wa * a[c] + sign * wb * b[c];
}

void normalise(float* q) {
    const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (len > 0.0f)
        for (int c = 0; c < 4; ++c) q[c] /= len;
}

}  // namespace

void sample(const AnimationSampler& s, float t, bool rotation, float* out) {
    const std::size_t keys = s.input.size();
    const std::size_t w = static_cast<std::size_t>(s.width);
    const bool cubic = s.interpolation == Interpolation::cubic_spline;
    const std::size_t stride = cubic ? 3 * w : w;
    const std::size_t value_offset = cubic ? w : 0;  // CUBICSPLINE: skip the in-tangent
    auto value = [&](std::size_t k) { return s.output.data() + k * stride + value_offset; };
    if (keys == 0 || w == 0) return;
    // Outside the keys the first or last value holds.
    if (keys == 1 || !(t > s.input.front())) {
        std::copy_n(value(0), w, out);
        if (rotation) normalise(out);
        return;
    }
    if (t >= s.input.back()) {
        std::copy_n(value(keys - 1), w, out);
        if (rotation) normalise(out);
        return;
    }
    // Key k with input[k] <= t < input[k + 1].
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(s.input.begin(), s.input.end(), t) - s.input.begin()) - 1;
    const float t0 = s.input[k], t1 = s.input[k + 1];
    const float td = t1 - t0;
    const float u = (t - t0) / td;
    switch (s.interpolation) {
        case Interpolation::step: std::copy_n(value(k), w, out); break;
        case Interpolation::linear:
            if (rotation) {
                slerp(value(k), value(k + 1), u, out);
            } else {
                for (std::size_t c = 0; c < w; ++c) out[c] = value(k)[c] + u * (value(k + 1)[c] - value(k)[c]);
            }
            break;
        case Interpolation::cubic_spline: {
            // p(u) = (2u³ − 3u² + 1) v_k + td (u³ − 2u² + u) b_k + (−2u³ + 3u²) v_k+1 + td (u³ − u²) a_k+1,
            // b_k the out-tangent of key k, a_k+1 the in-tangent of key k + 1.
            const float u2 = u * u, u3 = u2 * u;
            const float h00 = 2 * u3 - 3 * u2 + 1, h10 = td * (u3 - 2 * u2 + u), h01 = -2 * u3 + 3 * u2, h11 = td * (u3 - u2);
            const float* v0 = value(k);
            const float* b0 = v0 + w;
            const float* v1 = value(k + 1);
            const float* a1 = v1 - w;
            for (std::size_t c = 0; c < w; ++c) out[c] = h00 * v0[c] + h10 * b0[c] + h01 * v1[c] + h11 * a1[c];
            break;
        }
    }
    if (rotation) normalise(out);
}

float clip_time(float time, float duration, bool loop) {
    if (!(duration > 0.0f) || !std::isfinite(time)) return 0.0f;
    if (!loop) return std::clamp(time, 0.0f, duration);
    float t = std::fmod(time, duration);
    if (t < 0.0f) t += duration;
    return t;
}

}  // namespace eclat
