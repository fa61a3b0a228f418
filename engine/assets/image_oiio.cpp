// Images through OpenImageIO, which lives in a module (oiio_module.hpp): every format the
// PNG/JPEG hot path (image_png.cpp, image_jpeg.cpp) does not take, and the pixel reference the
// tests compare that hot path against. The checks on a header run here, in the process, before
// any pixel is allocated; the module decodes into the buffer allocated here.
#include <memory>

#include "assets/buffer_memory.hpp"
#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "assets/oiio_module.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"

namespace eclat {

namespace {
// The checks every image passes before a pixel is decoded, and what its header says: size,
// channels, the pixel type we keep (`pixels` stays empty). Shared by decode and header reads.
ImageData checked_header(const std::string& name, const oiio_module::ImageHeader& header) {
    const auto type = static_cast<PixelType>(header.type);
    const std::size_t component = type == PixelType::u8 ? 1 : type == PixelType::u16 ? 2 : 4;
    check_image_size(name, header.width, header.height, component);
    if (header.channels < 1) throw Error({name}, "image has no channels");
    ImageData image;
    image.width = header.width;
    image.height = header.height;
    image.source_channels = header.channels;
    image.type = type;
    return image;
}

struct Closer {
    const oiio_module::Api* api;
    void operator()(oiio_module::Reader* r) const { api->close(r); }
};
using ReaderPtr = std::unique_ptr<oiio_module::Reader, Closer>;

ReaderPtr open(const std::string& name, const std::uint8_t* data, std::size_t size, oiio_module::ImageHeader& header) {
    const oiio_module::Api& api = load_oiio_module(name);
    std::string error;
    ReaderPtr reader(api.open(name.c_str(), data, size, &header, &error), Closer{&api});
    if (!reader) throw Error({name}, error);
    return reader;
}

ImageData decode(const std::string& name, const std::uint8_t* data, std::size_t size) {
    oiio_module::ImageHeader header;
    ReaderPtr reader = open(name, data, size, header);
    ImageData image = checked_header(name, header);
    allocate_bytes(image.pixels, static_cast<std::size_t>(image.width) * image.height * 4 * image.component_bytes());
    std::string error;
    if (!reader.get_deleter().api->read_rgba(reader.get(), image.pixels.data(), &error)) throw Error({name}, error);
    return image;
}
}  // namespace

ImageData oiio_decode_file(const std::string& name) { return decode(name, nullptr, 0); }

ImageData oiio_read_header(const std::string& name) {
    // Opening reads the header only; no pixel is decoded here.
    oiio_module::ImageHeader header;
    ReaderPtr reader = open(name, nullptr, 0, header);
    return checked_header(name, header);
}

ImageData oiio_decode_memory(const std::uint8_t* data, std::size_t size, const std::string& name) {
    return decode(name, data, size);
}

void oiio_save(const std::filesystem::path& path, int width, int height, PixelType type, const void* data) {
    const oiio_module::Api& api = load_oiio_module(path.string());
    const std::string ext = lowercase_extension(path);
    const std::string format = ext.empty() ? std::string("png") : ext.substr(1);
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        std::string error;
        if (!api.save(tmp.c_str(), format.c_str(), width, height, type == PixelType::f32, data, &error))
            throw Error({path.string()}, error);
    });
}

}  // namespace eclat
