// Issue 10 item 7 for external image files (docs/gltf.md, "Agreement with Khronos'
// glTF-Validator"): bytes of no image format are the validator's IMAGE_UNRECOGNIZED_FORMAT
// warning whatever the file's name, and the texture is drawn as absent; a missing file, a uri
// that escapes the allowed roots and a PNG signature with garbage after it stay errors. Also
// item 6's KHR_materials_emissive_strength and an unknown extension warned about by name, on the
// corpus files that carry them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "assets/gltf_asset.hpp"
#include "core/error.hpp"

namespace eclat {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = fs::path(ECLAT_SOURCE_DIR) / "tests/data/gltf-corpus";

std::string refusal(const fs::path& file) {
    try {
        load_gltf(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "(loaded)";
}

TEST(GltfExternalImages, UnknownBytesAreAWarningNamingTheFileAndTheTextureIsAbsent) {
    for (const char* name : {"ok-image-external-unknown-format.gltf", "ok-image-external-png-name-unknown-bytes.gltf"}) {
        SCOPED_TRACE(name);
        GltfAsset asset;
        ASSERT_NO_THROW(asset = load_gltf(kCorpus / name));
        std::string warning;
        for (const std::string& w : asset.warnings)
            if (w.rfind("/images/0: unrecognised image format", 0) == 0) warning = w;
        ASSERT_FALSE(warning.empty()) << "no /images/0 warning";
        const std::string file = name == std::string("ok-image-external-unknown-format.gltf")
                                     ? "image-external-unknown-format.xyz"
                                     : "image-external-png-name-unknown-bytes.png";
        EXPECT_NE(warning.find(file), std::string::npos) << warning;
        ASSERT_FALSE(asset.materials.empty());
        for (const TextureSlot& slot : asset.materials[0].maps) EXPECT_EQ(slot.image, -1) << "a map still samples image 0";
    }
}

TEST(GltfExternalImages, MissingFilesAndBrokenPngsStayErrors) {
    std::string why = refusal(kCorpus / "bad-image-external-missing.gltf");
    EXPECT_NE(why.find("/images/0"), std::string::npos) << why;
    EXPECT_NE(why.find("bad-image-external-missing.png"), std::string::npos) << why;
    EXPECT_NE(why.find("not found"), std::string::npos) << why;
    why = refusal(kCorpus / "bad-image-external-png-garbage.gltf");
    EXPECT_NE(why.find("/images/0"), std::string::npos) << why;
    EXPECT_EQ(why.find("unrecognised"), std::string::npos) << why;
}

// Confinement comes before the format rule: an unknown-format file outside the allowed roots is
// refused (issue 16), not read and warned about.
TEST(GltfExternalImages, AFileOutsideTheAllowedRootsIsRefused) {
    const fs::path dir = fs::temp_directory_path() / ("eclat-external-image-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "model");
    std::ofstream(dir / "outside.xyz", std::ios::binary) << "ECLAT-UNKNOWN-IMAGE-FORMAT";
    std::ifstream in(kCorpus / "ok-image-external-unknown-format.gltf");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string uri = "\"image-external-unknown-format.xyz\"";
    ASSERT_NE(text.find(uri), std::string::npos);
    text.replace(text.find(uri), uri.size(), "\"../outside.xyz\"");
    std::ofstream(dir / "model/escape.gltf") << text;
    const std::string why = refusal(dir / "model/escape.gltf");
    EXPECT_NE(why.find("/images/0/uri"), std::string::npos) << why;
    EXPECT_NE(why.find("outside the allowed roots"), std::string::npos) << why;
    fs::remove_all(dir);
}

TEST(GltfMaterialExtensions, EmissiveStrengthMultipliesTheFactor) {
    GltfAsset asset = load_gltf(kCorpus / "ok-emissive-strength.gltf");
    ASSERT_FALSE(asset.materials.empty());
    // emissiveFactor (1, 0.5, 0) × emissiveStrength 4.
    EXPECT_FLOAT_EQ(asset.materials[0].emissive.r, 4.0f);
    EXPECT_FLOAT_EQ(asset.materials[0].emissive.g, 2.0f);
    EXPECT_FLOAT_EQ(asset.materials[0].emissive.b, 0.0f);
}

TEST(GltfMaterialExtensions, AnUnknownExtensionIsWarnedAboutByName) {
    GltfAsset asset = load_gltf(kCorpus / "ok-unknown-extension-optional.gltf");
    bool named = false;
    for (const std::string& w : asset.warnings) named = named || w.find("EXT_eclat_unknown_thing") != std::string::npos;
    EXPECT_TRUE(named);
}

}  // namespace
}  // namespace eclat
