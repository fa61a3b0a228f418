#pragma once
// The pixels of the plainest PNGs (8-bit RGB or RGBA, not interlaced, no tRNS: every golden
// eclat writes, most PNG textures) through libdeflate's whole-buffer inflate, about three times
// zlib's speed on our goldens (bench/README.md, "Session 10, golden"). Internal to
// engine/assets: decode_png and the golden comparison try it first. It accepts only files a
// PNG decoder has no choice about (every chunk's CRC right, only IHDR/PLTE/IDAT/IEND among
// critical chunks, one run of IDATs, a zlib stream that gives exactly the image's filtered rows,
// filter types 0-4), so where it answers, libspng gives the same bytes; anything else is left
// to libspng, which decides as before. Built without libdeflate (ECLAT_HAVE_LIBDEFLATE unset),
// it never answers.
#include <cstddef>
#include <cstdint>

namespace eclat {

// Whether this build has libdeflate (else inflate_plain_png always declines).
bool plain_png_inflate_available();

// The bytes inflate_plain_png works in for a `width` x `height` image: the filtered rows of an
// RGBA file (one filter byte per row more than its pixels).
std::size_t plain_png_work_bytes(int width, int height);

// Decodes the PNG `data` (`size` bytes), whose header libspng has read as `width` x `height`,
// in place in `work` (plain_png_work_bytes(width, height) bytes): its first width × height × 4
// bytes become the image, RGBA8, alpha 255 for RGB files. So a caller's buffer, already
// resident, is all the memory it touches. False, with `work` unspecified, where the file is
// not one it takes (above).
bool inflate_plain_png(const std::uint8_t* data, std::size_t size, int width, int height, std::uint8_t* work);

}  // namespace eclat
