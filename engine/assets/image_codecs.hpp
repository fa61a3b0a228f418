#pragma once
// The image codecs behind image.hpp (internal to engine/assets): PNG through libspng and JPEG
// through TurboJPEG on the hot path, everything else (EXR, TIFF, HDR, CMYK JPEG, ...) through
// OpenImageIO. Each decoder calls check_image_size() before it allocates any pixels.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace eclat {

// From assets/image.hpp, which includes nothing of ours (image.cpp includes this file).
struct ImageData;
enum class PixelType;

// Refuses (Error naming `name`) an empty image, one with an edge above the limit image_edge, or
// one whose RGBA decode, at `component_bytes` per component, would exceed image_bytes
// (core/limits.hpp).
void check_image_size(const std::string& name, int width, int height, std::size_t component_bytes);

bool has_png_signature(const std::uint8_t* data, std::size_t size);
bool has_jpeg_signature(const std::uint8_t* data, std::size_t size);

ImageData decode_png(const std::uint8_t* data, std::size_t size, const std::string& name);
// Empty when TurboJPEG does not take the file (CMYK/YCCK, or a header it cannot parse, such as
// 12-bit or lossless JPEG): the caller hands it to OpenImageIO, which reads more kinds.
std::optional<ImageData> decode_jpeg(const std::uint8_t* data, std::size_t size, const std::string& name);
// Their headers alone, after the same checks (`pixels` stays empty), so `eclat check` needs no
// OpenImageIO for PNG and JPEG; read_jpeg_header is empty where decode_jpeg would be.
ImageData read_png_header(const std::uint8_t* data, std::size_t size, const std::string& name);
std::optional<ImageData> read_jpeg_header(const std::uint8_t* data, std::size_t size, const std::string& name);

// Encoded files in memory, ready for write_atomically().
std::string encode_png_rgba8(const std::string& name, int width, int height, const std::uint8_t* rgba);
std::string encode_jpeg_rgba8(const std::string& name, int width, int height, const std::uint8_t* rgba);

// OpenImageIO, through its module (oiio_module.hpp), loaded by the first of these calls: decodes a file, or encoded bytes (`name`'s extension picks the decoder).
ImageData oiio_decode_file(const std::string& name);
// The header alone (size, channels, pixel type) after the same checks; `pixels` stays empty.
ImageData oiio_read_header(const std::string& name);
ImageData oiio_decode_memory(const std::uint8_t* data, std::size_t size, const std::string& name);
// Writes RGBA (u8 or f32 components) in the format `path`'s extension names, atomically.
void oiio_save(const std::filesystem::path& path, int width, int height, PixelType type, const void* data);

}  // namespace eclat
