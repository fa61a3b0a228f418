// libeclat_oiio.so's entry point: the table assets/oiio_module.hpp describes.
#include "assets/oiio/oiio_parts.hpp"

namespace {
const eclat::oiio_module::Api kApi{eclat::oiio_module::kApiVersion, eclat::oiio_module::open_image,
                                   eclat::oiio_module::read_rgba,   eclat::oiio_module::close_image,
                                   eclat::oiio_module::save_image,  eclat::oiio_module::compare_images,
                                   eclat::oiio_module::draw_text,   eclat::oiio_module::bake_filmic,
                                   eclat::oiio_module::apply_filmic};
}  // namespace

extern "C" __attribute__((visibility("default"))) const eclat::oiio_module::Api* eclat_oiio_module_api(int api_version) {
    return api_version == eclat::oiio_module::kApiVersion ? &kApi : nullptr;
}
