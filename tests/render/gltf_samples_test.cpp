// Real Khronos samples from ../shared/gltf-samples (data only; never copied into the repo).
// Every test skips, with a message, when that folder is absent.
#include "render_fixture.hpp"

#include <queue>

#include "assets/mipmaps.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::test {
namespace {

std::filesystem::path samples_root() { return std::filesystem::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples"; }

#define REQUIRE_SAMPLES()                               \
    if (!std::filesystem::is_directory(samples_root())) \
    GTEST_SKIP() << "no glTF samples at " << samples_root().string() << " (they live in ../shared, outside the repo)"

std::vector<std::filesystem::path> all_sample_files() {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(samples_root())) {
        std::string ext = e.path().extension().string();
        if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb")) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

RenderedImage render_file(const std::filesystem::path& file, glm::ivec2 size, ViewMode view = ViewMode::lit,
                          const std::function<void(Scene&)>& edit = {}) {
    Scene scene = scene_from_gltf(file);
    if (edit) edit(scene);
    return render(scene, size, view);
}

TEST(GltfSamples, EverySampleLoadsAndRenders) {
    REQUIRE_SAMPLES();
    auto files = all_sample_files();
    ASSERT_GT(files.size(), 20u);
    std::string failures;
    for (const auto& f : files) {
        try {
            RenderedImage image = render_file(f, {96, 64});
            std::size_t lit = 0;
            for (std::size_t i = 0; i < image.rgba8.size(); i += 4)
                lit += (image.rgba8[i] | image.rgba8[i + 1] | image.rgba8[i + 2]) != 0;
            if (lit == 0) failures += "\n  " + f.string() + ": rendered an empty image";
        } catch (const std::exception& e) {
            failures += "\n  " + std::string(e.what());
        }
    }
    EXPECT_TRUE(failures.empty()) << "samples that failed:" << failures;
    RecordProperty("samples", std::to_string(files.size()));
}

// Draco-compressed copies (gltf-transform, quantised) must look like their originals.
TEST(GltfSamples, DracoMatchesUncompressed) {
    REQUIRE_SAMPLES();
    struct Pair {
        const char* plain;
        const char* draco;
    };
    const Pair pairs[] = {{"DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "DamagedHelmet/glTF-Draco/DamagedHelmet.glb"},
                          {"Avocado/glTF/Avocado.gltf", "Avocado/glTF-Draco/Avocado.glb"},
                          {"BoxTextured/glTF/BoxTextured.gltf", "BoxTextured/glTF-Draco/BoxTextured.glb"},
                          {"NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb",
                           "NormalTangentMirrorTest/glTF-Draco/NormalTangentMirrorTest.glb"}};
    for (const auto& p : pairs) {
        auto plain = samples_root() / p.plain, draco = samples_root() / p.draco;
        if (!std::filesystem::exists(plain) || !std::filesystem::exists(draco)) continue;
        RenderedImage a = render_file(plain, {256, 256});
        RenderedImage b = render_file(draco, {256, 256});
        double sum = 0;
        std::size_t far = 0, n = a.rgba8.size();
        for (std::size_t i = 0; i < n; ++i) {
            int d = std::abs(int(a.rgba8[i]) - int(b.rgba8[i]));
            sum += d;
            far += d > 32;
        }
        double mean = sum / double(n);
        EXPECT_LT(mean, 2.0) << p.draco << ": mean difference " << mean << "/255";
        EXPECT_LT(double(far) / double(n), 0.01) << p.draco << ": " << far << " channels off by more than 32/255";
        RecordProperty(std::string(p.draco) + " mean_diff", std::to_string(mean));
    }
}

// NormalTangentMirrorTest: in every row the four spheres ("Geometry", "Normal", "V Mirror",
// "U Mirror") must be lit alike — the mirrored ones only if tangent w is honoured.
struct Blob {
    glm::vec2 centre{0};
    float radius = 0;
    std::vector<glm::ivec2> pixels;
};

// The sample's tiles: one per sphere — a real sphere in the "Geometry" column, a flat plate
// with a normal-mapped sphere in the others. Found as the square pieces of the mesh's
// silhouette (labels are thin strips); the sphere is the disc in the tile's middle.
std::vector<Blob> tiles(const RenderedImage& normals) {
    const int w = normals.size.x, h = normals.size.y;
    std::vector<char> mask(static_cast<std::size_t>(w) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) mask[static_cast<std::size_t>(y) * w + x] = pixel(normals, x, y) != glm::vec3(0);
    std::vector<Blob> blobs;
    std::vector<char> seen(mask.size(), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::size_t i = static_cast<std::size_t>(y) * w + x;
            if (!mask[i] || seen[i]) continue;
            Blob b;
            std::queue<glm::ivec2> q;
            q.push({x, y});
            seen[i] = 1;
            while (!q.empty()) {
                glm::ivec2 p = q.front();
                q.pop();
                b.pixels.push_back(p);
                const glm::ivec2 steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
                for (auto s : steps) {
                    glm::ivec2 n = p + s;
                    if (n.x < 0 || n.y < 0 || n.x >= w || n.y >= h) continue;
                    std::size_t k = static_cast<std::size_t>(n.y) * w + n.x;
                    if (mask[k] && !seen[k]) {
                        seen[k] = 1;
                        q.push(n);
                    }
                }
            }
            glm::ivec2 lo(w, h), hi(0);
            for (auto p : b.pixels) {
                b.centre += glm::vec2(p);
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            glm::vec2 extent = glm::vec2(hi - lo + 1);
            if (b.pixels.size() < 400 || extent.x > 1.3f * extent.y || extent.y > 1.3f * extent.x) continue;
            b.centre /= float(b.pixels.size());
            b.radius = 0.3f * extent.x;  // the sphere's disc inside the tile
            b.pixels.clear();
            for (int py = lo.y; py <= hi.y; ++py)
                for (int px = lo.x; px <= hi.x; ++px)
                    if (glm::length(glm::vec2(px, py) - b.centre) < b.radius) b.pixels.push_back({px, py});
            blobs.push_back(std::move(b));
        }
    return blobs;
}

// Contrast between the disc's upper-left and lower-right parts, (u − l) / (u + l): near +1
// when lit from the upper left, as the light is; near −1 when lit from the wrong side. (A ratio
// would explode on the shadowed side, which is almost black.)
float light_side_contrast(const RenderedImage& diffuse, const Blob& b) {
    double upper = 0, lower = 0;
    int nu = 0, nl = 0;
    for (auto p : b.pixels) {
        glm::vec2 d = glm::vec2(p) - b.centre;
        float v = linear_pixel(diffuse, p.x, p.y).g;
        if (d.x + d.y < -0.3f * b.radius) upper += v, ++nu;
        else if (d.x + d.y > 0.3f * b.radius) lower += v, ++nl;
    }
    double u = upper / std::max(nu, 1), l = lower / std::max(nl, 1);
    return float((u - l) / std::max(u + l, 1e-6));
}

struct MirrorResult {
    int spheres = 0;
    float worst_difference = 0;  // of the light-side contrast, mirrored vs unmirrored
};

MirrorResult mirror_test(bool ignore_handedness) {
    auto file = samples_root() / "NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb";
    constexpr glm::ivec2 size{900, 600};
    auto setup = [&](Scene& scene) {
        // Orthographic, straight at the front, so rows and columns are axis-aligned.
        CameraSettings& c = scene.camera;
        float d = glm::length(c.position - c.target);
        c.position = c.target + glm::vec3(0, 0, d);
        c.up = {0, 1, 0};
        c.orthographic = true;
        c.ortho_half_height = d * 0.36f;
        if (ignore_handedness)
            for (auto& m : scene.meshes)
                for (auto& t : m.tangents) t.w = 1.0f;
        scene.world.view<Light>().each([](Entity, Light& l) { l.direction = glm::normalize(glm::vec3(0.6f, -0.6f, -0.5f)); });
    };
    RenderedImage normals = render_file(file, size, ViewMode::geometric_normal, setup);
    RenderedImage diffuse = render_file(file, size, ViewMode::diffuse, setup);
    std::vector<Blob> blobs = tiles(normals);
    MirrorResult r;
    r.spheres = static_cast<int>(blobs.size());
    // Rows: blobs whose centres are within a radius vertically; within a row, left to right,
    // groups of four start with the "Geometry" reference sphere.
    std::sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) { return a.centre.y < b.centre.y; });
    for (std::size_t start = 0; start < blobs.size();) {
        std::size_t end = start + 1;
        while (end < blobs.size() && blobs[end].centre.y - blobs[start].centre.y < blobs[start].radius) ++end;
        std::vector<const Blob*> row;
        for (std::size_t k = start; k < end; ++k) row.push_back(&blobs[k]);
        std::sort(row.begin(), row.end(), [](const Blob* a, const Blob* b) { return a->centre.x < b->centre.x; });
        for (std::size_t k = 0; k < row.size(); k += 4) {
            // The unmirrored normal-mapped sphere ("Normal") is the reference for the mirrored
            // ones; the "Geometry" sphere is real geometry and shades differently by nature.
            if (k + 1 >= row.size()) continue;
            float reference = light_side_contrast(diffuse, *row[k + 1]);
            for (std::size_t j = k + 2; j < std::min(k + 4, row.size()); ++j) {
                float contrast = light_side_contrast(diffuse, *row[j]);
                r.worst_difference = std::max(r.worst_difference, std::abs(contrast - reference));
            }
        }
        start = end;
    }
    return r;
}

TEST(GltfSamples, NormalTangentMirrorHalvesAreLitAlike) {
    REQUIRE_SAMPLES();
    MirrorResult good = mirror_test(false);
    ASSERT_EQ(good.spheres, 40) << "sphere detection failed; the check below would prove nothing";
    RecordProperty("worst_contrast_difference", std::to_string(good.worst_difference));
    EXPECT_LT(good.worst_difference, 0.05);
}

TEST(GltfSamples, NormalTangentMirrorCheckFailsWhenHandednessIsIgnored) {
    REQUIRE_SAMPLES();
    MirrorResult bad = mirror_test(true);
    ASSERT_EQ(bad.spheres, 40);
    RecordProperty("worst_contrast_difference_without_w", std::to_string(bad.worst_difference));
    EXPECT_GT(bad.worst_difference, 0.5);
}

// SceneLoadOptions::build_mip_chains: each image a material samples with mipmaps in one colour
// space carries the chain build_mip_chain gives for that space (built on its decode thread, from
// the JSON's materials and samplers: external files and embedded images both), no other image
// does (TextureTransformTest's minFilter LINEAR reads level 0 alone), and a render drawn from
// those chains is byte-identical to one that builds them at upload. At 64×64 the helmets are
// drawn from their deep levels, so a chain in the wrong space would show.
TEST(GltfSamples, MipChainsBuiltWithTheLoadMatchThoseBuiltAtUpload) {
    REQUIRE_SAMPLES();
    const char* files[] = {"DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "FlightHelmet/glTF/FlightHelmet.gltf",
                           "TextureTransformTest/glTF/TextureTransformTest.gltf"};
    std::size_t chained_files = 0;
    for (const char* name : files) {
        const auto file = samples_root() / name;
        if (!std::filesystem::exists(file)) continue;
        Scene plain = scene_from_gltf(file);
        Scene chained = scene_from_gltf(file, load_options_for_upload());
        ASSERT_EQ(plain.images.size(), chained.images.size()) << name;
        // Bit 0: sampled linear with mipmaps, bit 1: as sRGB with mipmaps.
        std::vector<int> spaces(chained.images.size(), 0);
        for (const Material& m : chained.materials)
            for (int k = 0; k < kMapCount; ++k)
                if (m.maps[k].image >= 0 && m.maps[k].mipmaps)
                    spaces[static_cast<std::size_t>(m.maps[k].image)] |= is_color_map(static_cast<MapKind>(k)) ? 2 : 1;
        std::size_t with_chain = 0;
        for (std::size_t i = 0; i < chained.images.size(); ++i) {
            const ImageData& image = chained.images[i];
            EXPECT_TRUE(plain.images[i].mips.empty()) << name << " image " << i;
            if (spaces[i] != 1 && spaces[i] != 2) {
                EXPECT_TRUE(image.mips.empty()) << name << " image " << i << " is not sampled with mipmaps in one colour space";
                continue;
            }
            ++with_chain;
            const bool srgb = spaces[i] == 2 && image.type == PixelType::u8;
            EXPECT_EQ(image.mips_srgb, srgb) << name << " image " << i;
            const std::vector<ImageData> expected = build_mip_chain(image, srgb);
            ASSERT_EQ(image.mips.size(), expected.size()) << name << " image " << i;
            for (std::size_t level = 0; level < expected.size(); ++level)
                EXPECT_TRUE(image.mips[level].pixels == expected[level].pixels)
                    << name << " image " << i << " level " << level + 1;
        }
        chained_files += with_chain > 0;
        const RenderedImage a = render(plain, {64, 64});
        const RenderedImage b = render(chained, {64, 64});
        EXPECT_TRUE(a.rgba8 == b.rgba8) << name << ": drawn from the load's chains, the render changed";
    }
    EXPECT_GE(chained_files, 2u) << "the helmets' maps read mipmaps: they must carry chains";
}

}  // namespace
}  // namespace eclat::test
