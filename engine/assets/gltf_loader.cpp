// glTF 2.0 → GltfAsset, step by step: read and parse the JSON (gltf_source), confine the files
// it names (gltf_paths), check what tinygltf would trip over (gltf_guard), let tinygltf parse
// (gltf_model), then convert images (gltf_images, decoded in parallel), materials, meshes,
// nodes, skins and animations. Everything tinygltf hands
// over is checked before it is trusted, and every error names the file, the JSON pointer and,
// where the JSON text is at hand, line:col.
#include "assets/gltf_accessors.hpp"
#include "assets/gltf_animations.hpp"
#include "assets/gltf_asset.hpp"
#include "assets/gltf_guard.hpp"
#include "assets/gltf_images.hpp"
#include "assets/gltf_limits.hpp"
#include "assets/gltf_materials.hpp"
#include "assets/gltf_meshes.hpp"
#include "assets/gltf_model.hpp"
#include "assets/gltf_nodes.hpp"
#include "assets/gltf_paths.hpp"
#include "assets/gltf_spec_checks.hpp"
#include "core/error.hpp"

namespace eclat {

using namespace gltf_detail;

GltfAsset load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options) {
    GltfSource read = read_gltf_source(file);
    read.paths = options.paths ? *options.paths : PathPolicy::for_file(file);
    read.decode_images = options.decode_images;
    const GltfSource& source = read;
    check_named_paths(source);  // before anything the file names is opened
    check_count_limits(source);
    check_before_tinygltf(source);
    GltfAsset asset;
    // Declared before the decoder, so destroyed after it: a decode task may still read the
    // model's encoded image bytes.
    tinygltf::Model model;
    ImageDecoder images(source, options);
    images.start_external();  // external image files decode while tinygltf parses
    parse_model(source, model, asset);
    asset.file = file;
    GltfContext ctx{source, model, asset};
    check_extensions(ctx);
    check_spec_rules(ctx);
    validate_buffers(model, options.max_elements,
                     [&](const std::string& pointer, const std::string& message) { ctx.fail(pointer, message); });
    images.start(ctx);
    // Materials and meshes are converted while the images decode: on two cores this hides them
    // (and the tinygltf parse, which started after the external images) behind the decode
    // instead of adding them after it. Image errors still come first, as when the images were
    // decoded before anything else.
    PendingMeans pending;
    try {
        pending = convert_materials(ctx);
        convert_meshes(ctx);
    } catch (const Error&) {
        images.finish(asset);
        throw;
    }
    images.finish(asset);
    apply_texture_means(ctx, pending, images.means());
    convert_cameras_and_lights(ctx);
    convert_nodes(ctx);
    convert_skins(ctx);
    convert_animations(ctx);
    return asset;
}

}  // namespace eclat
