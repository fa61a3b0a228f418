#pragma once
// Material textures on the GPU: sRGB or linear internal format, full mip chain, sampler state.
#include <vector>

#include "assets/image.hpp"
#include "render/gl_object.hpp"

namespace eclat {

enum class ColorSpace { srgb, linear };

struct SamplerSettings {
    GLenum wrap_s = GL_REPEAT;
    GLenum wrap_t = GL_REPEAT;
    GLenum min_filter = GL_LINEAR_MIPMAP_LINEAR;
    GLenum mag_filter = GL_LINEAR;
    bool mipmaps = true;
};

// sRGB applies to 8-bit images only (16-bit and float data are linear by nature).
GlTexture upload_texture(const ImageData& image, ColorSpace space, const SamplerSettings& sampler);
// The same with the mip chain already built (build_mip_chain), e.g. on other threads.
GlTexture upload_texture(const ImageData& image, const std::vector<ImageData>& mips, ColorSpace space,
                         const SamplerSettings& sampler);

}  // namespace eclat
