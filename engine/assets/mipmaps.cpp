#include "assets/mipmaps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "assets/buffer_memory.hpp"
#include "assets/mipmaps_avx2.hpp"

namespace eclat {

namespace {

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
// Linear → sRGB byte without a pow per texel: byte b is chosen when v lies between the linear
// values of b − ½ and b + ½, found by binary search (exactly the rounding of the formula).
const std::array<float, 255>& srgb_byte_thresholds() {
    static const std::array<float, 255> t = [] {
        std::array<float, 255> out{};
        for (int i = 0; i < 255; ++i) out[static_cast<std::size_t>(i)] = srgb_to_linear((i + 0.5f) / 255.0f);
        return out;
    }();
    return t;
}

std::uint8_t linear_to_srgb_byte(float v) {
    const auto& t = srgb_byte_thresholds();
    return static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), v) - t.begin());
}

// The same byte, found from a table of where to start looking instead of a binary search:
// bucket b of kBuckets holds the count of thresholds ≤ (b − 1) / kBuckets, a lower bound for
// every v in bucket b however v · kBuckets rounded, and a short scan over the exact thresholds
// finishes the job (≤ 3 steps: the thresholds are ≥ 1 / 3300 apart).
constexpr int kBuckets = mip_detail::kSrgbBuckets;
std::uint8_t linear_to_srgb_byte_fast(float v) {
    static const std::array<std::uint8_t, kBuckets + 1> start = [] {
        const auto& t = srgb_byte_thresholds();
        std::array<std::uint8_t, kBuckets + 1> out{};
        for (int b = 1; b <= kBuckets; ++b) {
            const float edge = static_cast<float>(b - 1) / kBuckets;
            out[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), edge) - t.begin());
        }
        return out;
    }();
    const auto& t = srgb_byte_thresholds();
    if (!(v > 0.0f)) return linear_to_srgb_byte(v);  // 0, negatives and NaN: as the search says
    const int bucket = v >= 1.0f ? kBuckets : static_cast<int>(v * kBuckets);
    unsigned byte = start[static_cast<std::size_t>(bucket)];
    while (byte < 255 && t[byte] <= v) ++byte;
    return static_cast<std::uint8_t>(byte);
}

// std::lround(std::clamp(v, 0, 1) * 255) without the libm call: for x ≥ 0 lround is
// floor(x + 0.5) of the exact value, which double holds exactly for any float below 2^24.
std::uint8_t unit_to_byte(float v) {
    const float x = std::clamp(v, 0.0f, 1.0f) * 255.0f;
    return static_cast<std::uint8_t>(static_cast<int>(static_cast<double>(x) + 0.5));
}

const std::array<float, 256>& srgb_decode_table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = srgb_to_linear(i / 255.0f);
        return t;
    }();
    return table;
}

const std::array<float, 256>& unit_decode_table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = static_cast<float>(i) / 255.0f;
        return t;
    }();
    return table;
}

// Reads component `k` of texel (x, y) as a float in the space it is averaged in.
struct Reader {
    const ImageData& img;
    bool srgb;
    float operator()(int x, int y, int k) const {
        std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 4 + k;
        switch (img.type) {
            case PixelType::u8: {
                std::uint8_t v = img.pixels[i];
                return (srgb && k < 3) ? srgb_decode_table()[v] : v / 255.0f;
            }
            case PixelType::u16: {
                std::uint16_t v;
                std::memcpy(&v, img.pixels.data() + i * 2, 2);
                return v / 65535.0f;
            }
            case PixelType::f32: {
                float v;
                std::memcpy(&v, img.pixels.data() + i * 4, 4);
                return v;
            }
        }
        return 0.0f;
    }
};

void write(ImageData& img, int x, int y, int k, float v, bool srgb) {
    std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 4 + k;
    switch (img.type) {
        case PixelType::u8:
            img.pixels[i] = (srgb && k < 3) ? linear_to_srgb_byte(v)
                                            : static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
            break;
        case PixelType::u16: {
            auto u = static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535.0f));
            std::memcpy(img.pixels.data() + i * 2, &u, 2);
            break;
        }
        case PixelType::f32: std::memcpy(img.pixels.data() + i * 4, &v, 4); break;
    }
}

// 8-bit RGBA, the common case, with the same arithmetic as the generic loop below (the same
// float values summed in the same order, the same rounding), so the bytes are identical; it
// reads rows through pointers and converts through tables instead of a switch, a division
// and a binary search per component.
void half_u8_tables(const ImageData& src, ImageData& dst, bool srgb) {
    const std::array<float, 256>& unit = unit_decode_table();
    const std::array<float, 256>& color = srgb ? srgb_decode_table() : unit;
    const std::size_t src_row = static_cast<std::size_t>(src.width) * 4;
    for (int y = 0; y < dst.height; ++y) {
        const int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
        const std::uint8_t* r0 = src.pixels.data() + static_cast<std::size_t>(y0) * src_row;
        const std::uint8_t* r1 = src.pixels.data() + static_cast<std::size_t>(y1) * src_row;
        std::uint8_t* out = dst.pixels.data() + static_cast<std::size_t>(y) * dst.width * 4;
        for (int x = 0; x < dst.width; ++x, out += 4) {
            const std::size_t x0 = static_cast<std::size_t>(std::min(2 * x, src.width - 1)) * 4;
            const std::size_t x1 = static_cast<std::size_t>(std::min(2 * x + 1, src.width - 1)) * 4;
            for (std::size_t k = 0; k < 3; ++k) {
                const float v = 0.25f * (color[r0[x0 + k]] + color[r0[x1 + k]] + color[r1[x0 + k]] + color[r1[x1 + k]]);
                out[k] = srgb ? linear_to_srgb_byte_fast(v) : unit_to_byte(v);
            }
            out[3] = unit_to_byte(0.25f * (unit[r0[x0 + 3]] + unit[r0[x1 + 3]] + unit[r1[x0 + 3]] + unit[r1[x1 + 3]]));
        }
    }
}

#if defined(__SSE2__)
// Linear → sRGB byte for v in [0, 1] with one comparison: bucket b = ⌊v · 4096⌋ (exact, as
// v · 4096 only shifts the exponent) holds every v in [b / 4096, (b + 1) / 4096), and no two
// thresholds are that close (the smallest gap, 1 / (255 · 12.92) ≈ 1 / 3295, is wider), so
// the answer is the count of thresholds below the bucket's lower edge, plus one when v has
// reached the next threshold. The threshold list gets a 256th entry, +∞, for that look.
struct SrgbEncodeTables {
    std::array<float, 256> thresholds{};
    std::array<std::uint8_t, kBuckets + 1> below{};  // thresholds < b / kBuckets
};
const SrgbEncodeTables& srgb_encode_tables() {
    static const SrgbEncodeTables tables = [] {
        SrgbEncodeTables out;
        const auto& t = srgb_byte_thresholds();
        std::copy(t.begin(), t.end(), out.thresholds.begin());
        out.thresholds[255] = std::numeric_limits<float>::infinity();
        for (int b = 0; b <= kBuckets; ++b) {
            const float edge = static_cast<float>(b) / kBuckets;
            out.below[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(std::lower_bound(t.begin(), t.end(), edge) -
                                                                               t.begin());
        }
        return out;
    }();
    return tables;
}

// The sRGB decode and unit decode tables side by side, the AVX2 path's one gather table.
const std::array<float, 512>& combined_decode_table() {
    static const std::array<float, 512> table = [] {
        std::array<float, 512> t{};
        std::copy(srgb_decode_table().begin(), srgb_decode_table().end(), t.begin());
        std::copy(unit_decode_table().begin(), unit_decode_table().end(), t.begin() + 256);
        return t;
    }();
    return table;
}

// The build targets baseline x86-64; mipmaps_avx2.cpp's filter runs where the CPU says it can.
bool cpu_has_avx2() {
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
}

// Output texels per chunk: the two source rows' share of a chunk, decoded to floats, stays in
// L1 (2 rows × 2 × 128 texels × 16 bytes = 8 KiB).
constexpr int kChunk = 128;

// `count` bytes (a multiple of 8) as floats i / 255.0f.
void decode_unit(const std::uint8_t* bytes, float* out, int count) {
    const __m128i zero = _mm_setzero_si128();
    const __m128 divisor = _mm_set1_ps(255.0f);
    for (int i = 0; i < count; i += 8) {
        const __m128i words = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(bytes + i)), zero);
        _mm_store_ps(out + i, _mm_div_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(words, zero)), divisor));
        _mm_store_ps(out + i + 4, _mm_div_ps(_mm_cvtepi32_ps(_mm_unpackhi_epi16(words, zero)), divisor));
    }
}

// half_u8_tables with SSE2: the same float values (the same tables), summed in the same order
// and scaled by the same 0.25, four components at a time, so the bytes are identical; unit
// bytes round as ⌊x + ½⌋ = trunc(x) + (frac(x) ≥ ½), exact in float for 0 ≤ x ≤ 255, instead
// of going through double. Needs src at least 2×2 (no edge clamping: for odd sizes the last
// row or column is simply not read); half() sends 1-wide and 1-high levels to the tables.
void half_u8_sse2(const ImageData& src, ImageData& dst, bool srgb) {
    const std::array<float, 256>& unit = unit_decode_table();
    const std::array<float, 256>& color = srgb ? srgb_decode_table() : unit;
    const SrgbEncodeTables& enc = srgb_encode_tables();
    const std::size_t src_row = static_cast<std::size_t>(src.width) * 4;
    alignas(16) float f0[kChunk * 8], f1[kChunk * 8];
    alignas(16) float v[4];
    alignas(16) std::int32_t bucket[4];
    const __m128 quarter = _mm_set1_ps(0.25f), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    const __m128 scale = _mm_set1_ps(255.0f), half_ = _mm_set1_ps(0.5f), buckets = _mm_set1_ps(static_cast<float>(kBuckets));
    const __m128i ones = _mm_set1_epi32(1);
    for (int y = 0; y < dst.height; ++y) {
        const std::uint8_t* r0 = src.pixels.data() + static_cast<std::size_t>(2 * y) * src_row;
        const std::uint8_t* r1 = r0 + src_row;
        std::uint8_t* out = dst.pixels.data() + static_cast<std::size_t>(y) * dst.width * 4;
        for (int x0 = 0; x0 < dst.width; x0 += kChunk) {
            const int n = std::min(kChunk, dst.width - x0);
            const std::uint8_t* a = r0 + static_cast<std::size_t>(x0) * 8;
            const std::uint8_t* b = r1 + static_cast<std::size_t>(x0) * 8;
            if (srgb) {
                for (int i = 0; i < n * 8; i += 4) {
                    f0[i] = color[a[i]], f0[i + 1] = color[a[i + 1]], f0[i + 2] = color[a[i + 2]], f0[i + 3] = unit[a[i + 3]];
                    f1[i] = color[b[i]], f1[i + 1] = color[b[i + 1]], f1[i + 2] = color[b[i + 2]], f1[i + 3] = unit[b[i + 3]];
                }
            } else {
                // i / 255.0f, as the unit table holds it: divps rounds as the scalar division.
                decode_unit(a, f0, n * 8);
                decode_unit(b, f1, n * 8);
            }
            for (int i = 0; i < n; ++i, out += 4) {
                const __m128 sum = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_load_ps(f0 + 8 * i), _mm_load_ps(f0 + 8 * i + 4)),
                                                         _mm_load_ps(f1 + 8 * i)),
                                              _mm_load_ps(f1 + 8 * i + 4));
                const __m128 mean = _mm_mul_ps(quarter, sum);
                const __m128 x = _mm_mul_ps(_mm_min_ps(_mm_max_ps(mean, zero), one), scale);
                const __m128i whole = _mm_cvttps_epi32(x);
                const __m128 frac = _mm_sub_ps(x, _mm_cvtepi32_ps(whole));
                __m128i bytes = _mm_add_epi32(whole, _mm_and_si128(_mm_castps_si128(_mm_cmpge_ps(frac, half_)), ones));
                bytes = _mm_packs_epi32(bytes, bytes);
                bytes = _mm_packus_epi16(bytes, bytes);
                std::uint32_t packed = static_cast<std::uint32_t>(_mm_cvtsi128_si32(bytes));
                std::memcpy(out, &packed, 4);
                if (srgb) {
                    _mm_store_ps(v, mean);
                    _mm_store_si128(reinterpret_cast<__m128i*>(bucket), _mm_cvttps_epi32(_mm_mul_ps(mean, buckets)));
                    for (int k = 0; k < 3; ++k) {
                        const unsigned s = enc.below[static_cast<std::size_t>(bucket[k])];
                        out[k] = static_cast<std::uint8_t>(s + (enc.thresholds[s] <= v[k] ? 1u : 0u));
                    }
                }
            }
        }
    }
}
#endif

// `path` generic takes the per-component loop for every type: the reference the 8-bit paths
// match; the others name the 8-bit path (a path the CPU lacks was turned into one it has).
ImageData half(const ImageData& src, bool srgb, MipPath path) {
    ImageData dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.source_channels = src.source_channels;
    dst.type = src.type;
    allocate_bytes(dst.pixels, static_cast<std::size_t>(dst.width) * dst.height * 4 * src.component_bytes());
    if (src.type == PixelType::u8 && path != MipPath::generic) {
#if defined(__SSE2__)
        if (src.width >= 2 && src.height >= 2 && path == MipPath::avx2) {
            const SrgbEncodeTables& enc = srgb_encode_tables();
            const mip_detail::U8MipTables tables{combined_decode_table().data(), enc.thresholds.data(), enc.below.data()};
            mip_detail::half_u8_avx2(src, dst, srgb, tables);
            return dst;
        }
        if (src.width >= 2 && src.height >= 2 && path == MipPath::sse2) {
            half_u8_sse2(src, dst, srgb);
            return dst;
        }
#endif
        half_u8_tables(src, dst, srgb);
        return dst;
    }
    Reader read{src, srgb};
    for (int y = 0; y < dst.height; ++y) {
        int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
        for (int x = 0; x < dst.width; ++x) {
            int x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
            for (int k = 0; k < 4; ++k) {
                float v = 0.25f * (read(x0, y0, k) + read(x1, y0, k) + read(x0, y1, k) + read(x1, y1, k));
                write(dst, x, y, k, v, srgb);
            }
        }
    }
    return dst;
}

}  // namespace

int mip_level_count(int width, int height) {
    return 1 + static_cast<int>(std::floor(std::log2(std::max(1, std::max(width, height)))));
}

namespace {
std::vector<ImageData> chain(const ImageData& base, bool srgb, MipPath path) {
    std::vector<ImageData> levels;
    levels.reserve(static_cast<std::size_t>(mip_level_count(base.width, base.height) - 1));
    const ImageData* previous = &base;
    for (int level = 1; level < mip_level_count(base.width, base.height); ++level) {
        levels.push_back(half(*previous, srgb, path));
        previous = &levels.back();
    }
    return levels;
}
}  // namespace

bool mip_path_available(MipPath path) {
    switch (path) {
        case MipPath::automatic:
        case MipPath::tables:
        case MipPath::generic: return true;
#if defined(__SSE2__)
        case MipPath::sse2: return true;
        case MipPath::avx2: return cpu_has_avx2();
#else
        case MipPath::sse2:
        case MipPath::avx2: return false;
#endif
    }
    return false;
}

std::vector<ImageData> build_mip_chain(const ImageData& base, bool srgb, MipPath path) {
    // The widest path the CPU runs, for `automatic` and for a path it lacks.
    const MipPath widest = mip_path_available(MipPath::avx2)   ? MipPath::avx2
                           : mip_path_available(MipPath::sse2) ? MipPath::sse2
                                                               : MipPath::tables;
    if (path == MipPath::automatic || !mip_path_available(path)) path = widest;
    return chain(base, srgb, path);
}

std::vector<ImageData> build_mip_chain(const ImageData& base, bool srgb) {
    return build_mip_chain(base, srgb, MipPath::automatic);
}

std::vector<ImageData> build_mip_chain_generic(const ImageData& base, bool srgb) { return chain(base, srgb, MipPath::generic); }

}  // namespace eclat
