#include <cstdio>

#include "assets/gltf_asset.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "scene/gltf_instance.hpp"

namespace eclat::cli {

namespace {

const char* map_label(int k) {
    static const char* labels[kMapCount] = {"base colour", "occlusion", "normal", "height", "emissive"};
    return labels[k];
}

int run_info(const std::string& file) {
    GltfAsset a = load_gltf(file);
    std::printf("%s\n", file.c_str());
    std::size_t primitives = 0;
    for (const auto& m : a.meshes) primitives += m.primitives.size();
    std::printf("  nodes %zu (roots %zu), meshes %zu (primitives %zu), triangles %zu\n", a.nodes.size(), a.roots.size(),
                a.meshes.size(), primitives, a.triangle_count);
    std::printf("  materials %zu\n", a.materials.size());
    for (const auto& m : a.materials) {
        std::string maps;
        for (int k = 0; k < kMapCount; ++k)
            if (m.maps[k].image >= 0)
                maps += std::string(maps.empty() ? "" : ", ") + map_label(k) + " (image " + std::to_string(m.maps[k].image) +
                        ", uv " + std::to_string(m.maps[k].uv_set) + ")";
        static const char* alpha[] = {"opaque", "mask", "blend"};
        std::printf("    %s: ka %.2f kd %.2f ks %.2f shininess %.0f, %s%s; maps: %s\n", m.name.c_str(), m.phong.ka, m.phong.kd,
                    m.phong.ks, m.phong.shininess, alpha[static_cast<int>(m.alpha_mode)], m.double_sided ? ", double-sided" : "",
                    maps.empty() ? "none" : maps.c_str());
    }
    std::printf("  images %zu\n", a.images.size());
    for (std::size_t i = 0; i < a.images.size(); ++i) {
        const ImageData& img = a.images[i];
        static const char* types[] = {"8-bit", "16-bit", "float"};
        std::printf("    %zu: %s %dx%d, %d channel(s), %s\n", i, a.image_names[i].c_str(), img.width, img.height,
                    img.source_channels, types[static_cast<int>(img.type)]);
    }
    std::printf("  lights %zu\n", a.lights.size());
    for (const auto& l : a.lights) {
        static const char* types[] = {"directional", "point", "spot"};
        bool directional = l.type == GltfLight::Type::directional;
        std::printf("    %s: %s, %.1f %s → Phong intensity %.3f%s\n", l.name.c_str(), types[static_cast<int>(l.type)],
                    l.intensity, directional ? "lx" : "cd", phong_intensity_from_gltf(l),
                    directional ? "" : " at 1 m (inverse square)");
    }
    std::printf("  cameras %zu\n", a.cameras.size());
    for (const auto& c : a.cameras)
        std::printf("    %s: %s\n", c.name.c_str(),
                    c.orthographic ? "orthographic" : ("perspective, yfov " + std::to_string(c.yfov) + " rad").c_str());
    std::printf("  animations %zu\n", a.animations->size());
    for (std::size_t i = 0; i < a.animations->size(); ++i) {
        const AnimationClip& clip = (*a.animations)[i];
        std::size_t by_path[4] = {0, 0, 0, 0};
        for (const auto& ch : clip.channels) ++by_path[static_cast<int>(ch.path)];
        std::printf(
            "    %zu: %s: %.3f s, %zu channel(s) (translation %zu, rotation %zu, scale %zu, weights %zu), %zu sampler(s)\n", i,
            clip.name.c_str(), static_cast<double>(clip.duration), clip.channels.size(), by_path[0], by_path[1], by_path[2],
            by_path[3], clip.samplers.size());
    }
    std::printf("  skins %zu\n", a.skins.size());
    for (const auto& skin : a.skins) std::printf("    %s: %zu joint(s)\n", skin.name.c_str(), skin.joints.size());
    std::string ext;
    for (const auto& e : a.extensions_used) ext += (ext.empty() ? "" : ", ") + e;
    std::printf("  extensions used: %s\n", ext.empty() ? "none" : ext.c_str());
    std::printf("  warnings %zu\n", a.warnings.size());
    for (const auto& w : a.warnings) std::printf("    %s\n", w.c_str());
    return kExitOk;
}

}  // namespace

Action add_info_command(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("info", "Load a glTF file (no GL needed) and print what it holds and every warning");
    cmd->add_option("file", *file, "glTF file (.gltf or .glb)")->required();
    return [file] { return run_info(*file); };
}

}  // namespace eclat::cli
