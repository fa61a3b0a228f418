#pragma once
// The AVX2 half-size box filter for 8-bit RGBA (mipmaps_avx2.cpp). That file alone is compiled
// for AVX2 (the build targets baseline x86-64); mipmaps.cpp calls it only where the CPU has it.
#include <cstdint>

#include "assets/image.hpp"

namespace eclat::mip_detail {

// mipmaps.cpp's tables, the ones its SSE2 and scalar paths read, so every path rounds alike.
struct U8MipTables {
    const float* decode;        // 512: sRGB decode of bytes 0..255, then i / 255.0f of bytes 0..255
    const float* thresholds;    // 256: linear value where sRGB byte b + 1 begins; [255] is +∞
    const std::uint8_t* below;  // kSrgbBuckets + 1: the count of thresholds below b / kSrgbBuckets
};

constexpr int kSrgbBuckets = 4096;

// One level down, the same bytes as build_mip_chain_generic's; needs src at least 2×2.
void half_u8_avx2(const ImageData& src, ImageData& dst, bool srgb, const U8MipTables& tables);

}  // namespace eclat::mip_detail
