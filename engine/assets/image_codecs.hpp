#pragma once
// The image codecs behind image.hpp (internal to engine/assets): PNG through libspng and JPEG
// through TurboJPEG on the hot path, everything else (EXR, TIFF, HDR, CMYK JPEG, ...) through
// OpenImageIO. Each decoder calls check_image_size() before it allocates any pixels.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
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
// A PNG decoded one row at a time into the caller's row (a golden compared as it decodes, with
// no buffer of the whole image): the rows decode_png gives, for 8-bit files that are not
// interlaced. The constructor reads the header with read_png_header's checks; errors throw
// Error naming `name`, as decode_png's do. `data` must outlive it.
class PngRows {
public:
    PngRows(const std::uint8_t* data, std::size_t size, const std::string& name);
    ~PngRows();
    PngRows(const PngRows&) = delete;
    PngRows& operator=(const PngRows&) = delete;
    // Size, source channels and pixel type, as read_png_header gives them.
    const ImageData& header() const { return *header_; }
    // Whether next_rgba8() may be called: 8 bits per channel and no interlacing (Adam7 passes
    // hand out partial rows out of order).
    bool rows_in_order() const { return rows_in_order_; }
    // Decodes the next row, top first, into `row` (width × 4 bytes: RGBA8, tRNS applied).
    void next_rgba8(std::uint8_t* row);
    // Instead of the rows, the whole image through assets/png_inflate.hpp when it takes the
    // file: `work` (plain_png_work_bytes() bytes) then starts with the RGBA8 image. False
    // otherwise, and next_rgba8() decodes the rows as ever.
    bool decode_plain(std::uint8_t* work);

private:
    struct Free {
        void operator()(struct spng_ctx* ctx) const;
    };
    std::unique_ptr<struct spng_ctx, Free> ctx_;
    std::string name_;
    std::unique_ptr<ImageData> header_;  // a pointer: ImageData is incomplete here
    const std::uint8_t* data_;
    std::size_t size_;
    bool rows_in_order_ = false;
    bool plain_ = false;  // libspng read every chunk before the image and found no tRNS
    bool started_ = false;
};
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
