// A physical camera's exposure in stops (graph/camera_exposure.hpp): EV100 = log2(N²/t) −
// log2(ISO/100), stops = log2(683/1.2) − EV100, against values worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "graph/camera_exposure.hpp"

namespace eclat {
namespace {

TEST(CameraExposure, Ev100IsTheStandardFormula) {
    EXPECT_DOUBLE_EQ(ev100({1.0, 1.0, 100.0}), 0.0);                 // f/1, 1 s, ISO 100
    EXPECT_NEAR(ev100({8.0, 1.0 / 125.0, 100.0}), std::log2(8000.0), 1e-12);  // 12.97
    EXPECT_NEAR(ev100({16.0, 1.0 / 100.0, 100.0}), std::log2(25600.0), 1e-12);  // sunny 16: 14.64
    EXPECT_NEAR(ev100({8.0, 1.0 / 125.0, 200.0}), std::log2(8000.0) - 1.0, 1e-12);  // twice the ISO: a stop less
    EXPECT_NEAR(ev100({8.0 * std::sqrt(2.0), 1.0 / 125.0, 100.0}), std::log2(8000.0) + 1.0, 1e-12);  // a stop down
    EXPECT_NEAR(ev100({8.0, 2.0 / 125.0, 100.0}), std::log2(8000.0) - 1.0, 1e-12);  // twice the time
}

TEST(CameraExposure, StopsAreRelativeToBlendersFilmExposureZero) {
    // 683 cd/m² per unit radiance, saturation at 1.2 · 2^EV100 cd/m²: EV100 log2(683/1.2) = 9.1527 is 0 stops.
    EXPECT_NEAR(kEv100AtFilmExposureZero, 9.15274, 1e-4);
    EXPECT_NEAR(camera_exposure_stops({1.0, 1.0, 100.0}), 9.15274, 1e-4);
    EXPECT_NEAR(camera_exposure_stops({8.0, 1.0 / 125.0, 100.0}), 9.15274 - 12.96578, 1e-4);  // −3.81
    // The image scale 2^stops is 683 / (1.2 · 2^EV100).
    CameraExposure c{5.6, 1.0 / 60.0, 400.0};
    EXPECT_NEAR(std::exp2(camera_exposure_stops(c)), 683.0 / (1.2 * std::exp2(ev100(c))), 1e-9);
}

TEST(CameraExposure, ParsesTheCliForm) {
    std::string why;
    auto a = parse_camera_exposure("f/8,1/125,100", &why);
    ASSERT_TRUE(a) << why;
    EXPECT_DOUBLE_EQ(a->f_number, 8.0);
    EXPECT_DOUBLE_EQ(a->shutter, 1.0 / 125.0);
    EXPECT_DOUBLE_EQ(a->iso, 100.0);
    auto b = parse_camera_exposure("2.8,0.5,1600", &why);
    ASSERT_TRUE(b) << why;
    EXPECT_DOUBLE_EQ(b->f_number, 2.8);
    EXPECT_DOUBLE_EQ(b->shutter, 0.5);
    for (const char* bad : {"f/8,1/125", "f/8,1/125,100,1", "f/0,1/125,100", "f/8,1/0,100", "f/8,-1,100", "f/8,x,100",
                            "f/8,1/125,1/2", "f/8,1/125,", "f/1,100000,1e9"}) {
        why.clear();
        EXPECT_FALSE(parse_camera_exposure(bad, &why)) << bad;
        EXPECT_FALSE(why.empty()) << bad;
    }
}

}  // namespace
}  // namespace eclat
