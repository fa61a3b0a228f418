#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "core/error.hpp"

namespace eclat {

void check_image_size(const std::string& name, int width, int height, std::size_t component_bytes) {
    if (width <= 0 || height <= 0 || width > kMaxImageDimension || height > kMaxImageDimension)
        throw Error({name}, "image size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
                                std::to_string(kMaxImageDimension));
    // Bounded before anything is allocated: a 600-byte PNG header can claim 16384² × 16 bits.
    const std::size_t decoded = static_cast<std::size_t>(width) * height * 4 * component_bytes;
    if (decoded > kMaxImageBytes)
        throw Error({name}, "image " + std::to_string(width) + "x" + std::to_string(height) + " would decode to " +
                                std::to_string(decoded >> 20) + " MiB, more than the " + std::to_string(kMaxImageBytes >> 20) +
                                " MiB an image may take");
}

}  // namespace eclat
