#include "render/gpu_texture.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "assets/mipmaps.hpp"

namespace eclat {

GlTexture upload_texture(const ImageData& image, ColorSpace space, const SamplerSettings& sampler) {
    bool srgb = space == ColorSpace::srgb && image.type == PixelType::u8;
    return upload_texture(image, sampler.mipmaps ? build_mip_chain(image, srgb) : std::vector<ImageData>{}, space, sampler);
}

GlTexture upload_texture(const ImageData& image, const std::vector<ImageData>& mips, ColorSpace space,
                         const SamplerSettings& sampler) {
    GLenum internal = GL_RGBA8;
    GLenum type = GL_UNSIGNED_BYTE;
    switch (image.type) {
        case PixelType::u8: internal = space == ColorSpace::srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8; break;
        case PixelType::u16: internal = GL_RGBA16; type = GL_UNSIGNED_SHORT; break;
        case PixelType::f32: internal = GL_RGBA32F; type = GL_FLOAT; break;
    }
    const GLsizei levels = 1 + static_cast<GLsizei>(mips.size());

    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    GlTexture texture(name);
    glTextureStorage2D(name, levels, internal, image.width, image.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(name, 0, 0, 0, image.width, image.height, GL_RGBA, type, image.pixels.data());
    for (std::size_t i = 0; i < mips.size(); ++i)
        glTextureSubImage2D(name, static_cast<GLint>(i + 1), 0, 0, mips[i].width, mips[i].height, GL_RGBA, type,
                            mips[i].pixels.data());
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, static_cast<GLint>(sampler.wrap_s));
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, static_cast<GLint>(sampler.wrap_t));
    GLenum min_filter = sampler.min_filter;
    if (levels == 1 && (min_filter != GL_NEAREST && min_filter != GL_LINEAR))
        min_filter = (min_filter == GL_NEAREST_MIPMAP_NEAREST || min_filter == GL_NEAREST_MIPMAP_LINEAR) ? GL_NEAREST
                                                                                                        : GL_LINEAR;
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min_filter));
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(sampler.mag_filter));
    return texture;
}

}  // namespace eclat
