#include "assets/image.hpp"

#include <fstream>

#include "assets/image_codecs.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/limits.hpp"

namespace eclat {

namespace {
// PNG and JPEG, picked by their magic bytes whatever the name says, go through libspng and
// TurboJPEG; anything else, and JPEGs TurboJPEG declines, through OpenImageIO (its module,
// loaded only then).
std::optional<ImageData> decode_fast(const std::uint8_t* data, std::size_t size, const std::string& name) {
    if (has_png_signature(data, size)) return decode_png(data, size, name);
    if (has_jpeg_signature(data, size)) return decode_jpeg(data, size, name);
    return std::nullopt;
}

bool read_signature(const std::filesystem::path& path, std::uint8_t (&head)[8], std::size_t& got) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    in.read(reinterpret_cast<char*>(head), sizeof head);
    got = static_cast<std::size_t>(in.gcount());
    return true;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path, const std::string& name) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw Error({name}, "cannot read image: cannot open the file");
    const auto size = static_cast<std::size_t>(in.tellg());
    std::vector<std::uint8_t> bytes(size);
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
        throw Error({name}, "cannot read image: reading the file failed");
    return bytes;
}

void write_bytes(const std::filesystem::path& path, const std::string& encoded) {
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(encoded.data(), static_cast<std::streamsize>(encoded.size()));
        out.close();
        if (!out) throw Error({path.string()}, "write failed");
    });
}
}  // namespace

ImageData load_image(const std::filesystem::path& path) {
    std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error({name}, "image file not found");
    check_file_size(path);
    std::uint8_t head[8] = {};
    std::size_t got = 0;
    if (read_signature(path, head, got) && (has_png_signature(head, got) || has_jpeg_signature(head, got))) {
        const std::vector<std::uint8_t> bytes = read_bytes(path, name);
        if (auto image = decode_fast(bytes.data(), bytes.size(), name)) return std::move(*image);
    }
    return oiio_decode_file(name);
}

ImageData load_image_header(const std::filesystem::path& path) {
    std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error({name}, "image file not found");
    check_file_size(path);
    std::uint8_t head[8] = {};
    std::size_t got = 0;
    if (read_signature(path, head, got)) {
        if (has_png_signature(head, got)) {
            const std::vector<std::uint8_t> bytes = read_bytes(path, name);
            return read_png_header(bytes.data(), bytes.size(), name);
        }
        if (has_jpeg_signature(head, got)) {
            const std::vector<std::uint8_t> bytes = read_bytes(path, name);
            if (auto header = read_jpeg_header(bytes.data(), bytes.size(), name)) return std::move(*header);
        }
    }
    return oiio_read_header(name);
}

ImageData load_image_from_memory(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    if (bytes.empty()) throw Error({name}, "image data is empty");
    if (auto image = decode_fast(bytes.data(), bytes.size(), name)) return std::move(*image);
    return oiio_decode_memory(bytes.data(), bytes.size(), name);
}

ImageData load_image_header_from_memory(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    if (bytes.empty()) throw Error({name}, "image data is empty");
    if (has_png_signature(bytes.data(), bytes.size())) return read_png_header(bytes.data(), bytes.size(), name);
    if (has_jpeg_signature(bytes.data(), bytes.size()))
        if (auto header = read_jpeg_header(bytes.data(), bytes.size(), name)) return std::move(*header);
    ImageData image = oiio_decode_memory(bytes.data(), bytes.size(), name);
    image.pixels = {};  // the promise is a header: no pixels
    return image;
}

void save_image_rgba8(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba) {
    const std::string ext = lowercase_extension(path);
    if (ext.empty() || ext == ".png") return write_bytes(path, encode_png_rgba8(path.string(), width, height, rgba.data()));
    if (ext == ".jpg" || ext == ".jpeg") return write_bytes(path, encode_jpeg_rgba8(path.string(), width, height, rgba.data()));
    oiio_save(path, width, height, PixelType::u8, rgba.data());
}

void save_image_rgba_f32(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgba) {
    oiio_save(path, width, height, PixelType::f32, rgba.data());
}

}  // namespace eclat
