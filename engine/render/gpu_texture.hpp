#pragma once
// Material textures on the GPU: sRGB or linear internal format, full mip chain, sampler state.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "assets/buffer_memory.hpp"  // release_buffer(), for what upload_textures() callers free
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

// What a material map's texture is uploaded with (GpuScene): the default settings, and its
// mip chain only when a sampler of the map reads mipmaps (TextureSlot::mipmaps); the sampler
// object, not these, decides how it is sampled.
inline SamplerSettings map_sampler_settings(bool mipmaps) {
    SamplerSettings s;
    s.mipmaps = mipmaps;
    if (!mipmaps) s.min_filter = GL_LINEAR;
    return s;
}

// sRGB applies to 8-bit images only (16-bit and float data are linear by nature).
GlTexture upload_texture(const ImageData& image, ColorSpace space, const SamplerSettings& sampler);
// The same with the mip chain already built (build_mip_chain), e.g. on other threads.
GlTexture upload_texture(const ImageData& image, const std::vector<ImageData>& mips, ColorSpace space,
                         const SamplerSettings& sampler);

// What upload_texture(image, ...) stores on the GPU: level 0 and, with `mipmaps`, every level
// below it, RGBA in the image's component type.
std::size_t texture_bytes(const ImageData& image, bool mipmaps);

struct TextureUpload {
    const ImageData* image = nullptr;
    ColorSpace space = ColorSpace::srgb;
    SamplerSettings sampler;
};

// The chain the load built with `image` (ImageData::mips) when it is the one upload_texture
// would build for `space`, else null.
const std::vector<ImageData>* prebuilt_mips(const ImageData& image, ColorSpace space);

// Uploads `textures` in order on the calling thread (the one whose GL context is current).
// A texture whose image carries its chain (prebuilt_mips) sends it; other mip chains are built on worker threads at most `ahead` textures before their upload (0 = one
// per hardware thread), so no more than `ahead` chains exist at once, and each chain is freed
// as soon as its texture is complete. `uploaded(i, texture)` then runs on the calling thread,
// before any further chain is started: the place to free texture i's image once no later
// texture reads it. That keeps a scene's CPU bytes falling while its GPU bytes rise, instead of
// holding every image and every chain until the last upload.
void upload_textures(const std::vector<TextureUpload>& textures, unsigned ahead,
                     const std::function<void(std::size_t, GlTexture)>& uploaded);

// Textures uploaded while their scene was still loading (assets/image_handoff.hpp), by
// (ImageData::upload_id, sRGB, with its chain): GpuScene::upload() adopts those its scene's
// maps match and frees the rest, so a texture is the one the upload would have made, sooner.
class EarlyTextures {
public:
    // Uploads `image` as GpuScene::upload() uploads a map's texture: upload_texture with the
    // default sampler settings, `mipmaps` as the maps sampling it read mipmaps.
    void add(const ImageData& image, bool srgb, bool mipmaps, std::uint64_t id);
    // That texture for `image`, if one was added; it leaves the pool.
    std::optional<GlTexture> take(const ImageData& image, bool srgb, bool mipmaps);
    void clear() { textures_.clear(); }
    std::size_t size() const { return textures_.size(); }
    // How many take() found, since this pool was made.
    std::size_t taken() const { return taken_; }

private:
    std::size_t taken_ = 0;
    std::map<std::tuple<std::uint64_t, bool, bool>, GlTexture> textures_;
};

}  // namespace eclat
