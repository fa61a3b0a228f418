// render/frame/box_math.hpp: the draw list's four-lane arithmetic gives GLM's bits, and the
// frustum test the scalar test's answer, on random inputs (culling and drawn matrices unchanged).
#include "render/frame/box_math.hpp"

#include "scene/bounds.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

namespace {

template <class T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

glm::mat4 random_matrix(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(-10.0f, 10.0f);
    glm::mat4 m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = unit(rng);
    return m;
}

// The test build_draw_list used before box_math, plane by plane.
bool scalar_outside(const glm::vec4 (&planes)[6], const glm::vec3& c, const glm::vec3& e) {
    for (const glm::vec4& plane : planes) {
        const glm::vec3 n(plane);
        const float d = glm::dot(n, c) + plane.w;
        const float r = glm::dot(glm::abs(n), e);
        if (d + r < -1e-5f * (std::abs(d) + r + std::abs(plane.w))) return true;
    }
    return false;
}

}  // namespace

TEST(BoxMath, MultiplyHasGlmBits) {
    std::mt19937 rng(11);
    for (int i = 0; i < 2000; ++i) {
        const glm::mat4 a = random_matrix(rng), b = random_matrix(rng);
        ASSERT_TRUE(same_bits(eclat::box_math::multiply(a, b), a * b)) << "pair " << i;
    }
}

// transform_box4 against scene/bounds' transform_box (Arvo) plus the growth, and the depth
// against glm::vec3(m * vec4(centre, 1)).z, bit for bit.
TEST(BoxMath, TransformedBoxHasTransformBoxBits) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> unit(-3.0f, 3.0f);
    for (int i = 0; i < 2000; ++i) {
        const glm::mat4 m = random_matrix(rng);
        const glm::vec3 lo(unit(rng), unit(rng), unit(rng));
        const glm::vec3 hi = lo + glm::abs(glm::vec3(unit(rng), unit(rng), unit(rng)));
        const float grow = i % 3 == 0 ? 0.0f : std::abs(unit(rng));
        const eclat::box_math::Box4 b = eclat::box_math::transform_box4(m, 0.5f * (lo + hi), 0.5f * (hi - lo), grow);
        eclat::CentreExtent want = eclat::transform_box(lo, hi, m);
        want.extent += glm::vec3(grow);
        float got_c[4], got_e[4];
        _mm_storeu_ps(got_c, b.centre);
        _mm_storeu_ps(got_e, b.extent);
        ASSERT_TRUE(same_bits(glm::vec3(got_c[0], got_c[1], got_c[2]), want.centre)) << "box " << i;
        ASSERT_TRUE(same_bits(glm::vec3(got_e[0], got_e[1], got_e[2]), want.extent)) << "box " << i;
        const float depth = (m * glm::vec4(0.5f * (lo + hi), 1.0f)).z;
        ASSERT_TRUE(same_bits(b.depth(), depth)) << "box " << i;
    }
}

TEST(BoxMath, FrustumTestAgreesWithScalarTest) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const glm::mat4 p = glm::perspective(glm::radians(50.0f), 16.0f / 9.0f, 0.5f, 100.0f);
    glm::vec4 planes[6];
    auto row = [&](int i) { return glm::vec4(p[0][i], p[1][i], p[2][i], p[3][i]); };
    for (int axis = 0; axis < 3; ++axis) {
        planes[2 * axis] = row(3) + row(axis);
        planes[2 * axis + 1] = row(3) - row(axis);
    }
    const eclat::box_math::FrustumPlanes fast(planes);
    int in = 0, out = 0;
    for (int i = 0; i < 20000; ++i) {
        const glm::vec3 c(60.0f * unit(rng), 40.0f * unit(rng), -60.0f + 80.0f * unit(rng));
        const glm::vec3 e = glm::abs(glm::vec3(unit(rng), unit(rng), unit(rng))) * 5.0f;
        const bool want = scalar_outside(planes, c, e);
        ASSERT_EQ(fast.outside(eclat::box_math::to_box4(c, e)), want) << "box " << i;
        (want ? out : in)++;
    }
    EXPECT_GT(in, 1000);  // both answers were exercised
    EXPECT_GT(out, 1000);
    // A box exactly touching the near plane (z = -0.5) from in front stays in.
    EXPECT_FALSE(fast.outside(eclat::box_math::to_box4({0, 0, -0.25f}, {0.1f, 0.1f, 0.25f})));
    EXPECT_TRUE(fast.outside(eclat::box_math::to_box4({0, 0, 1.0f}, {0.1f, 0.1f, 0.25f})));
}
