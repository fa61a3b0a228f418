// Filmic's looks as settings (graph/tone_mapping.hpp): the names Blender 3.4 uses and the forms
// also taken, the layering (a layer's tonemap takes its look along), and the refusals of a look
// without filmic, by the command-line layer, a scene and a pass graph, each at its place.
#include <gtest/gtest.h>

#include "graph/pass_graph_parse.hpp"
#include "graph/tone_mapping.hpp"
#include "render/frame/frame_builder.hpp"

namespace eclat {
namespace {

std::string error_of(const auto& run) {
    try {
        run();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ToneMapping, LookNamesAreBlendersAndRoundTrip) {
    ASSERT_EQ(filmic_look_names().size(), 8u);
    EXPECT_EQ(filmic_look_names().front(), "None");
    for (const auto& name : filmic_look_names()) EXPECT_EQ(filmic_look_name(*parse_filmic_look(name)), name);
    // Blender 2.8x's menu names, and the command-line friendly form.
    EXPECT_EQ(parse_filmic_look("Filmic - High Contrast"), FilmicLook::high_contrast);
    EXPECT_EQ(parse_filmic_look("very-low-contrast"), FilmicLook::very_low_contrast);
    EXPECT_EQ(parse_filmic_look("filmic-medium-contrast"), FilmicLook::medium_contrast);
    EXPECT_EQ(parse_filmic_look("none"), FilmicLook::none);
    EXPECT_FALSE(parse_filmic_look("High"));
    EXPECT_FALSE(parse_filmic_look("Punchy"));  // AgX's look (Blender 4), not Filmic's
    EXPECT_FALSE(parse_filmic_look(""));
}

TEST(ToneMapping, ALayersTonemapTakesItsLookAlong) {
    DisplaySettings scene{std::nullopt, ToneMapper::filmic, FilmicLook::high_contrast, SourceLocation("scene.json")};
    // A look alone over it replaces the look and keeps the curve.
    DisplaySettings cli_look{std::nullopt, std::nullopt, FilmicLook::low_contrast, SourceLocation("--look")};
    DisplaySettings d = layered(cli_look, scene);
    EXPECT_EQ(d.tonemap, ToneMapper::filmic);
    EXPECT_EQ(d.look, FilmicLook::low_contrast);
    EXPECT_EQ(d.look_where.file, "--look");
    // Another curve over it drops the scene's look: plain ACES, no error.
    DisplaySettings cli_curve{std::nullopt, ToneMapper::aces};
    d = layered(cli_curve, scene);
    EXPECT_EQ(d.tonemap, ToneMapper::aces);
    EXPECT_FALSE(d.look.has_value());
    EXPECT_EQ(effective_look(d), FilmicLook::none);
    // Exposure alone changes neither.
    d = layered(DisplaySettings{1.0f, std::nullopt}, scene);
    EXPECT_EQ(d.look, FilmicLook::high_contrast);
    EXPECT_EQ(effective_look(d), FilmicLook::high_contrast);
}

TEST(ToneMapping, ALookWithoutFilmicIsRefusedAtItsSource) {
    // --look over a scene that tone-maps with none: the error names --look.
    DisplaySettings cli{std::nullopt, std::nullopt, FilmicLook::high_contrast, SourceLocation("--look")};
    DisplaySettings d = layered(cli, DisplaySettings{});
    std::string why = error_of([&] { effective_look(d); });
    EXPECT_EQ(why.rfind("--look: ", 0), 0u) << why;
    EXPECT_NE(why.find("needs tonemap filmic"), std::string::npos) << why;
    EXPECT_NE(why.find("'none'"), std::string::npos) << why;
    // Look None is no look: fine with any curve.
    cli.look = FilmicLook::none;
    EXPECT_EQ(effective_look(layered(cli, DisplaySettings{std::nullopt, ToneMapper::agx})), FilmicLook::none);
    // build_frame refuses it too (every verb builds its frames there).
    Scene scene;
    FrameSettings settings;
    settings.display = DisplaySettings{std::nullopt, std::nullopt, FilmicLook::very_low_contrast, SourceLocation("--look")};
    why = error_of([&] { build_frame(scene, settings, {8, 8}, std::nullopt); });
    EXPECT_EQ(why.rfind("--look: ", 0), 0u) << why;
}

const std::string kPasses = R"("passes": [{"name": "p", "type": "fullscreen", "program": "x", "color": ["$output"]}],
        "programs": {"x": {"vertex": "a.vert", "fragment": "a.frag"}})";

TEST(PassGraphParse, LookIsATopLevelKeyWithFilmic) {
    PassGraph g = parse_pass_graph(R"({"tonemap": "filmic", "look": "Very High Contrast", )" + kPasses + "}", "test.json");
    EXPECT_EQ(g.display.look, FilmicLook::very_high_contrast);
    EXPECT_EQ(g.display.look_where.file, "test.json");
    EXPECT_EQ(g.display.look_where.pointer, "/look");
    EXPECT_GT(g.display.look_where.line, 0);
    std::string why = error_of(
        [&] { parse_pass_graph(R"({"tonemap": "agx", "look": "High Contrast", )" + kPasses + "}", "test.json"); });
    EXPECT_NE(why.find("test.json:1:"), std::string::npos) << why;
    EXPECT_NE(why.find("/look: "), std::string::npos) << why;
    EXPECT_NE(why.find("not \"agx\""), std::string::npos) << why;
    why = error_of([&] { parse_pass_graph(R"({"tonemap": "filmic", "look": "Punchy", )" + kPasses + "}", "test.json"); });
    EXPECT_NE(why.find("/look: unknown Filmic look 'Punchy'"), std::string::npos) << why;
    EXPECT_NE(why.find("'Very Low Contrast'"), std::string::npos) << why;
}

}  // namespace
}  // namespace eclat
