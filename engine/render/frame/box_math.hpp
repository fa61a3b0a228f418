#pragma once
// The draw list's per-entity arithmetic (model-view product, a box through it, the frustum
// test) four lanes at a time. GLM as built here is scalar, and this is most of the per-entity
// cost at 100k entities. Every function gives the same bits as the GLM expression named beside
// it (same operations in the same order, no fused multiply-add), so culling and the matrices
// drawn do not change; unit.BoxMath.* checks that against GLM.
#include <cmath>

#include <glm/glm.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace eclat::box_math {

#if defined(__SSE2__)
inline __m128 load(const glm::vec4& v) { return _mm_loadu_ps(&v[0]); }
inline __m128 splat(float f) { return _mm_set1_ps(f); }
inline __m128 abs(__m128 v) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), v); }
#endif

// a * b (GLM: column i = ((A0 * b[i][0] + A1 * b[i][1]) + A2 * b[i][2]) + A3 * b[i][3]).
inline glm::mat4 multiply(const glm::mat4& a, const glm::mat4& b) {
#if defined(__SSE2__)
    const __m128 a0 = load(a[0]), a1 = load(a[1]), a2 = load(a[2]), a3 = load(a[3]);
    glm::mat4 out;
    for (int i = 0; i < 4; ++i) {
        __m128 s = _mm_add_ps(_mm_mul_ps(a0, splat(b[i][0])), _mm_mul_ps(a1, splat(b[i][1])));
        s = _mm_add_ps(s, _mm_mul_ps(a2, splat(b[i][2])));
        s = _mm_add_ps(s, _mm_mul_ps(a3, splat(b[i][3])));
        _mm_storeu_ps(&out[i][0], s);
    }
    return out;
#else
    return a * b;
#endif
}

// glm::vec3(m * glm::vec4(p, 1)) (GLM: (m0 * x + m1 * y) + (m2 * z + m3 * 1)).
inline glm::vec3 transform_point(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

// The half extents of a box of half extents `half` through m's 3×3: |m0| hx + |m1| hy + |m2| hz,
// summed in that order (transform_box's loop).
inline glm::vec3 box_extent(const glm::mat4& m, const glm::vec3& half) {
    glm::vec3 e(0.0f);
    for (int col = 0; col < 3; ++col) e += glm::abs(glm::vec3(m[col])) * half[col];
    return e;
}

// Planes a point p is inside of where dot(plane.xyz, p) + plane.w >= 0 (Gribb and Hartmann's
// planes of a projection), tested four at a time.
class FrustumPlanes {
public:
    FrustumPlanes() = default;
    explicit FrustumPlanes(const glm::vec4 (&planes)[6]) {
        for (int i = 0; i < 8; ++i) {
            // Lanes 6 and 7: a plane every box is inside of (d = 1, r = 0).
            const glm::vec4 p = i < 6 ? planes[i] : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            x_[i] = p.x, y_[i] = p.y, z_[i] = p.z, w_[i] = p.w;
        }
    }
    // Wholly outside one plane, conservatively: a box touching a plane within rounding stays in
    // (d = dot(n, c) + w, r = dot(|n|, e); outside where d + r < -1e-5 (|d| + r + |w|)).
    bool outside(const glm::vec3& c, const glm::vec3& e) const {
#if defined(__SSE2__)
        const __m128 cx = splat(c.x), cy = splat(c.y), cz = splat(c.z);
        const __m128 ex = splat(e.x), ey = splat(e.y), ez = splat(e.z);
        for (int g = 0; g < 8; g += 4) {
            const __m128 nx = _mm_loadu_ps(x_ + g), ny = _mm_loadu_ps(y_ + g), nz = _mm_loadu_ps(z_ + g);
            const __m128 w = _mm_loadu_ps(w_ + g);
            __m128 d = _mm_add_ps(_mm_mul_ps(nx, cx), _mm_mul_ps(ny, cy));
            d = _mm_add_ps(_mm_add_ps(d, _mm_mul_ps(nz, cz)), w);
            __m128 r = _mm_add_ps(_mm_mul_ps(abs(nx), ex), _mm_mul_ps(abs(ny), ey));
            r = _mm_add_ps(r, _mm_mul_ps(abs(nz), ez));
            const __m128 bound = _mm_mul_ps(splat(-1e-5f), _mm_add_ps(_mm_add_ps(abs(d), r), abs(w)));
            if (_mm_movemask_ps(_mm_cmplt_ps(_mm_add_ps(d, r), bound)) != 0) return true;
        }
        return false;
#else
        for (int i = 0; i < 6; ++i) {
            const glm::vec3 n(x_[i], y_[i], z_[i]);
            const float d = glm::dot(n, c) + w_[i];
            const float r = glm::dot(glm::abs(n), e);
            if (d + r < -1e-5f * (std::abs(d) + r + std::abs(w_[i]))) return true;
        }
        return false;
#endif
    }

private:
    float x_[8]{}, y_[8]{}, z_[8]{}, w_[8]{};
};

}  // namespace eclat::box_math
