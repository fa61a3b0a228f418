#include "assets/mipmaps_avx2.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>

#include <cstddef>
#include <cstring>

namespace eclat::mip_detail {

namespace {

#define ECLAT_AVX2 __attribute__((target("avx2")))

// The bytes of two output texels' four source texels in one row (s0 s1 s2 s3, 16 bytes) as the
// indices of two vectors of two texels each: first (s0, s2), then (s1, s3), so that lane by lane
// the sums pair the texels the generic loop pairs.
ECLAT_AVX2 inline void split_pair(__m128i bytes, __m256i& first, __m256i& second) {
    const __m128i order = _mm_setr_epi8(0, 1, 2, 3, 8, 9, 10, 11, 4, 5, 6, 7, 12, 13, 14, 15);
    const __m128i sorted = _mm_shuffle_epi8(bytes, order);
    first = _mm256_cvtepu8_epi32(sorted);
    second = _mm256_cvtepu8_epi32(_mm_srli_si128(sorted, 8));
}

// The unit bytes of eight components, each mean ((a0 + a1) + b0) + b1 scaled by 0.25 (the sums
// of the generic loop, in its order), rounded as the SSE2 path rounds: ⌊x + ½⌋. For sRGB the
// means and their buckets go to `mean` and `bucket` (8 each) for encode_rgb.
ECLAT_AVX2 inline __m256i mean_bytes(__m256 a0, __m256 a1, __m256 b0, __m256 b1, float* mean, std::int32_t* bucket) {
    const __m256 m = _mm256_mul_ps(_mm256_set1_ps(0.25f), _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(a0, a1), b0), b1));
    const __m256 x = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(m, _mm256_setzero_ps()), _mm256_set1_ps(1.0f)),
                                   _mm256_set1_ps(255.0f));
    const __m256i whole = _mm256_cvttps_epi32(x);
    const __m256 frac = _mm256_sub_ps(x, _mm256_cvtepi32_ps(whole));
    if (mean) {
        _mm256_store_ps(mean, m);
        _mm256_store_si256(reinterpret_cast<__m256i*>(bucket),
                           _mm256_cvttps_epi32(_mm256_mul_ps(m, _mm256_set1_ps(static_cast<float>(kSrgbBuckets)))));
    }
    // A true comparison is −1: subtracting it adds one.
    return _mm256_sub_epi32(whole, _mm256_castps_si256(_mm256_cmp_ps(frac, _mm256_set1_ps(0.5f), _CMP_GE_OQ)));
}

// Two output texels from 16 bytes of each source row: linear data as i / 255.0f (divps rounds
// as the scalar division does); sRGB through one gather per vector from the 512-entry table
// (measured faster than scalar loads into a chunk of floats read back as vectors: 11.5 against
// 14.6 ms for the 2048² chain), its means and buckets to `mean` and `bucket`.
ECLAT_AVX2 inline __m256i pair_bytes(__m128i row0, __m128i row1, const U8MipTables& tables, float* mean, std::int32_t* bucket) {
    __m256i a0, a1, b0, b1;
    split_pair(row0, a0, a1);
    split_pair(row1, b0, b1);
    if (mean) {
        // Alpha lanes index the second half of the table, the unit decode.
        const __m256i alpha = _mm256_setr_epi32(0, 0, 0, 256, 0, 0, 0, 256);
        return mean_bytes(_mm256_i32gather_ps(tables.decode, _mm256_add_epi32(a0, alpha), 4),
                          _mm256_i32gather_ps(tables.decode, _mm256_add_epi32(a1, alpha), 4),
                          _mm256_i32gather_ps(tables.decode, _mm256_add_epi32(b0, alpha), 4),
                          _mm256_i32gather_ps(tables.decode, _mm256_add_epi32(b1, alpha), 4), mean, bucket);
    }
    const __m256 divisor = _mm256_set1_ps(255.0f);
    return mean_bytes(_mm256_div_ps(_mm256_cvtepi32_ps(a0), divisor), _mm256_div_ps(_mm256_cvtepi32_ps(a1), divisor),
                      _mm256_div_ps(_mm256_cvtepi32_ps(b0), divisor), _mm256_div_ps(_mm256_cvtepi32_ps(b1), divisor), nullptr,
                      nullptr);
}

// Overwrites the RGB bytes of `texels` texels already stored with their unit bytes by the
// bucketed one-comparison sRGB encode (mipmaps.cpp, srgb_encode_tables); mean and bucket hold
// 4 components a texel, as the output does. Scalar look-ups written straight to the output:
// gathers (bucket, then threshold) measured slower on Zen 4 (2048² chain 13.0 against 11.4 ms),
// and so did blending the scalar results back into a vector (10.9 against 10.5 ms).
inline void encode_rgb(std::uint8_t* out, const float* mean, const std::int32_t* bucket, int texels, const U8MipTables& tables) {
    for (int i = 0; i < 4 * texels; i += 4)
        for (int k = i; k < i + 3; ++k) {
            const unsigned start = tables.below[bucket[k]];
            out[k] = static_cast<std::uint8_t>(start + (tables.thresholds[start] <= mean[k] ? 1u : 0u));
        }
}

// Eight int32 bytes per vector, texels (0, 1), (2, 3), (4, 5), (6, 7), as 32 bytes in order.
ECLAT_AVX2 inline __m256i pack_eight_texels(__m256i t01, __m256i t23, __m256i t45, __m256i t67) {
    // Per 128-bit lane the packs keep order: lane 0 ends up texels 0 2 4 6, lane 1 texels 1 3 5 7.
    const __m256i bytes = _mm256_packus_epi16(_mm256_packs_epi32(t01, t23), _mm256_packs_epi32(t45, t67));
    return _mm256_permutevar8x32_epi32(bytes, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
}

// The first `texels` (1 or 2) texels of one pair_bytes result.
ECLAT_AVX2 inline void store_pair(std::uint8_t* out, __m256i t01, int texels) {
    const __m256i bytes = _mm256_packus_epi16(_mm256_packs_epi32(t01, t01), _mm256_packs_epi32(t01, t01));
    const std::uint32_t first = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm256_castsi256_si128(bytes)));
    std::memcpy(out, &first, 4);
    if (texels == 2) {
        const std::uint32_t second = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm256_extracti128_si256(bytes, 1)));
        std::memcpy(out + 4, &second, 4);
    }
}

ECLAT_AVX2 inline __m128i load16(const std::uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); }

}  // namespace

// No edge clamping, as half_u8_sse2: with src at least 2×2, odd sizes simply leave the last row
// or column unread. Eight output texels a step, then pairs, then a last texel whose source is
// read as 8 bytes (the missing pair's half decodes zeros and is not stored).
ECLAT_AVX2 void half_u8_avx2(const ImageData& src, ImageData& dst, bool srgb, const U8MipTables& tables) {
    const std::size_t src_row = static_cast<std::size_t>(src.width) * 4;
    for (int y = 0; y < dst.height; ++y) {
        const std::uint8_t* r0 = src.pixels.data() + static_cast<std::size_t>(2 * y) * src_row;
        const std::uint8_t* r1 = r0 + src_row;
        std::uint8_t* out = dst.pixels.data() + static_cast<std::size_t>(y) * dst.width * 4;
        // sRGB means and buckets of eight texels, 4 components each; null for linear data.
        alignas(32) float mean_store[32];
        alignas(32) std::int32_t bucket_store[32];
        float* mean = srgb ? mean_store : nullptr;
        std::int32_t* bucket = srgb ? bucket_store : nullptr;
        const auto at = [](auto* p, int offset) { return p ? p + offset : nullptr; };
        int x = 0;
        for (; x + 8 <= dst.width; x += 8, r0 += 64, r1 += 64, out += 32) {
            const __m256i t01 = pair_bytes(load16(r0), load16(r1), tables, mean, bucket);
            const __m256i t23 = pair_bytes(load16(r0 + 16), load16(r1 + 16), tables, at(mean, 8), at(bucket, 8));
            const __m256i t45 = pair_bytes(load16(r0 + 32), load16(r1 + 32), tables, at(mean, 16), at(bucket, 16));
            const __m256i t67 = pair_bytes(load16(r0 + 48), load16(r1 + 48), tables, at(mean, 24), at(bucket, 24));
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), pack_eight_texels(t01, t23, t45, t67));
            if (srgb) encode_rgb(out, mean, bucket, 8, tables);
        }
        for (; x + 2 <= dst.width; x += 2, r0 += 16, r1 += 16, out += 8) {
            store_pair(out, pair_bytes(load16(r0), load16(r1), tables, mean, bucket), 2);
            if (srgb) encode_rgb(out, mean, bucket, 2, tables);
        }
        if (x < dst.width) {
            const __m128i a = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(r0));
            const __m128i b = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(r1));
            store_pair(out, pair_bytes(a, b, tables, mean, bucket), 1);
            if (srgb) encode_rgb(out, mean, bucket, 1, tables);
        }
    }
}

}  // namespace eclat::mip_detail
#endif
