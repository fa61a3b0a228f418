#include "assets/png_unfilter.hpp"

#include <cstdlib>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace eclat {

namespace {
int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

#if defined(__SSE2__)
__m128i load4(const std::uint8_t* p) {
    std::int32_t v;
    std::memcpy(&v, p, 4);
    return _mm_cvtsi32_si128(v);
}

void store4(std::uint8_t* p, __m128i v) {
    const std::int32_t x = _mm_cvtsi128_si32(v);
    std::memcpy(p, &x, 4);
}

// A row's last 3-byte pixel: the byte after it may lie past the row. Its bytes are put together
// in a register, as a memcpy of 3 bytes into an integer goes through the stack and the
// integer's reload waits on those stores (measured: 3-5 times slower a pixel).
__m128i load3(const std::uint8_t* p) {
    return _mm_cvtsi32_si128(
        static_cast<std::int32_t>(std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16)));
}

void store3(std::uint8_t* p, __m128i v) {
    const auto x = static_cast<std::uint32_t>(_mm_cvtsi128_si32(v));
    p[0] = static_cast<std::uint8_t>(x);
    p[1] = static_cast<std::uint8_t>(x >> 8);
    p[2] = static_cast<std::uint8_t>(x >> 16);
}

// The filters that need the pixel to the left unfiltered go a pixel at a time: `step(x, b)`
// gets the filtered pixel and the one above (zero without `kPrior`) in the low lanes and gives
// the unfiltered pixel, keeping what it needs of the pixel before. A 3-byte pixel but the last
// is loaded, and stored, as 4 bytes (one load, one store, where byte by byte they were eight
// instructions): the 4th byte, the next pixel's first, goes through `step` in a lane of its
// own, whose result is dropped, and is stored back as it was read, as in place it is a source
// byte not yet read (moving down, or apart, the next pixel's store overwrites it). In place,
// each store so covers the next pixel's first byte, so the next pixel is loaded before it: a
// load after it would wait for the store to reach the cache (a failed store-to-load forward,
// measured: 2048² RGB decoded in place 50 % slower than the scalar loop). Every store goes to
// bytes whose source (at or after them) has been loaded already, as `dst` is at or before `src`.
template <std::size_t Bpp, bool kPrior, class Step>
void each_pixel(const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior, std::size_t stride, Step step) {
    const __m128i zero = _mm_setzero_si128();
    std::size_t i = 0;
    if constexpr (Bpp == 3) {
        const __m128i fourth = _mm_cvtsi32_si128(static_cast<std::int32_t>(0xff000000u));
        __m128i x = stride > 3 ? load4(src) : load3(src);
        for (; i + 3 < stride; i += 3) {
            const __m128i next = i + 6 < stride ? load4(src + i + 3) : load3(src + i + 3);
            const __m128i out = step(x, kPrior ? load4(prior + i) : zero);
            store4(dst + i, _mm_or_si128(_mm_andnot_si128(fourth, out), _mm_and_si128(fourth, x)));
            x = next;
        }
        store3(dst + i, step(x, kPrior ? load3(prior + i) : zero));
    } else {
        for (; i < stride; i += 4) store4(dst + i, step(load4(src + i), kPrior ? load4(prior + i) : zero));
    }
}

void up_sse2(const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior, std::size_t stride) {
    std::size_t i = 0;
    for (; i + 16 <= stride; i += 16) {
        const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i));
        const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(prior + i));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm_add_epi8(x, b));
    }
    for (; i < stride; ++i) dst[i] = static_cast<std::uint8_t>(src[i] + prior[i]);
}

// Four RGBA pixels at a time: the running sum over pixels in two shifted adds (log2 4), plus
// the block before's last pixel in every lane.
void sub4_sse2(const std::uint8_t* src, std::uint8_t* dst, std::size_t stride) {
    __m128i carry = _mm_setzero_si128();
    std::size_t i = 0;
    for (; i + 16 <= stride; i += 16) {
        __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i));
        x = _mm_add_epi8(x, _mm_slli_si128(x, 4));
        x = _mm_add_epi8(x, _mm_slli_si128(x, 8));
        x = _mm_add_epi8(x, carry);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), x);
        carry = _mm_shuffle_epi32(x, 0xff);
    }
    for (; i < stride; i += 4) {
        carry = _mm_add_epi8(load4(src + i), carry);
        store4(dst + i, carry);
    }
}

void sub3_sse2(const std::uint8_t* src, std::uint8_t* dst, std::size_t stride) {
    __m128i a = _mm_setzero_si128();
    each_pixel<3, false>(src, dst, nullptr, stride, [&](__m128i x, __m128i) { return a = _mm_add_epi8(x, a); });
}

// Avg: x + ⌊(a + b) / 2⌋. pavgb rounds up, but on complements it rounds down:
// ~pavgb(~a, ~b) = ⌊(a + b) / 2⌋. Keeping the left pixel complemented, na = ~a, the next one is
// ~(x + ⌊(a + b) / 2⌋) = pavgb(na, ~b) − x (as ~v = −v − 1 modulo 256): two operations a pixel
// on the chain from one pixel to the next, where the plain form has four. The first row's
// "above" is zero (kPrior false).
template <std::size_t Bpp, bool kPrior>
void avg_sse2(const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior, std::size_t stride) {
    const __m128i ones = _mm_set1_epi8(-1);
    __m128i na = ones;
    each_pixel<Bpp, kPrior>(src, dst, prior, stride, [&](__m128i x, __m128i b) {
        na = _mm_sub_epi8(_mm_avg_epu8(na, _mm_xor_si128(b, ones)), x);
        return _mm_xor_si128(na, ones);
    });
}

__m128i abs_epi16(__m128i v) { return _mm_max_epi16(v, _mm_sub_epi16(_mm_setzero_si128(), v)); }
__m128i select(__m128i mask, __m128i if_set, __m128i if_clear) {
    return _mm_or_si128(_mm_and_si128(mask, if_set), _mm_andnot_si128(mask, if_clear));
}

// Paeth in 16-bit lanes: with p = a + b − c, |p − a| = |b − c|, |p − b| = |a − c| and
// |p − c| = |(b − c) + (a − c)|; the predictor is a where its distance is the smallest, else b
// where b's is, else c: the specification's order of ties. The sum stays in 16-bit lanes,
// masked to a byte, for the next pixel's a.
template <std::size_t Bpp>
void paeth_sse2(const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior, std::size_t stride) {
    const __m128i zero = _mm_setzero_si128(), low_byte = _mm_set1_epi16(0xff);
    __m128i a = zero, c = zero;
    each_pixel<Bpp, true>(src, dst, prior, stride, [&](__m128i x8, __m128i b8) {
        const __m128i b = _mm_unpacklo_epi8(b8, zero);
        const __m128i to_a = _mm_sub_epi16(b, c), to_b = _mm_sub_epi16(a, c);
        const __m128i pa = abs_epi16(to_a), pb = abs_epi16(to_b), pc = abs_epi16(_mm_add_epi16(to_a, to_b));
        const __m128i smallest = _mm_min_epi16(pc, _mm_min_epi16(pa, pb));
        const __m128i nearest = select(_mm_cmpeq_epi16(smallest, pa), a, select(_mm_cmpeq_epi16(smallest, pb), b, c));
        a = _mm_and_si128(_mm_add_epi16(_mm_unpacklo_epi8(x8, zero), nearest), low_byte);
        c = b;
        return _mm_packus_epi16(a, a);
    });
}

template <std::size_t Bpp>
void unfilter_sse2(int filter, const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior, std::size_t stride) {
    switch (filter) {
        case 0:
            if (dst != src) std::memmove(dst, src, stride);
            break;
        case 1:
            if constexpr (Bpp == 4) sub4_sse2(src, dst, stride);
            else sub3_sse2(src, dst, stride);
            break;
        case 2:
            if (prior) up_sse2(src, dst, prior, stride);
            else if (dst != src) std::memmove(dst, src, stride);
            break;
        case 3:
            if (prior) avg_sse2<Bpp, true>(src, dst, prior, stride);
            else avg_sse2<Bpp, false>(src, dst, prior, stride);
            break;
        default:  // 4: on the first row Paeth predicts from the left alone (b = c = 0), as Sub
            if (!prior) unfilter_sse2<Bpp>(1, src, dst, prior, stride);
            else paeth_sse2<Bpp>(src, dst, prior, stride);
            break;
    }
}
#endif
}  // namespace

bool unfilter_png_row_generic(int filter, const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior,
                              std::size_t stride, std::size_t bpp) {
    // Each source byte is read before the byte it moves to is written, and a pixel's left
    // neighbour is read back from `dst`, where it is already unfiltered.
    switch (filter) {
        case 0:
            if (dst != src) std::memmove(dst, src, stride);
            return true;
        case 1:
            for (std::size_t i = 0; i < stride; ++i) dst[i] = static_cast<std::uint8_t>(src[i] + (i >= bpp ? dst[i - bpp] : 0));
            return true;
        case 2:
            for (std::size_t i = 0; i < stride; ++i) dst[i] = static_cast<std::uint8_t>(src[i] + (prior ? prior[i] : 0));
            return true;
        case 3:
            for (std::size_t i = 0; i < stride; ++i) {
                const int left = i >= bpp ? dst[i - bpp] : 0, up = prior ? prior[i] : 0;
                dst[i] = static_cast<std::uint8_t>(src[i] + ((left + up) >> 1));
            }
            return true;
        case 4:
            for (std::size_t i = 0; i < stride; ++i) {
                const int left = i >= bpp ? dst[i - bpp] : 0, up = prior ? prior[i] : 0;
                const int up_left = prior && i >= bpp ? prior[i - bpp] : 0;
                dst[i] = static_cast<std::uint8_t>(src[i] + paeth(left, up, up_left));
            }
            return true;
        default: return false;
    }
}

bool unfilter_png_row(int filter, const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior, std::size_t stride,
                      std::size_t bpp) {
#if defined(__SSE2__)
    if (filter >= 0 && filter <= 4 && (bpp == 3 || bpp == 4)) {
        if (bpp == 4) unfilter_sse2<4>(filter, src, dst, prior, stride);
        else unfilter_sse2<3>(filter, src, dst, prior, stride);
        return true;
    }
#endif
    return unfilter_png_row_generic(filter, src, dst, prior, stride, bpp);
}

}  // namespace eclat
