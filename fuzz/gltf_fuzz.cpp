// Fuzz harness for the glTF loader (eclat::load_gltf). The loader takes a path, so the input is
// written to a per-process scratch folder (under /dev/shm when it exists) as input.glb when it
// starts with "glTF", else as input.gltf, loaded, and removed again. Relative URIs therefore
// resolve inside that folder, where nothing but the input itself lies: a missing buffer or image
// file is an Error, and every run sees the same files whatever ran before it.
//
// Expected: a load (with warnings) or an eclat::Error. A load must also be consistent — every
// index the asset holds points at something that exists, every vertex stream matches its
// positions — since the scene layer and the renderer index with them unchecked; an inconsistent
// asset aborts with the broken rule. Every other exception escapes and crashes (a finding).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "assets/animation_clip.hpp"
#include "assets/gltf_asset.hpp"
#include "core/error.hpp"
#include "fuzz_targets.hpp"

namespace eclat::fuzz {

namespace {

namespace fs = std::filesystem;

// Small enough that absurd counts are refused at once, large enough for every seed.
constexpr std::size_t kFuzzMaxElements = std::size_t{1} << 20;

class Scratch {
public:
    Scratch() {
        std::error_code ec;
        fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        dir_ = base / ("eclat-fuzz-gltf-" + std::to_string(::getpid()));
        fs::create_directories(dir_, ec);
        if (ec) {
            std::fprintf(stderr, "eclat fuzz: cannot create %s: %s\n", dir_.c_str(), ec.message().c_str());
            std::exit(1);
        }
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;

    const fs::path& dir() const { return dir_; }

private:
    fs::path dir_;
};

Scratch& scratch() {
    static Scratch s;
    return s;
}

[[noreturn]] void broken(const std::string& what) {
    std::fprintf(stderr, "eclat fuzz: load_gltf returned an inconsistent asset: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

template <typename T>
void check_stream(const std::vector<T>& stream, const char* name, std::size_t vertices, std::size_t mesh) {
    if (!stream.empty() && stream.size() != vertices)
        broken("mesh_data " + std::to_string(mesh) + ": " + name + " has " + std::to_string(stream.size()) + " entries for " +
               std::to_string(vertices) + " positions");
}

bool valid_index(int index, std::size_t size) { return index >= 0 && static_cast<std::size_t>(index) < size; }

// Skins, morph targets and clips as scene/animation.cpp indexes them unchecked; every clip is
// also sampled (before, inside and after its keys), which must stay finite.
void check_animation(const GltfAsset& a) {
    for (std::size_t d = 0; d < a.mesh_data.size(); ++d) {
        const MeshData& md = a.mesh_data[d];
        const std::size_t n = md.positions.size();
        check_stream(md.joints0, "joints0", n, d);
        check_stream(md.weights0, "weights0", n, d);
        check_stream(md.joints1, "joints1", n, d);
        check_stream(md.weights1, "weights1", n, d);
        if (md.joints0.size() != md.weights0.size() || md.joints1.size() != md.weights1.size())
            broken("mesh_data " + std::to_string(d) + " has joints and weights of different sizes");
        for (const MorphTarget& t : md.morph_targets) {
            check_stream(t.positions, "morph positions", n, d);
            check_stream(t.normals, "morph normals", n, d);
            check_stream(t.tangents, "morph tangents", n, d);
        }
    }
    for (std::size_t m = 0; m < a.meshes.size(); ++m)
        for (const GltfPrimitive& p : a.meshes[m].primitives)
            if (a.mesh_data[p.mesh_data].morph_targets.size() != a.meshes[m].weights.size())
                broken("mesh " + std::to_string(m) + " has " + std::to_string(a.meshes[m].weights.size()) +
                       " weights for a primitive of " + std::to_string(a.mesh_data[p.mesh_data].morph_targets.size()) +
                       " targets");
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const GltfNode& node = a.nodes[i];
        if (node.skin == -1) continue;
        if (!valid_index(node.skin, a.skins.size()) || node.mesh < 0)
            broken("node " + std::to_string(i) + " uses skin " + std::to_string(node.skin));
        const std::size_t joints = a.skins[static_cast<std::size_t>(node.skin)].joints.size();
        for (const GltfPrimitive& p : a.meshes[static_cast<std::size_t>(node.mesh)].primitives)
            for (const auto* stream : {&a.mesh_data[p.mesh_data].joints0, &a.mesh_data[p.mesh_data].joints1})
                for (const auto& j : *stream)
                    for (int c = 0; c < 4; ++c)
                        if (j[c] >= joints) broken("node " + std::to_string(i) + " names joint " + std::to_string(j[c]));
    }
    for (std::size_t s = 0; s < a.skins.size(); ++s) {
        const GltfSkin& skin = a.skins[s];
        if (skin.inverse_bind.size() != skin.joints.size()) broken("skin " + std::to_string(s) + " lacks inverse bind matrices");
        for (int j : skin.joints)
            if (!valid_index(j, a.nodes.size())) broken("skin " + std::to_string(s) + " names node " + std::to_string(j));
    }
    for (std::size_t c = 0; c < a.animations->size(); ++c) {
        const AnimationClip& clip = (*a.animations)[c];
        for (const AnimationChannel& ch : clip.channels) {
            if (ch.sampler >= clip.samplers.size() || !valid_index(ch.node, a.nodes.size()))
                broken("clip " + std::to_string(c) + " has a channel on sampler " + std::to_string(ch.sampler) + ", node " +
                       std::to_string(ch.node));
            const AnimationSampler& sm = clip.samplers[ch.sampler];
            const std::size_t stride = static_cast<std::size_t>(sm.width) *
                                       (sm.interpolation == Interpolation::cubic_spline ? 3 : 1);
            if (sm.width < 1 || sm.input.empty() || sm.output.size() != sm.input.size() * stride)
                broken("clip " + std::to_string(c) + " sampler " + std::to_string(ch.sampler) + " has " +
                       std::to_string(sm.output.size()) + " floats for " + std::to_string(sm.input.size()) + " keys");
            std::vector<float> value(static_cast<std::size_t>(sm.width));
            for (float t : {-1.0f, 0.0f, 0.5f * clip.duration, clip.duration, clip.duration + 1.0f}) {
                sample(sm, t, ch.path == AnimatedPath::rotation, value.data());
                for (int k = 0; k < sm.width; ++k)
                    if (!std::isfinite(value[k])) broken("clip " + std::to_string(c) + " samples a non-finite value");
            }
        }
    }
}

// The rules the scene layer (engine/scene/gltf_instance.cpp) and the renderer rely on.
void check_asset(const GltfAsset& a) {
    if (a.image_names.size() != a.images.size())
        broken(std::to_string(a.images.size()) + " images but " + std::to_string(a.image_names.size()) + " image names");
    std::vector<bool> referenced(a.images.size(), false);
    for (const auto& material : a.materials)
        for (const TextureSlot& s : material.maps)
            if (valid_index(s.image, a.images.size())) referenced[static_cast<std::size_t>(s.image)] = true;
    for (std::size_t i = 0; i < a.images.size(); ++i) {
        const ImageData& img = a.images[i];
        // An image of unknown format is dropped with a warning (gltf_images.cpp): it stays an
        // empty placeholder, so image indices keep their meaning, and nothing may sample it.
        if (img.width == 0 && img.height == 0 && img.pixels.empty()) {
            if (referenced[i]) broken("image " + std::to_string(i) + " is empty but a material samples it");
            continue;
        }
        const auto max_edge = static_cast<int>(eclat::limit(eclat::Limit::image_edge));
        if (img.width < 1 || img.height < 1 || img.width > max_edge || img.height > max_edge)
            broken("image " + std::to_string(i) + " is " + std::to_string(img.width) + "x" + std::to_string(img.height));
        std::size_t want = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4 * img.component_bytes();
        if (img.pixels.size() != want)
            broken("image " + std::to_string(i) + " has " + std::to_string(img.pixels.size()) + " bytes, not " +
                   std::to_string(want));
    }
    for (std::size_t m = 0; m < a.materials.size(); ++m) {
        for (int k = 0; k < kMapCount; ++k) {
            const TextureSlot& s = a.materials[m].maps[k];
            if (s.image != -1 && !valid_index(s.image, a.images.size()))
                broken("material " + std::to_string(m) + " map " + std::to_string(k) + " uses image " + std::to_string(s.image));
            if (s.uv_set != 0 && s.uv_set != 1)
                broken("material " + std::to_string(m) + " map " + std::to_string(k) + " uses UV set " +
                       std::to_string(s.uv_set));
        }
    }
    std::size_t triangles = 0;
    for (std::size_t d = 0; d < a.mesh_data.size(); ++d) {
        const MeshData& md = a.mesh_data[d];
        const std::size_t n = md.positions.size();
        check_stream(md.normals, "normals", n, d);
        check_stream(md.tangents, "tangents", n, d);
        check_stream(md.uv0, "uv0", n, d);
        check_stream(md.uv1, "uv1", n, d);
        check_stream(md.colors, "colors", n, d);
        if (md.indices.empty() || md.indices.size() % 3 != 0)
            broken("mesh_data " + std::to_string(d) + " has " + std::to_string(md.indices.size()) + " indices");
        for (std::uint32_t i : md.indices)
            if (i >= n) broken("mesh_data " + std::to_string(d) + " index " + std::to_string(i) + " >= " + std::to_string(n));
        for (const auto& p : md.positions)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                broken("mesh_data " + std::to_string(d) + " has a non-finite position");
        triangles += md.triangle_count();
    }
    if (triangles != a.triangle_count)
        broken("triangle_count " + std::to_string(a.triangle_count) + " but the meshes hold " + std::to_string(triangles));
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        for (const GltfPrimitive& p : a.meshes[m].primitives) {
            if (p.mesh_data >= a.mesh_data.size())
                broken("mesh " + std::to_string(m) + " uses mesh_data " + std::to_string(p.mesh_data));
            if (p.material != -1 && !valid_index(p.material, a.materials.size()))
                broken("mesh " + std::to_string(m) + " uses material " + std::to_string(p.material));
            if (p.material < 0) continue;
            const MeshData& md = a.mesh_data[p.mesh_data];
            for (const TextureSlot& s : a.materials[static_cast<std::size_t>(p.material)].maps)
                if (s.image >= 0 && (s.uv_set == 0 ? md.uv0.empty() : md.uv1.empty()))
                    broken("mesh " + std::to_string(m) + " samples UV set " + std::to_string(s.uv_set) + ", which it lacks");
        }
    }
    const std::size_t nodes = a.nodes.size();
    for (std::size_t i = 0; i < nodes; ++i) {
        const GltfNode& node = a.nodes[i];
        const std::string n = "node " + std::to_string(i);
        if (node.mesh != -1 && !valid_index(node.mesh, a.meshes.size())) broken(n + " uses mesh " + std::to_string(node.mesh));
        if (node.camera != -1 && !valid_index(node.camera, a.cameras.size()))
            broken(n + " uses camera " + std::to_string(node.camera));
        if (node.light != -1 && !valid_index(node.light, a.lights.size()))
            broken(n + " uses light " + std::to_string(node.light));
        if (node.parent != -1 && !valid_index(node.parent, nodes)) broken(n + " has parent " + std::to_string(node.parent));
        for (int c : node.children)
            if (!valid_index(c, nodes) || a.nodes[static_cast<std::size_t>(c)].parent != static_cast<int>(i))
                broken(n + " lists child " + std::to_string(c) + ", whose parent is not " + n);
        // Following parents must reach a root within `nodes` steps (no cycle).
        int at = static_cast<int>(i);
        for (std::size_t steps = 0; at >= 0; ++steps, at = a.nodes[static_cast<std::size_t>(at)].parent)
            if (steps > nodes) broken(n + " is on a parent cycle");
    }
    for (int r : a.roots)
        if (!valid_index(r, nodes) || a.nodes[static_cast<std::size_t>(r)].parent != -1)
            broken("root " + std::to_string(r) + " is not a parentless node");
    check_animation(a);
}

}  // namespace

Outcome gltf_one_input(const std::uint8_t* data, std::size_t size) {
    const bool binary = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
    const fs::path file = scratch().dir() / (binary ? "input.glb" : "input.gltf");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        if (!out) {
            std::fprintf(stderr, "eclat fuzz: cannot write %s\n", file.c_str());
            std::exit(1);
        }
    }
    GltfLoadOptions options;
    options.max_elements = kFuzzMaxElements;
    Outcome outcome = Outcome::refused;
    try {
        GltfAsset asset = load_gltf(file, options);
        check_asset(asset);
        outcome = Outcome::loaded;
    } catch (const Error&) {
        // A clear refusal is the expected answer to most inputs.
    }
    std::error_code ec;
    fs::remove(file, ec);
    return outcome;
}

}  // namespace eclat::fuzz

#ifdef ECLAT_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    eclat::fuzz::gltf_one_input(data, size);
    return 0;
}
#endif
