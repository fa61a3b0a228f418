#include "assets/image.hpp"
#include "assets/image_codecs.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"

namespace eclat {

void check_image_size(const std::string& name, int width, int height, std::size_t component_bytes) {
    if (width <= 0 || height <= 0)
        throw Error({name}, "image size " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
    const std::uint64_t max_edge = limit(Limit::image_edge);
    if (static_cast<std::uint64_t>(width) > max_edge || static_cast<std::uint64_t>(height) > max_edge)
        throw Error({name}, "image size " + std::to_string(width) + "x" + std::to_string(height) + " is larger than " +
                                limit_text(Limit::image_edge));
    // Bounded before anything is allocated: a 600-byte PNG header can claim 16384² × 16 bits.
    const std::size_t decoded = static_cast<std::size_t>(width) * height * 4 * component_bytes;
    if (decoded > limit(Limit::image_bytes))
        throw Error({name}, "image " + std::to_string(width) + "x" + std::to_string(height) + " would decode to " +
                                over_limit(Limit::image_bytes, decoded));
}

}  // namespace eclat
