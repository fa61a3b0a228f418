// eclat-rockgen: a tileable rock texture set (height, normal, ao, basecolor) derived from ONE
// height field, so the maps agree with each other by construction.
//
// Determinism: all randomness is our own integer hash of (lattice point, seed); std::
// distributions are implementation-defined and would change the images between toolchains.
// The generator is single-threaded and we quantise ourselves (no OIIO dither), so two runs
// with the same arguments write byte-identical files.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace {

// Full height range (0..1) spans this fraction of the tile width; the normal map and the AO
// both use it, so the slopes they see are the same. At 512 px that is 12 texels of relief.
constexpr float kReliefDepth = 0.024f;

// ---- hashing and periodic noise --------------------------------------------------------------

// Chris Wellons' "lowbias32" integer finaliser: cheap, well mixed, fully specified.
std::uint32_t mix(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

std::uint32_t hash(int x, int y, std::uint32_t salt) {
    return mix(static_cast<std::uint32_t>(x) ^ mix(static_cast<std::uint32_t>(y) ^ mix(salt)));
}

float unit_float(std::uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }  // [0,1)

int wrap(int i, int period) { return ((i % period) + period) % period; }

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

// Perlin gradient noise on a lattice of `period` cells over the unit square; p in [0,1)^2.
// Lattice indices wrap, so the noise tiles. Roughly in [-0.7, 0.7].
float gradient_noise(glm::vec2 p, int period, std::uint32_t salt) {
    static constexpr float d = 0.70710678f;
    static constexpr glm::vec2 directions[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {d, d}, {-d, d}, {d, -d}, {-d, -d}};
    const glm::vec2 q = p * static_cast<float>(period);
    const glm::vec2 cell = glm::floor(q);
    const glm::vec2 f = q - cell;
    const int x0 = static_cast<int>(cell.x);
    const int y0 = static_cast<int>(cell.y);
    auto corner = [&](int dx, int dy) {
        const glm::vec2 g = directions[hash(wrap(x0 + dx, period), wrap(y0 + dy, period), salt) & 7u];
        return glm::dot(g, f - glm::vec2(dx, dy));
    };
    const float sx = fade(f.x);
    const float sy = fade(f.y);
    const float top = glm::mix(corner(0, 0), corner(1, 0), sx);
    const float bottom = glm::mix(corner(0, 1), corner(1, 1), sx);
    return glm::mix(top, bottom, sy);
}

// Fractal sum: each octave doubles the lattice period (so it still tiles) and halves amplitude.
float fbm(glm::vec2 p, int period, int octaves, std::uint32_t salt) {
    float sum = 0.0f;
    float amplitude = 1.0f;
    float norm = 0.0f;
    for (int o = 0; o < octaves; ++o) {
        sum += amplitude * gradient_noise(p, period << o, salt + static_cast<std::uint32_t>(o) * 101u);
        norm += amplitude;
        amplitude *= 0.5f;
    }
    return sum / norm;
}

// Sharp crests where the noise crosses zero: the layered, chipped look of weathered stone.
float ridged(glm::vec2 p, int period, int octaves, std::uint32_t salt) {
    float sum = 0.0f;
    float amplitude = 1.0f;
    float norm = 0.0f;
    for (int o = 0; o < octaves; ++o) {
        const float n = gradient_noise(p, period << o, salt + static_cast<std::uint32_t>(o) * 131u);
        const float r = 1.0f - 1.6f * std::abs(n);
        sum += amplitude * r * r;
        norm += amplitude;
        amplitude *= 0.5f;
    }
    return sum / norm;
}

struct Voronoi {
    float center_distance;  // to the nearest feature point, in cell units
    float border_distance;  // to the nearest cell border, in cell units
    std::uint32_t cell_id;  // hash of the (wrapped) nearest cell
};

glm::vec2 feature_point(int cx, int cy, int period, std::uint32_t salt) {
    const std::uint32_t h = hash(wrap(cx, period), wrap(cy, period), salt);
    const glm::vec2 jitter(unit_float(h), unit_float(mix(h)));
    return glm::vec2(cx, cy) + 0.1f + 0.8f * jitter;
}

// Periodic Voronoi with the exact distance to the cell border (two passes, after Inigo Quilez):
// gives cracks of even width instead of the pinched lines of F2 - F1.
Voronoi voronoi(glm::vec2 p, int period, std::uint32_t salt) {
    const glm::vec2 q = p * static_cast<float>(period);
    const int x0 = static_cast<int>(std::floor(q.x));
    const int y0 = static_cast<int>(std::floor(q.y));
    glm::vec2 nearest{};
    int nearest_x = 0;
    int nearest_y = 0;
    float best = 1e9f;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const glm::vec2 r = feature_point(x0 + dx, y0 + dy, period, salt) - q;
            const float d2 = glm::dot(r, r);
            if (d2 < best) {
                best = d2;
                nearest = r;
                nearest_x = x0 + dx;
                nearest_y = y0 + dy;
            }
        }
    }
    float border = 1e9f;
    for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
            const int cx = nearest_x + dx;
            const int cy = nearest_y + dy;
            if (cx == nearest_x && cy == nearest_y) continue;
            const glm::vec2 r = feature_point(cx, cy, period, salt) - q;
            const glm::vec2 between = r - nearest;
            if (glm::dot(between, between) < 1e-8f) continue;
            border = std::min(border, glm::dot(0.5f * (nearest + r), glm::normalize(between)));
        }
    }
    return {std::sqrt(best), border, hash(wrap(nearest_x, period), wrap(nearest_y, period), salt ^ 0xC3115u)};
}

float smoothstep(float edge0, float edge1, float x) {
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// ---- the maps --------------------------------------------------------------------------------

struct Field {
    int size = 0;
    std::vector<float> values;  // row-major, row 0 = top of the image
    float at(int x, int y) const { return values[static_cast<std::size_t>(wrap(y, size)) * size + wrap(x, size)]; }
};

struct RockLayers {
    Field height;  // normalised to [0, 1]
    Field crack;   // 1 inside a crack, 0 on the stone; for darkening the albedo
};

RockLayers make_height(int size, std::uint32_t seed) {
    RockLayers layers{{size, std::vector<float>(static_cast<std::size_t>(size) * size)},
                      {size, std::vector<float>(static_cast<std::size_t>(size) * size)}};
    const std::uint32_t s = mix(seed);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            // Sample at i / size so that pixel `size` would land on the wrapped pixel 0.
            const glm::vec2 p(static_cast<float>(x) / size, static_cast<float>(y) / size);
            // Domain warp: bends the cracks and strata so nothing looks gridded.
            const glm::vec2 warp(fbm(p, 2, 4, s + 1), fbm(p, 2, 4, s + 2));
            const glm::vec2 pw = p + 0.10f * warp;

            const float mass = fbm(pw, 2, 5, s + 3);       // large undulation of the slab
            const float strata = ridged(pw, 4, 5, s + 4);  // chipped, eroded crests
            const float grain = fbm(p, 48, 3, s + 5);      // fine surface grain

            // Two crack networks: wide joints between blocks and narrow fissures. Their depth
            // fades along their length, so cracks start and stop like real ones.
            const Voronoi joints = voronoi(pw, 4, s + 6);
            const Voronoi fissures = voronoi(pw + 0.05f * warp, 9, s + 7);
            const float joint_depth = smoothstep(-0.25f, 0.15f, fbm(p, 3, 3, s + 8));
            const float fissure_depth = smoothstep(0.0f, 0.30f, fbm(p, 5, 3, s + 9));
            const float joint = joint_depth * (1.0f - smoothstep(0.0f, 0.045f, joints.border_distance));
            const float fissure = fissure_depth * (1.0f - smoothstep(0.0f, 0.06f, fissures.border_distance));
            // Each block sits a little higher or lower, like separate plates of stone.
            const float block_offset = joint_depth * (unit_float(joints.cell_id) - 0.5f);
            // Small round pits in some cells, as left by weathered-out inclusions.
            const Voronoi pits = voronoi(p, 24, s + 10);
            const float pit_radius = 0.08f + 0.14f * unit_float(mix(pits.cell_id));
            const bool has_pit = unit_float(pits.cell_id) < 0.3f;
            const float pit = has_pit ? 1.0f - smoothstep(0.4f * pit_radius, pit_radius, pits.center_distance) : 0.0f;

            const float h = 0.34f * mass + 0.40f * strata + 0.06f * grain + 0.08f * block_offset - 0.30f * joint -
                            0.12f * fissure - 0.05f * pit;
            const std::size_t i = static_cast<std::size_t>(y) * size + x;
            layers.height.values[i] = h;
            layers.crack.values[i] = std::max({joint, 0.6f * fissure, 0.5f * pit});
        }
    }
    const auto [lo, hi] = std::minmax_element(layers.height.values.begin(), layers.height.values.end());
    const float low = *lo;
    const float range = std::max(*hi - low, 1e-6f);
    for (float& h : layers.height.values) h = (h - low) / range;
    return layers;
}

// Tangent-space normals, OpenGL convention: +X = +u (right), +Y = image up, +Z out of the
// surface. Row index grows downward, so image-up slopes are the negated row derivative.
std::vector<glm::vec3> make_normals(const Field& height) {
    const int size = height.size;
    const float depth_texels = kReliefDepth * static_cast<float>(size);
    std::vector<glm::vec3> normals(static_cast<std::size_t>(size) * size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float dz_dx = 0.5f * depth_texels * (height.at(x + 1, y) - height.at(x - 1, y));
            const float dz_drow = 0.5f * depth_texels * (height.at(x, y + 1) - height.at(x, y - 1));
            const float dz_dup = -dz_drow;
            normals[static_cast<std::size_t>(y) * size + x] = glm::normalize(glm::vec3(-dz_dx, -dz_dup, 1.0f));
        }
    }
    return normals;
}

// Horizon-based ambient occlusion: in 8 directions, the highest elevation angle of the terrain
// within a radius; AO = 1 - mean(sin(horizon)). Peaks see open sky (1), cracks see walls.
Field make_ao(const Field& height) {
    const int size = height.size;
    const float depth_texels = kReliefDepth * static_cast<float>(size);
    const float scale = static_cast<float>(size) / 512.0f;  // same footprint in UV at any size
    static constexpr int steps[] = {1, 2, 3, 4, 6, 8, 11, 16, 22, 30};
    static constexpr int directions[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    Field ao{size, std::vector<float>(static_cast<std::size_t>(size) * size)};
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float here = height.at(x, y);
            float occlusion = 0.0f;
            for (const auto& d : directions) {
                const float step_length = (d[0] != 0 && d[1] != 0) ? 1.41421356f : 1.0f;
                float horizon = 0.0f;  // sin of the elevation angle, never below the tangent plane
                int previous = 0;
                for (int step : steps) {
                    const int k = std::max(previous + 1, static_cast<int>(std::lround(step * scale)));
                    previous = k;
                    const float rise = (height.at(x + d[0] * k, y + d[1] * k) - here) * depth_texels;
                    if (rise <= 0.0f) continue;
                    const float run = static_cast<float>(k) * step_length;
                    horizon = std::max(horizon, rise / std::sqrt(rise * rise + run * run));
                }
                occlusion += horizon;
            }
            ao.values[static_cast<std::size_t>(y) * size + x] = 1.0f - occlusion / 8.0f;
        }
    }
    return ao;
}

float linear_to_srgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// Grey-brown stone albedo (linear), then sRGB-encoded: lighter on high ground, a second noise
// for mineral tint, fine speckle, darker in crevices (AO) and cracks.
std::vector<glm::vec3> make_basecolor(const RockLayers& layers, const Field& ao, std::uint32_t seed) {
    const int size = layers.height.size;
    const std::uint32_t s = mix(seed ^ 0xB45Eu);
    const glm::vec3 low(0.115f, 0.105f, 0.095f);
    const glm::vec3 high(0.330f, 0.310f, 0.285f);
    const glm::vec3 brown(1.10f, 0.96f, 0.80f);  // multiplier: iron-stained patches
    std::vector<glm::vec3> colors(static_cast<std::size_t>(size) * size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * size + x;
            const glm::vec2 p(static_cast<float>(x) / size, static_cast<float>(y) / size);
            const float h = layers.height.values[i];
            const float tint = smoothstep(-0.15f, 0.35f, fbm(p, 3, 5, s + 1));
            const float speckle = 1.0f + 0.22f * fbm(p, 128, 2, s + 2);
            glm::vec3 albedo = glm::mix(low, high, smoothstep(0.15f, 0.85f, h));
            albedo *= glm::mix(glm::vec3(1.0f), brown, tint) * speckle;
            albedo *= glm::mix(0.55f, 1.0f, ao.values[i]) * (1.0f - 0.45f * layers.crack.values[i]);
            colors[i] = glm::vec3(linear_to_srgb(albedo.r), linear_to_srgb(albedo.g), linear_to_srgb(albedo.b));
        }
    }
    return colors;
}

// ---- output ----------------------------------------------------------------------------------

template <typename T>
T quantise(float value) {
    constexpr float top = static_cast<float>(std::numeric_limits<T>::max());
    return static_cast<T>(std::lround(std::clamp(value, 0.0f, 1.0f) * top));
}

template <typename T>
void write_png(const std::filesystem::path& path, int size, int channels, const std::vector<T>& pixels, bool srgb) {
    using namespace OIIO;
    auto out = ImageOutput::create(path.string());
    if (!out) throw std::runtime_error(path.string() + ": " + OIIO::geterror());
    ImageSpec spec(size, size, channels, sizeof(T) == 1 ? TypeDesc::UINT8 : TypeDesc::UINT16);
    spec.attribute("png:compressionLevel", 9);
    // Only the albedo is tagged; data maps carry no gamma chunk, which loaders treat as raw.
    if (srgb) spec.attribute("oiio:ColorSpace", "sRGB");
    if (!out->open(path.string(), spec) || !out->write_image(spec.format, pixels.data()) || !out->close())
        throw std::runtime_error(path.string() + ": " + out->geterror());
}

struct Options {
    std::filesystem::path out_dir;
    int size = 512;
    std::uint32_t seed = 7;
};

constexpr const char* kUsage = "usage: eclat-rockgen OUTDIR [--size 512] [--seed 7]\n";

template <typename T>
T parse_number(std::string_view flag, const char* text) {
    T value{};
    const std::string_view sv(text);
    const auto [end, error] = std::from_chars(sv.data(), sv.data() + sv.size(), value);
    if (error != std::errc{} || end != sv.data() + sv.size())
        throw std::invalid_argument(std::string(flag) + " expects a number, got '" + std::string(sv) + "'");
    return value;
}

Options parse_options(int argc, char** argv) {
    Options options;
    bool have_dir = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if ((arg == "--size" || arg == "--seed") && i + 1 >= argc)
            throw std::invalid_argument(std::string(arg) + " needs a value");
        if (arg == "--size") {
            options.size = parse_number<int>(arg, argv[++i]);
            if (options.size < 16 || options.size > 8192) throw std::invalid_argument("--size must be in [16, 8192]");
        } else if (arg == "--seed") {
            options.seed = parse_number<std::uint32_t>(arg, argv[++i]);
        } else if (!arg.starts_with("-") && !have_dir) {
            options.out_dir = arg;
            have_dir = true;
        } else {
            throw std::invalid_argument("unexpected argument '" + std::string(arg) + "'");
        }
    }
    if (!have_dir) throw std::invalid_argument("missing OUTDIR");
    return options;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    try {
        options = parse_options(argc, argv);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "eclat-rockgen: %s\n%s", error.what(), kUsage);
        return 2;
    }
    try {
        std::filesystem::create_directories(options.out_dir);
        const int size = options.size;
        const RockLayers layers = make_height(size, options.seed);
        const Field ao = make_ao(layers.height);
        const std::vector<glm::vec3> normals = make_normals(layers.height);
        const std::vector<glm::vec3> colors = make_basecolor(layers, ao, options.seed);

        const std::size_t count = static_cast<std::size_t>(size) * size;
        std::vector<std::uint16_t> height16(count);
        std::vector<std::uint8_t> ao8(count);
        std::vector<std::uint8_t> normal8(3 * count);
        std::vector<std::uint8_t> color8(3 * count);
        for (std::size_t i = 0; i < count; ++i) {
            height16[i] = quantise<std::uint16_t>(layers.height.values[i]);
            ao8[i] = quantise<std::uint8_t>(ao.values[i]);
            for (int c = 0; c < 3; ++c) {
                normal8[3 * i + c] = quantise<std::uint8_t>(0.5f * normals[i][c] + 0.5f);
                color8[3 * i + c] = quantise<std::uint8_t>(colors[i][c]);
            }
        }
        write_png(options.out_dir / "height.png", size, 1, height16, false);
        write_png(options.out_dir / "normal.png", size, 3, normal8, false);
        write_png(options.out_dir / "ao.png", size, 1, ao8, false);
        write_png(options.out_dir / "basecolor.png", size, 3, color8, true);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "eclat-rockgen: %s\n", error.what());
        return 1;
    }
    return 0;
}
