#pragma once
// A glTF 2.0 file as Éclat uses it: meshes split into one MeshData per primitive, materials
// already mapped to Phong, decoded images, and the node tree with local transforms. Nothing in
// here points into tinygltf: the file is fully checked and converted when it loads.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "assets/animation_clip.hpp"
#include "assets/image.hpp"
#include "assets/material.hpp"
#include "assets/mesh.hpp"
#include "core/limits.hpp"
#include "core/path_policy.hpp"
#include "core/transform.hpp"

namespace eclat {

class ImageHandoff;  // assets/image_handoff.hpp

struct GltfPrimitive {
    std::uint32_t mesh_data = 0;  // index into GltfAsset::mesh_data
    int material = -1;            // index into GltfAsset::materials; -1 = the default material
};

struct GltfMesh {
    std::string name;
    std::vector<GltfPrimitive> primitives;
    std::vector<float> weights;  // default morph target weights (one per target; zeros unless given)
};

struct GltfCamera {
    std::string name;
    bool orthographic = false;
    float yfov = 0.8f;        // radians (perspective)
    float aspect = 0.0f;      // 0 = use the viewport's
    float znear = 0.05f;
    float zfar = 0.0f;        // 0 = infinite
    float xmag = 1.0f, ymag = 1.0f;  // orthographic half extents
};

// KHR_lights_punctual, in the file's photometric units (candela for point/spot, lux for
// directional); the scene layer converts to Phong intensity.
struct GltfLight {
    enum class Type { directional, point, spot };
    std::string name;
    Type type = Type::point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;  // 0 = infinite
    float inner_cone = 0.0f, outer_cone = 0.7853982f;
};

struct GltfNode {
    std::string name;
    Transform local;
    int parent = -1;
    std::vector<int> children;
    int mesh = -1, camera = -1, light = -1;
    std::vector<glm::mat4> instances;  // EXT_mesh_gpu_instancing: one local matrix per instance
    int skin = -1;                     // index into GltfAsset::skins
    std::vector<float> weights;        // morph weights overriding the mesh's (empty = the mesh's)
};

// A skin: joint i moves vertices by world(joints[i]) × inverse_bind[i] (glTF 2.0 "Skins").
struct GltfSkin {
    std::string name;
    std::vector<int> joints;               // node indices
    std::vector<glm::mat4> inverse_bind;  // one per joint; identity where the file gives none
    int skeleton = -1;                     // the file's skeleton root node (informative only)
};

struct GltfAsset {
    std::filesystem::path file;
    std::vector<MeshData> mesh_data;
    std::vector<GltfMesh> meshes;
    std::vector<Material> materials;
    std::vector<ImageData> images;
    std::vector<std::string> image_names;  // uri or "image N (embedded)"
    std::vector<GltfNode> nodes;
    std::vector<int> roots;  // nodes of the chosen scene, in file order
    std::vector<GltfCamera> cameras;
    std::vector<GltfLight> lights;
    std::vector<GltfSkin> skins;
    // In file order; shared, so every placement of the asset plays the same clips unduplicated.
    std::shared_ptr<const std::vector<AnimationClip>> animations = std::make_shared<const std::vector<AnimationClip>>();
    std::vector<std::string> extensions_used;
    std::vector<std::string> warnings;  // "/pointer: what was skipped or assumed"
    std::size_t triangle_count = 0;
};

struct GltfLoadOptions {
    // Largest accessor element count accepted before anything is allocated (the limit
    // accessor_elements, core/limits.hpp, unless a caller sets its own).
    std::size_t max_elements = limit(Limit::accessor_elements);
    // Most images one file may have: each decodes on a thread of its own (5000 tiny images in a
    // 200 KB file took seconds; 40 000 exhausted thread creation). The limit images.
    std::size_t max_images = limit(Limit::images);
    // Where the files the glTF names may be (core/path_policy.hpp); null = the roots for `file`
    // as the file a user named (PathPolicy::for_file). A scene passes its own.
    const PathPolicy* paths = nullptr;
    // false (eclat check): every image is read from its header only, after the same checks
    // (format, size, channels, bit depth, the image limits); GltfAsset::images then hold no
    // pixels, and a metallic-roughness texture's mean is taken as 1 (the factors alone).
    bool decode_images = true;
    // Each image a material samples in one colour space only (base colour and emissive sRGB,
    // normal and occlusion linear) gets its mip chain (ImageData::mips) on its decode thread,
    // for a consumer that uploads it (SceneLoadOptions::build_mip_chains).
    bool build_mip_chains = false;
    // Where each image with its chain (build_mip_chains) is offered as soon as it is decoded,
    // on its decode thread, which waits until the consumer took it (assets/image_handoff.hpp);
    // null offers nothing. The handoff must outlive the load.
    ImageHandoff* handoff = nullptr;
};

// Loads .gltf (external files and data: URIs) or .glb. Throws Error naming the file and the
// JSON pointer (and line:col for .gltf) of the first problem found.
GltfAsset load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options = {});

}  // namespace eclat
