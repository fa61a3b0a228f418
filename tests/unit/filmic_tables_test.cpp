// Filmic's tables (assets/filmic_tables.hpp, baked through OpenColorIO from Blender's config)
// and the CPU mirror that uses them (tone_curves.cpp, the same steps as include/tonemap.glsl)
// against OpenColorIO's own processor for the whole view, on inputs between the cube's nodes
// and across its 25-stop range. Skipped without Debian's blender-data (or $OCIO).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "assets/filmic_tables.hpp"
#include "core/error.hpp"
#include "render/frame/tone_curves.hpp"

namespace eclat {
namespace {

bool have_config() {
    try {
        find_filmic_config();
        return true;
    } catch (const Error&) {
        return false;
    }
}

TEST(FilmicTables, AreBlenderThreesFilmicLog) {
    if (!have_config()) GTEST_SKIP() << "no Blender OCIO config (blender-data)";
    const FilmicTables& t = filmic_tables();
    // Blender 3.4's "Filmic Log": lg2 allocation over [-12.473931188, 12.526068812], 65³ cube,
    // 4096-entry base-contrast curve.
    EXPECT_NEAR(t.log2_min, -12.473931188f, 1e-5f);
    EXPECT_NEAR(t.log2_max, 12.526068812f, 1e-5f);
    EXPECT_EQ(t.cube_size, 65);
    EXPECT_EQ(t.curve.size(), 4096u);
}

TEST(FilmicTables, CpuMirrorEqualsOpenColorIO) {
    if (!have_config()) GTEST_SKIP() << "no Blender OCIO config (blender-data)";
    const FilmicTables& tables = filmic_tables();
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> stops(-14.0f, 14.0f), unit(0.0f, 1.0f);
    std::vector<glm::vec3> inputs = {glm::vec3(0.18f), glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(100.0f)};
    for (int i = 0; i < 20000; ++i) {
        float scale = std::exp2(stops(rng));
        glm::vec3 c = i % 4 == 0 ? glm::vec3(scale) : scale * glm::vec3(unit(rng), unit(rng), unit(rng));
        inputs.push_back(c);
    }
    std::vector<float> reference;
    for (glm::vec3 c : inputs) reference.insert(reference.end(), {c.r, c.g, c.b});
    apply_filmic_reference(reference);
    // Blender's middle grey: 0.18 maps to display ~0.5 in Filmic (base contrast).
    EXPECT_NEAR(reference[0], 0.5f, 0.01f);
    float max_difference = 0.0f;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        glm::vec3 ours = linear_to_srgb(tone_map_filmic(tables, inputs[i]));
        for (int k = 0; k < 3; ++k) {
            float expected = std::clamp(reference[i * 3 + k], 0.0f, 1.0f);
            max_difference = std::max(max_difference, std::abs(ours[k] - expected));
            ASSERT_NEAR(ours[k], expected, 1e-3f)
                << "input " << inputs[i].r << ", " << inputs[i].g << ", " << inputs[i].b << " channel " << k;
        }
    }
    std::printf("filmic CPU mirror vs OCIO: %zu inputs, max difference %.6f (display units)\n", inputs.size(), max_difference);
}

// Every look of Blender 3.4's config through the CPU mirror (the look's table between two passes
// through the cube) against OCIO's processor built as Blender builds it (a LookTransform before
// the view); a mirror that skipped the second cube or the look would be off by far more.
TEST(FilmicTables, CpuMirrorEqualsOpenColorIOForEveryLook) {
    if (!have_config()) GTEST_SKIP() << "no Blender OCIO config (blender-data)";
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> stops(-14.0f, 14.0f), unit(0.0f, 1.0f);
    std::vector<glm::vec3> inputs = {glm::vec3(0.18f), glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(100.0f)};
    for (int i = 0; i < 5000; ++i) {
        float scale = std::exp2(stops(rng));
        inputs.push_back(i % 4 == 0 ? glm::vec3(scale) : scale * glm::vec3(unit(rng), unit(rng), unit(rng)));
    }
    std::vector<float> base;
    for (glm::vec3 c : inputs) base.insert(base.end(), {c.r, c.g, c.b});
    std::vector<float> none = base;
    apply_filmic_reference(none);
    for (std::size_t l = 1; l < filmic_look_names().size(); ++l) {
        const std::string& look = filmic_look_names()[l];
        const FilmicTables& tables = filmic_tables(look);
        ASSERT_EQ(tables.look.size(), 4096u) << look;
        std::vector<float> reference = base;
        apply_filmic_reference(reference, look);
        float max_difference = 0.0f, max_from_none = 0.0f;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            glm::vec3 ours = linear_to_srgb(tone_map_filmic(tables, inputs[i]));
            for (int k = 0; k < 3; ++k) {
                float expected = std::clamp(reference[i * 3 + k], 0.0f, 1.0f);
                max_difference = std::max(max_difference, std::abs(ours[k] - expected));
                max_from_none = std::max(max_from_none, std::abs(expected - std::clamp(none[i * 3 + k], 0.0f, 1.0f)));
                ASSERT_NEAR(ours[k], expected, 1e-3f)
                    << look << ": input " << inputs[i].r << ", " << inputs[i].g << ", " << inputs[i].b << " channel " << k;
            }
        }
        // Each look changes the image (even "Medium Contrast": the second cube desaturates).
        EXPECT_GT(max_from_none, 0.005f) << look;
        std::printf("filmic look '%s' CPU mirror vs OCIO: max difference %.6f; vs look None up to %.3f\n", look.c_str(),
                    max_difference, max_from_none);
    }
    // Look None is no look: the same tables as before looks existed.
    EXPECT_TRUE(filmic_tables("None").look.empty());
    EXPECT_EQ(&filmic_tables("None"), &filmic_tables());
}

TEST(FilmicTables, ToneMapperIsNotAnalytic) {
    EXPECT_FALSE(tone_mapper_is_analytic(ToneMapper::filmic));
    for (ToneMapper m : {ToneMapper::none, ToneMapper::neutral, ToneMapper::aces, ToneMapper::agx})
        EXPECT_TRUE(tone_mapper_is_analytic(m));
}

}  // namespace
}  // namespace eclat
