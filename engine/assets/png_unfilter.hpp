#pragma once
// PNG's row filters undone (filter method 0: None, Sub, Up, Avg, Paeth) for 8-bit RGB and RGBA,
// the only formats assets/png_inflate takes. Internal to engine/assets (png_inflate.cpp); the
// generic entry point is here so tests and benchmarks can hold the vectorised one to it.
#include <cstddef>
#include <cstdint>

namespace eclat {

// Unfilters one row of `stride` bytes of `bpp`-byte pixels (bpp 3 or 4) with PNG filter
// `filter`: reads the filtered bytes at `src`, writes the row at `dst`, which is `src` itself,
// any address before it (the row moves down as it is undone: a caller closing up the filter
// bytes needs no second pass) or memory apart from it; `prior` is the unfiltered row above
// (apart from `dst`'s bytes), nullptr for the first row (PNG's row of zeros). False, `dst` untouched, for a filter
// type other than 0-4. With SSE2: each filter vectorised (Up 16 bytes at a time, Sub as a
// prefix sum over pixels, Avg and Paeth a pixel at a time without branches); the same bytes as
// unfilter_png_row_generic, which the build uses without SSE2.
bool unfilter_png_row(int filter, const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior, std::size_t stride,
                      std::size_t bpp);

// The byte loop of PNG's specification (the reference), same contract.
bool unfilter_png_row_generic(int filter, const std::uint8_t* src, std::uint8_t* dst, const std::uint8_t* prior,
                              std::size_t stride, std::size_t bpp);

}  // namespace eclat
