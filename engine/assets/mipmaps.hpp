#pragma once
// Mip chains built on the CPU. llvmpipe's glGenerateMipmap costs ~190 ms for one 512² texture
// (it renders each level through its blit path); a box filter here takes a few milliseconds.
// sRGB images are averaged in linear light, as the GPU would for an sRGB format.
#include <vector>

#include "assets/image.hpp"

namespace eclat {

// Levels 1..n (level 0 is `base` itself), each half the size of the one before (rounded down,
// at least 1), down to 1×1. Each texel is the mean of the 2×2 (or 2×1, 1×2) block below it;
// odd sizes clamp at the edge.
// 8-bit images take a vectorised path that gives the same bytes as the generic one: AVX2 where
// the CPU has it (chosen at run time: the build targets baseline x86-64), else SSE2.
std::vector<ImageData> build_mip_chain(const ImageData& base, bool srgb);

// The 8-bit paths by name, for tests and benchmarks that cover each one whatever this CPU would
// pick: `automatic` is build_mip_chain's choice, `tables` the scalar table loop (which also
// takes the 1-wide and 1-high levels of the vector paths), `generic` build_mip_chain_generic.
// A path the CPU lacks (mip_path_available false) becomes the automatic one.
enum class MipPath { automatic, avx2, sse2, tables, generic };
std::vector<ImageData> build_mip_chain(const ImageData& base, bool srgb, MipPath path);
bool mip_path_available(MipPath path);
// The same chain through the per-component loop for every pixel type (a switch, a division
// and a binary search per component): the reference build_mip_chain's 8-bit paths must equal
// byte for byte (tests, benchmarks).
std::vector<ImageData> build_mip_chain_generic(const ImageData& base, bool srgb);

int mip_level_count(int width, int height);

}  // namespace eclat
