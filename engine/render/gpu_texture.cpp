#include "render/gpu_texture.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <future>
#include <thread>
#include <vector>

#include "assets/mipmaps.hpp"

namespace eclat {

const std::vector<ImageData>* prebuilt_mips(const ImageData& image, ColorSpace space) {
    const bool srgb = space == ColorSpace::srgb && image.type == PixelType::u8;
    return !image.mips.empty() && image.mips_srgb == srgb ? &image.mips : nullptr;
}

GlTexture upload_texture(const ImageData& image, ColorSpace space, const SamplerSettings& sampler) {
    if (!sampler.mipmaps) return upload_texture(image, std::vector<ImageData>{}, space, sampler);
    if (const std::vector<ImageData>* mips = prebuilt_mips(image, space)) return upload_texture(image, *mips, space, sampler);
    bool srgb = space == ColorSpace::srgb && image.type == PixelType::u8;
    return upload_texture(image, sampler.mipmaps ? build_mip_chain(image, srgb) : std::vector<ImageData>{}, space, sampler);
}

GlTexture upload_texture(const ImageData& image, const std::vector<ImageData>& mips, ColorSpace space,
                         const SamplerSettings& sampler) {
    GLenum internal = GL_RGBA8;
    GLenum type = GL_UNSIGNED_BYTE;
    switch (image.type) {
        case PixelType::u8: internal = space == ColorSpace::srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8; break;
        case PixelType::u16:
            internal = GL_RGBA16;
            type = GL_UNSIGNED_SHORT;
            break;
        case PixelType::f32:
            internal = GL_RGBA32F;
            type = GL_FLOAT;
            break;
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
        min_filter = (min_filter == GL_NEAREST_MIPMAP_NEAREST || min_filter == GL_NEAREST_MIPMAP_LINEAR) ? GL_NEAREST : GL_LINEAR;
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min_filter));
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(sampler.mag_filter));
    return texture;
}

std::size_t texture_bytes(const ImageData& image, bool mipmaps) {
    const std::size_t texel = 4 * image.component_bytes();
    std::size_t total = 0;
    int w = image.width, h = image.height;
    const int levels = mipmaps ? mip_level_count(w, h) : 1;
    for (int level = 0; level < levels; ++level) {
        total += static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * texel;
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
    }
    return total;
}

void upload_textures(const std::vector<TextureUpload>& textures, unsigned ahead,
                     const std::function<void(std::size_t, GlTexture)>& uploaded) {
    if (ahead == 0) ahead = std::max(1u, std::thread::hardware_concurrency());
    // Textures [done, started) in order: an invalid future for one that builds no chain here.
    std::deque<std::future<std::vector<ImageData>>> chains;
    std::size_t started = 0;
    auto builds_here = [&](const TextureUpload& t) { return t.sampler.mipmaps && !prebuilt_mips(*t.image, t.space); };
    auto start_next = [&] {
        const TextureUpload& t = textures[started++];
        const bool srgb = t.space == ColorSpace::srgb && t.image->type == PixelType::u8;
        if (!builds_here(t)) {
            chains.emplace_back();
            return;
        }
        chains.push_back(std::async(std::launch::async, [image = t.image, srgb] { return build_mip_chain(*image, srgb); }));
    };
    // `ahead` counts chains being built here; a prebuilt or chainless texture takes no place.
    std::size_t building = 0;
    auto fill = [&] {
        while (started < textures.size() && building < ahead) {
            if (builds_here(textures[started])) ++building;
            start_next();
        }
    };
    fill();
    for (std::size_t i = 0; i < textures.size(); ++i) {
        const TextureUpload& t = textures[i];
        std::future<std::vector<ImageData>> chain = std::move(chains.front());
        chains.pop_front();
        std::vector<ImageData> mips;
        if (chain.valid()) {
            mips = chain.get();
            --building;
        }
        const std::vector<ImageData>* prebuilt = t.sampler.mipmaps ? prebuilt_mips(*t.image, t.space) : nullptr;
        GlTexture texture = upload_texture(*t.image, prebuilt ? *prebuilt : mips, t.space, t.sampler);
        for (ImageData& level : mips) release_buffer(level.pixels);  // GL has its copy
        mips.clear();
        uploaded(i, std::move(texture));
        fill();
    }
}

void EarlyTextures::add(const ImageData& image, bool srgb, bool mipmaps, std::uint64_t id) {
    textures_.insert_or_assign({id, srgb, mipmaps}, upload_texture(image, srgb ? ColorSpace::srgb : ColorSpace::linear,
                                                                   map_sampler_settings(mipmaps)));
}

std::optional<GlTexture> EarlyTextures::take(const ImageData& image, bool srgb, bool mipmaps) {
    if (image.upload_id == 0) return std::nullopt;
    auto found = textures_.find({image.upload_id, srgb, mipmaps});
    if (found == textures_.end()) return std::nullopt;
    GlTexture texture = std::move(found->second);
    textures_.erase(found);
    ++taken_;
    return texture;
}

}  // namespace eclat
