#pragma once
// Images decoded into tightly packed RGBA rows, top row first (glTF's UV (0,0) is the image's
// top-left, so nothing is flipped on upload). PNG goes through libspng and JPEG through
// TurboJPEG (the start-up hot path); other formats through OpenImageIO.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "assets/byte_buffer.hpp"

namespace eclat {

enum class PixelType { u8, u16, f32 };

struct ImageData {
    int width = 0;
    int height = 0;
    int source_channels = 0;  // channels in the file (RGBA expansion below is ours)
    PixelType type = PixelType::u8;
    // width*height*4 components of `type`, RGBA. A ByteBuffer: a decoder writes every byte, so
    // none is zeroed first.
    ByteBuffer pixels;
    // Levels 1..n of its mip chain (build_mip_chain) when the load built them next to the
    // decode (SceneLoadOptions::build_mip_chains), averaged as sRGB when `mips_srgb`; empty
    // otherwise. An upload in the same colour space sends them instead of building its own.
    std::vector<ImageData> mips;
    bool mips_srgb = false;
    // Nonzero once a consumer took these pixels (and chain) through an ImageHandoff while the
    // load was still running, e.g. uploaded them as a texture in the chain's colour space; the
    // scene's upload then finds that texture by this id. Whoever changes the pixels resets it.
    std::uint64_t upload_id = 0;

    std::size_t component_bytes() const { return type == PixelType::u8 ? 1 : type == PixelType::u16 ? 2 : 4; }
};

// Decodes `path` to RGBA (grey → RGB replicated, missing alpha = 1). 8-bit files stay u8,
// 16-bit stay u16, float/half become f32. Throws Error naming the file on any failure.
ImageData load_image(const std::filesystem::path& path);
// The same from encoded bytes (a glTF data: URI or bufferView). PNG and JPEG are recognised by
// their magic bytes; for other formats `name`'s extension picks the decoder. `name` names the
// image in errors.
ImageData load_image_from_memory(const std::vector<std::uint8_t>& bytes, const std::string& name);
// What decoding `path` would give, from its header alone (eclat check): size, channels and
// pixel type, after the same checks; `pixels` stays empty. Throws Error as load_image does.
ImageData load_image_header(const std::filesystem::path& path);
// The same for encoded bytes (a glTF data: URI or bufferView); PNG and JPEG from their headers,
// other formats (through OpenImageIO) decoded, as OpenImageIO reads no header from memory.
ImageData load_image_header_from_memory(const std::vector<std::uint8_t>& bytes, const std::string& name);

// Writes RGBA8 (`.png`, `.jpg`) or float RGBA (`.exr`) atomically: a failed write leaves no file.
void save_image_rgba8(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba);
void save_image_rgba_f32(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgba);

}  // namespace eclat
