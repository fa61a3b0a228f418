// How material textures reach the GPU, checked by the pixels they draw: a map whose sampler
// reads no mipmaps gets level 0 alone and draws what the full chain draws, a map that reads them
// later gets the chain then, and textures uploaded while the scene loaded (ImageHandoff →
// OffscreenRenderer::upload_while_loading) draw exactly what an upload after the load draws.
#include "render_fixture.hpp"

#include "render/gpu_texture.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::test {
namespace {

// A one-texel checker, minified 4× at 64×64: a sampler that reads mipmaps draws it grey, one
// that reads level 0 alone aliases, so the two differ wherever the plane is.
ImageData checker(int size) {
    ImageData image;
    image.width = image.height = size;
    image.source_channels = 4;
    image.pixels.resize(static_cast<std::size_t>(size) * size * 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 4; ++c)
                image.pixels[(static_cast<std::size_t>(y) * size + x) * 4 + c] = c == 3 ? 255
                                                                                        : static_cast<std::uint8_t>(
                                                                                              ((x ^ y) & 1) ? 230 : 20 + 40 * c);
    return image;
}

// A plane filling the view with the checker as its base colour, read with or without mipmaps.
// With `shadow_user`, a second entity (same mesh, behind the camera, so never drawn) samples the
// same image with mipmaps: the texture must then carry the chain.
Scene checker_plane(bool mipmaps, bool shadow_user) {
    Scene scene = empty_scene();
    scene.camera.position = {0, 0, 4.8f};  // the 4-unit plane just fills the 45° view
    scene.ambient = {glm::vec3(1), 1.0f};
    scene.images.push_back(checker(256));
    scene.image_files.push_back("(checker)");
    Material m;
    m.phong = {1.0f, 0.0f, 0.0f, 2.0f};  // ambient only: the texel is the pixel
    m.maps[static_cast<int>(MapKind::base_color)].image = 0;
    m.maps[static_cast<int>(MapKind::base_color)].mipmaps = mipmaps;
    add_mesh(scene, make_plane(4.0f, 4.0f), m);
    if (shadow_user) {
        Material other = m;
        other.maps[static_cast<int>(MapKind::base_color)].mipmaps = true;
        scene.materials.push_back(other);
        Entity e = scene.world.create();
        scene.world.emplace<Transform>(e).translation = {0, 0, 10};  // behind the camera
        scene.world.emplace<WorldTransform>(e);
        scene.world.emplace<MeshRenderer>(e, MeshRenderer{0, 1});
    }
    update_world_transforms(scene.world);
    return scene;
}

RenderedImage draw(const Scene& scene, std::uint64_t scene_id = 0) {
    OffscreenRequest request;
    request.size = {64, 64};
    request.scene_id = scene_id;
    return shared_renderer().render(scene, request);
}

TEST(TextureUpload, AMapReadingNoMipmapsGetsLevelZeroAloneAndDrawsTheSame) {
    const Scene alone = checker_plane(false, false);
    const Scene with_chain = checker_plane(false, true);
    const RenderedImage a = draw(alone);
    const RenderedImage b = draw(with_chain);
    EXPECT_TRUE(a.rgba8 == b.rgba8) << "level 0 alone drew other pixels than the full chain under a LINEAR sampler";
    const ImageData& image = alone.images[0];
    EXPECT_EQ(b.gpu_bytes - a.gpu_bytes, texture_bytes(image, true) - texture_bytes(image, false))
        << "the map that reads no mipmaps was uploaded with its chain";
    // The chain matters where mipmaps are read: the check above would see a wrong sampler.
    EXPECT_FALSE(draw(checker_plane(true, false)).rgba8 == a.rgba8) << "the checker is not minified";
}

TEST(TextureUpload, AMapThatReadsMipmapsLaterGetsTheChainThen) {
    Scene scene = checker_plane(false, false);
    const std::uint64_t id = 0x7e57'0001;
    (void)draw(scene, id);  // uploaded without a chain
    scene.materials[0].maps[static_cast<int>(MapKind::base_color)].mipmaps = true;
    const RenderedImage later = draw(scene, id);  // same id: no upload, the texture is fetched lazily
    const RenderedImage fresh = draw(checker_plane(true, false));
    EXPECT_TRUE(later.rgba8 == fresh.rgba8) << "the level-0 texture was sampled as if it had its chain";
}

std::filesystem::path samples_root() { return std::filesystem::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples"; }

// Loaded on a worker with a handoff, served here, then rendered (what contact-sheet does): the
// images taken are freed on their decode threads, so only the early textures can draw them.
RenderedImage render_streamed(const std::filesystem::path& file, glm::ivec2 size) {
    Scene scene =
        shared_renderer().load_uploading([&](const SceneLoadOptions& options) { return scene_from_gltf(file, options); },
                                         load_options_for_upload(), /*free_taken=*/true);
    OffscreenRequest request;
    request.size = size;
    request.release_cpu_copies = true;
    return shared_renderer().render(scene, request);
}

TEST(TextureUpload, TexturesUploadedWhileLoadingDrawWhatAnUploadAfterTheLoadDraws) {
    if (!std::filesystem::is_directory(samples_root())) GTEST_SKIP() << "no glTF samples at " << samples_root().string();
    // Maps in both colour spaces and through a LINEAR minFilter (TextureTransformTest).
    const char* files[] = {"DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "WaterBottle/glTF/WaterBottle.gltf",
                           "TextureTransformTest/glTF/TextureTransformTest.gltf"};
    for (const char* name : files) {
        SCOPED_TRACE(name);
        const auto file = samples_root() / name;
        if (!std::filesystem::exists(file)) continue;
        const RenderedImage streamed = render_streamed(file, {96, 96});
        Scene loaded = scene_from_gltf(file, load_options_for_upload());
        OffscreenRequest request;
        request.size = {96, 96};
        const RenderedImage after = shared_renderer().render(loaded, request);
        EXPECT_GT(streamed.times.early_textures, 0);
        EXPECT_EQ(streamed.times.early_adopted, streamed.times.early_textures) << "an early texture went unused";
        EXPECT_EQ(after.times.early_textures, 0);
        EXPECT_EQ(streamed.gpu_bytes, after.gpu_bytes);
        EXPECT_TRUE(streamed.rgba8 == after.rgba8) << "drawn from the early textures, the image changed";
    }
}

}  // namespace
}  // namespace eclat::test
