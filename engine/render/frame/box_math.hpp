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

// A box in view space as centre and half extents, lane 3 unused.
struct Box4 {
#if defined(__SSE2__)
    __m128 centre, extent;
#else
    glm::vec3 centre, extent;
#endif
    float depth() const {  // the centre's z
#if defined(__SSE2__)
        return _mm_cvtss_f32(_mm_shuffle_ps(centre, centre, _MM_SHUFFLE(2, 2, 2, 2)));
#else
        return centre.z;
#endif
    }
};

// The box `centre` ± `half` through the affine m, grown by `grow` on every axis: the centre as
// glm::vec3(m * glm::vec4(centre, 1)) ((m0 x + m1 y) + (m2 z + m3 1)), the extents as
// transform_box's loop (((0 + |m0| hx) + |m1| hy) + |m2| hz) + grow.
inline Box4 transform_box4(const glm::mat4& m, const glm::vec3& centre, const glm::vec3& half, float grow) {
#if defined(__SSE2__)
    const __m128 m0 = load(m[0]), m1 = load(m[1]), m2 = load(m[2]), m3 = load(m[3]);
    Box4 b;
    b.centre = _mm_add_ps(_mm_add_ps(_mm_mul_ps(m0, splat(centre.x)), _mm_mul_ps(m1, splat(centre.y))),
                          _mm_add_ps(_mm_mul_ps(m2, splat(centre.z)), _mm_mul_ps(m3, splat(1.0f))));
    __m128 e = _mm_add_ps(_mm_setzero_ps(), _mm_mul_ps(abs(m0), splat(half.x)));
    e = _mm_add_ps(e, _mm_mul_ps(abs(m1), splat(half.y)));
    e = _mm_add_ps(e, _mm_mul_ps(abs(m2), splat(half.z)));
    b.extent = _mm_add_ps(e, splat(grow));
    return b;
#else
    Box4 b{glm::vec3(m * glm::vec4(centre, 1.0f)), glm::vec3(0.0f)};
    for (int col = 0; col < 3; ++col) b.extent += glm::abs(glm::vec3(m[col])) * half[col];
    b.extent += glm::vec3(grow);
    return b;
#endif
}

inline Box4 to_box4(const glm::vec3& centre, const glm::vec3& extent) {
#if defined(__SSE2__)
    return {_mm_setr_ps(centre.x, centre.y, centre.z, 0.0f), _mm_setr_ps(extent.x, extent.y, extent.z, 0.0f)};
#else
    return {centre, extent};
#endif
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
    bool outside(const Box4& box) const {
#if defined(__SSE2__)
        const __m128 c = box.centre, e = box.extent;
        const __m128 cx = _mm_shuffle_ps(c, c, _MM_SHUFFLE(0, 0, 0, 0)), cy = _mm_shuffle_ps(c, c, _MM_SHUFFLE(1, 1, 1, 1)),
                     cz = _mm_shuffle_ps(c, c, _MM_SHUFFLE(2, 2, 2, 2));
        const __m128 ex = _mm_shuffle_ps(e, e, _MM_SHUFFLE(0, 0, 0, 0)), ey = _mm_shuffle_ps(e, e, _MM_SHUFFLE(1, 1, 1, 1)),
                     ez = _mm_shuffle_ps(e, e, _MM_SHUFFLE(2, 2, 2, 2));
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
            const float d = glm::dot(n, box.centre) + w_[i];
            const float r = glm::dot(glm::abs(n), box.extent);
            if (d + r < -1e-5f * (std::abs(d) + r + std::abs(w_[i]))) return true;
        }
        return false;
#endif
    }

private:
    float x_[8]{}, y_[8]{}, z_[8]{}, w_[8]{};
};

}  // namespace eclat::box_math
