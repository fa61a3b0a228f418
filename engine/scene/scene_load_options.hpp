#pragma once
// How load_scene() reads: stop at the first error or collect them all, decode images or not.
#include <vector>

#include "core/error.hpp"

namespace eclat {

class ImageHandoff;  // assets/image_handoff.hpp

struct SceneLoadOptions {
    // Where to collect errors (eclat check): the load then goes on past a failing include,
    // material, entity, glTF file or image and records each error; null throws the first.
    std::vector<Error>* errors = nullptr;
    // false reads only each texture's header (size, channels, pixel type), to check it without
    // decoding; the scene's image slots then hold no pixels.
    bool decode_images = true;
    // Entities whose "mesh" names the same shape with the same parameters share one mesh (one
    // upload, and automatic instancing can merge their draws); false gives each its own copy.
    bool share_shapes = true;
    // Mip chains of glTF images built on their decode threads, right after each decode
    // (ImageData::mips), so an upload only sends them: for consumers that upload (render,
    // snapshot, contact sheet). Costs +33 % of those images' bytes until they are uploaded.
    bool build_mip_chains = false;
    // With build_mip_chains: each glTF image with its chain is offered here as soon as it is
    // decoded (GltfLoadOptions::handoff), so the consumer can upload it while the rest decode.
    ImageHandoff* handoff = nullptr;
};

// A load whose images go to the GPU next (eclat render, snapshot, contact-sheet).
inline SceneLoadOptions load_options_for_upload() {
    SceneLoadOptions options;
    options.build_mip_chains = true;
    return options;
}

}  // namespace eclat
