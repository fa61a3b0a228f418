// What the glTF loader does with each image while it decodes, from the JSON's materials and
// samplers: the mip chain only for a colour space some sampler reads mipmaps in (a minFilter of
// NEAREST or LINEAR reads level 0 alone), and, with an ImageHandoff, each image sampled in one
// colour space offered as soon as it is decoded (assets/image_handoff.hpp), failures included.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <string>

#include <unistd.h>

#include "assets/gltf_asset.hpp"
#include "assets/image_handoff.hpp"
#include "core/error.hpp"

namespace eclat {
namespace {

namespace fs = std::filesystem;

// Image i is 8 << i pixels wide, so an offer says which image it is by its width.
const char* kMaterials = R"("samplers": [{"minFilter": 9729}, {"minFilter": 9987}, {"minFilter": 9728}],
  "textures": [{"source": 0, "sampler": 0}, {"source": 1, "sampler": 1}, {"source": 2},
               {"source": 2, "sampler": 2}, {"source": 3, "sampler": 0}, {"source": 3, "sampler": 1}],
  "materials": [
    {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "normalTexture": {"index": 1}},
    {"pbrMetallicRoughness": {"baseColorTexture": {"index": 2}}, "emissiveTexture": {"index": 3}},
    {"pbrMetallicRoughness": {"baseColorTexture": {"index": 4}}, "occlusionTexture": {"index": 5}}])";

class GltfImageUse : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("eclat-image-use-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        for (int i = 0; i < 4; ++i) {
            const int w = 8 << i;
            std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w * w * 4));
            for (std::size_t k = 0; k < rgba.size(); ++k) rgba[k] = static_cast<std::uint8_t>(k * 37 + i);
            save_image_rgba8(dir_ / ("image" + std::to_string(i) + ".png"), w, w, rgba);
        }
    }
    void TearDown() override { fs::remove_all(dir_); }

    // A glTF of `images` (uris) and kMaterials.
    fs::path write_gltf(const std::vector<std::string>& images) {
        std::string json = R"({"asset": {"version": "2.0"}, "images": [)";
        for (std::size_t i = 0; i < images.size(); ++i) json += (i ? ", " : "") + std::string(R"({"uri": ")") + images[i] + "\"}";
        json += "],\n  " + std::string(kMaterials) + "}";
        const fs::path file = dir_ / "model.gltf";
        std::ofstream(file) << json;
        return file;
    }

    GltfLoadOptions upload_options() const {
        GltfLoadOptions options;
        options.build_mip_chains = true;
        return options;
    }

    fs::path dir_;
};

TEST_F(GltfImageUse, ChainsOnlyForTheColourSpaceASamplerReadsMipmapsIn) {
    const GltfAsset asset = load_gltf(write_gltf({"image0.png", "image1.png", "image2.png", "image3.png"}), upload_options());
    ASSERT_EQ(asset.images.size(), 4u);
    // 0: base colour through LINEAR only: no chain. 1: normal through LINEAR_MIPMAP_LINEAR.
    EXPECT_TRUE(asset.images[0].mips.empty());
    EXPECT_FALSE(asset.images[1].mips.empty());
    EXPECT_FALSE(asset.images[1].mips_srgb);
    // 2: base colour with no sampler (mipmaps) and emissive through NEAREST: the sRGB chain.
    EXPECT_FALSE(asset.images[2].mips.empty());
    EXPECT_TRUE(asset.images[2].mips_srgb);
    // 3: base colour through LINEAR (sRGB, level 0) and occlusion with mipmaps: the linear chain.
    EXPECT_FALSE(asset.images[3].mips.empty());
    EXPECT_FALSE(asset.images[3].mips_srgb);
    // What a material map reads agrees (gltf_materials.cpp reads the same minFilter).
    EXPECT_FALSE(asset.materials[0].maps[static_cast<int>(MapKind::base_color)].mipmaps);
    EXPECT_TRUE(asset.materials[0].maps[static_cast<int>(MapKind::normal)].mipmaps);
    // Without build_mip_chains nothing changes.
    for (const ImageData& image : load_gltf(dir_ / "model.gltf").images) EXPECT_TRUE(image.mips.empty());
}

// The load on another thread, offers served on this one; returns (width → offer) and the asset.
struct Served {
    std::map<int, ImageHandoff::Offer> offers;  // the pointer in each is dead once served
    std::future<GltfAsset> load;
};

Served serve_load(const fs::path& file, GltfLoadOptions options, ImageHandoff& handoff) {
    options.handoff = &handoff;
    handoff.accept();  // before the load starts, so no offer comes too early
    Served served;
    served.load = std::async(std::launch::async, [file, options, &handoff] {
        struct Finish {
            ImageHandoff& h;
            ~Finish() { h.finish(); }
        } finish{handoff};
        return load_gltf(file, options);
    });
    handoff.serve([&](const ImageHandoff::Offer& offer) {
        EXPECT_TRUE(served.offers.emplace(offer.image->width, offer).second) << "offered twice";
        EXPECT_EQ(offer.mipmaps, !offer.image->mips.empty()) << "an offer with mipmaps carries its chain";
        return true;
    });
    return served;
}

TEST_F(GltfImageUse, EachImageSampledInOneColourSpaceIsOfferedOnceDecoded) {
    ImageHandoff handoff;
    Served served = serve_load(write_gltf({"image0.png", "image1.png", "image2.png", "image3.png"}), upload_options(), handoff);
    const GltfAsset asset = served.load.get();
    ASSERT_EQ(served.offers.size(), 3u) << "image 3, sampled in both spaces, is the uploads' to build";
    EXPECT_TRUE(served.offers.at(8).srgb);
    EXPECT_FALSE(served.offers.at(8).mipmaps);
    EXPECT_FALSE(served.offers.at(16).srgb);
    EXPECT_TRUE(served.offers.at(16).mipmaps);
    EXPECT_TRUE(served.offers.at(32).srgb);
    EXPECT_TRUE(served.offers.at(32).mipmaps);
    EXPECT_EQ(served.offers.count(64), 0u);
    // The id each offer got stays with the image in the asset: what the upload matches.
    EXPECT_EQ(asset.images[0].upload_id, served.offers.at(8).id);
    EXPECT_EQ(asset.images[1].upload_id, served.offers.at(16).id);
    EXPECT_EQ(asset.images[2].upload_id, served.offers.at(32).id);
    EXPECT_EQ(asset.images[3].upload_id, 0u);
}

TEST_F(GltfImageUse, AHandoffThatFreesWhatItTookLeavesSizesWithoutPixels) {
    ImageHandoff handoff(/*free_taken=*/true);
    Served served = serve_load(write_gltf({"image0.png", "image1.png", "image2.png", "image3.png"}), upload_options(), handoff);
    const GltfAsset asset = served.load.get();
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(asset.images[static_cast<std::size_t>(i)].pixels.empty()) << "image " << i << " was taken";
        EXPECT_TRUE(asset.images[static_cast<std::size_t>(i)].mips.empty()) << "image " << i << " was taken";
        EXPECT_EQ(asset.images[static_cast<std::size_t>(i)].width, 8 << i);
    }
    EXPECT_FALSE(asset.images[3].pixels.empty()) << "image 3 was not offered: it keeps its pixels";
}

TEST_F(GltfImageUse, AFailedImageStillEndsTheServingAndNamesItsPointer) {
    ImageHandoff handoff;
    Served served = serve_load(write_gltf({"image0.png", "image1.png", "no-such-image.png", "image3.png"}), upload_options(),
                               handoff);
    try {
        (void)served.load.get();
        FAIL() << "loaded with a missing image";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/images/2"), std::string::npos) << e.what();
    }
}

TEST_F(GltfImageUse, AClosedHandoffHoldsNoLoadUp) {
    ImageHandoff handoff;
    handoff.close();  // the consumer failed before the load began
    GltfLoadOptions options = upload_options();
    options.handoff = &handoff;
    const GltfAsset asset = load_gltf(write_gltf({"image0.png", "image1.png", "image2.png", "image3.png"}), options);
    for (const ImageData& image : asset.images) EXPECT_EQ(image.upload_id, 0u);
}

}  // namespace
}  // namespace eclat
