#include "assets/gltf_materials.hpp"

#include "assets/gltf_material_params.hpp"
#include "assets/gltf_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <glm/vec4.hpp>

#include "core/error.hpp"

namespace eclat::gltf_detail {

namespace {

// KHR_texture_transform: uv' = T · R · S · uv (the spec's order), texCoord may be overridden.
void apply_texture_transform(GltfContext& ctx, TextureSlot& slot, const tinygltf::Value& ext, const std::string& pointer) {
    auto number = [](const tinygltf::Value& v) { return static_cast<float>(v.IsNumber() ? v.GetNumberAsDouble() : 0.0); };
    glm::vec2 offset(0), scale(1);
    float rotation = 0;
    if (ext.Has("offset") && ext.Get("offset").IsArray() && ext.Get("offset").ArrayLen() == 2)
        offset = {number(ext.Get("offset").Get(0)), number(ext.Get("offset").Get(1))};
    if (ext.Has("scale") && ext.Get("scale").IsArray() && ext.Get("scale").ArrayLen() == 2)
        scale = {number(ext.Get("scale").Get(0)), number(ext.Get("scale").Get(1))};
    for (const char* key : {"offset", "scale"})
        if (ext.Has(key) && !(ext.Get(key).IsArray() && ext.Get(key).ArrayLen() == 2))
            ctx.warn(pointer + "/" + key, "must be an array of 2 numbers; ignored");
    if (ext.Has("rotation")) rotation = number(ext.Get("rotation"));
    if (ext.Has("texCoord") && ext.Get("texCoord").IsInt()) slot.uv_set = ext.Get("texCoord").GetNumberAsInt();
    if (!std::isfinite(offset.x + offset.y + scale.x + scale.y + rotation)) ctx.fail(pointer, "non-finite texture transform");
    float c = std::cos(rotation), s = std::sin(rotation);
    // Rows of T·R·S with R = [c s; −s c].
    slot.uv_transform[0] = {c * scale.x, s * scale.y, offset.x};
    slot.uv_transform[1] = {-s * scale.x, c * scale.y, offset.y};
}

// Explicit Phong parameters in extras override the metallic/roughness mapping.
Fail fail_with(const GltfContext& ctx) {
    return [&ctx](const std::string& pointer, const std::string& message) { ctx.fail(pointer, message); };
}

// Blender custom properties ka/kd/ks/shininess override the metallic/roughness mapping; checked
// as a scene file's keys are (material_params.hpp).
void read_phong_extras(GltfContext& ctx, const tinygltf::Value& x, Material& out, const std::string& p) {
    read_extras_params(x, p, ExtrasParams::phong, out, fail_with(ctx));
}

}  // namespace

float dielectric_f0(const tinygltf::Material& m, const std::function<void(const std::string&, const std::string&)>& warn,
                    const std::string& p) {
    // KHR_materials_ior: F0 = ((ior − 1) / (ior + 1))², 0.04 at the default 1.5; ior 0 means
    // infinite (F0 = 1). KHR_materials_specular scales it: min(F0 · specularColorFactor, 1) ·
    // specularFactor. Phong's specular is one grey k_s, so the colour enters through its largest
    // channel (a hue is lost; docs/gltf.md).
    float f0 = 0.04f;
    if (auto ior = m.extensions.find("KHR_materials_ior"); ior != m.extensions.end() && ior->second.Has("ior")) {
        const float n = static_cast<float>(ior->second.Get("ior").GetNumberAsDouble());
        if (n == 0.0f) f0 = 1.0f;
        else if (n >= 1.0f) f0 = ((n - 1.0f) / (n + 1.0f)) * ((n - 1.0f) / (n + 1.0f));
        else warn(p + "/extensions/KHR_materials_ior/ior", "ior must be 0 or at least 1; using 1.5");
    }
    if (auto spec = m.extensions.find("KHR_materials_specular"); spec != m.extensions.end()) {
        const tinygltf::Value& s = spec->second;
        float colour = 1.0f;
        if (s.Has("specularColorFactor") && s.Get("specularColorFactor").IsArray() &&
            s.Get("specularColorFactor").ArrayLen() == 3) {
            colour = 0.0f;
            for (int k = 0; k < 3; ++k)
                colour = std::max(colour, static_cast<float>(s.Get("specularColorFactor").Get(k).GetNumberAsDouble()));
        }
        const float factor = s.Has("specularFactor") ? static_cast<float>(s.Get("specularFactor").GetNumberAsDouble()) : 1.0f;
        f0 = std::min(f0 * colour, 1.0f) * std::clamp(factor, 0.0f, 1.0f);
        for (const char* map : {"specularTexture", "specularColorTexture"})
            if (s.Has(map))
                warn(p + "/extensions/KHR_materials_specular/" + map,
                     "not supported (Phong has one k_s); the factors alone are used");
    }
    return f0;
}

PhongParameters phong_from_metallic_roughness(float metallic, float roughness, float dielectric_f0) {
    metallic = std::clamp(metallic, 0.0f, 1.0f);
    roughness = std::clamp(roughness, 0.0f, 1.0f);
    dielectric_f0 = std::clamp(dielectric_f0, 0.0f, 1.0f);
    float alpha = std::max(roughness * roughness, 1e-3f);
    PhongParameters p;
    p.shininess = std::clamp(2.0f / (alpha * alpha) - 2.0f, 2.0f, 1024.0f);
    p.ks = (dielectric_f0 + (1.0f - dielectric_f0) * metallic) * (1.0f - 0.7f * roughness);
    p.kd = 1.0f - metallic;
    p.ka = 0.2f * (1.0f - metallic) + 0.05f;
    return p;
}

glm::vec4 mean_texel(const ImageData& img) {
    // Read from its header only (eclat check): the factors alone, as a white texture gives.
    if (img.pixels.empty()) return glm::vec4(1.0f);
    glm::dvec4 sum(0.0);
    const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
    const std::size_t step = std::max<std::size_t>(1, n / 65536);  // a sample is plenty for a mean
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; i += step, ++count) {
        for (int k = 0; k < 4; ++k) {
            std::size_t at = i * 4 + static_cast<std::size_t>(k);
            double v = 0;
            if (img.type == PixelType::u8) v = img.pixels[at] / 255.0;
            else if (img.type == PixelType::u16) {
                std::uint16_t u;
                std::memcpy(&u, img.pixels.data() + at * 2, 2);
                v = u / 65535.0;
            } else {
                float f;
                std::memcpy(&f, img.pixels.data() + at * 4, 4);
                v = f;
            }
            sum[k] += v;
        }
    }
    return glm::vec4(sum / double(std::max<std::size_t>(count, 1)));
}

TextureSlot texture_slot(GltfContext& ctx, int texture, int tex_coord, const tinygltf::ExtensionMap& extensions,
                         const std::string& pointer) {
    const tinygltf::Model& model = ctx.model;
    TextureSlot slot;
    if (texture < 0 || static_cast<std::size_t>(texture) >= model.textures.size())
        ctx.fail(pointer + "/index", "texture " + std::to_string(texture) + " does not exist");
    const tinygltf::Texture& t = model.textures[static_cast<std::size_t>(texture)];
    std::string tp = "/textures/" + std::to_string(texture);
    if (t.source < 0 || static_cast<std::size_t>(t.source) >= model.images.size())
        ctx.fail(tp + "/source", "image " + std::to_string(t.source) + " does not exist");
    slot.image = t.source;
    if (t.sampler >= 0) {
        if (static_cast<std::size_t>(t.sampler) >= model.samplers.size())
            ctx.fail(tp + "/sampler", "sampler " + std::to_string(t.sampler) + " does not exist");
        const tinygltf::Sampler& s = model.samplers[static_cast<std::size_t>(t.sampler)];
        auto wrap = [](int w) {
            return w == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? TextureWrap::clamp
                   : w == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? TextureWrap::mirror
                                                                : TextureWrap::repeat;
        };
        slot.wrap = wrap(s.wrapS);
        slot.wrap_t = wrap(s.wrapT);
        slot.filter = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? TextureFilter::nearest : TextureFilter::linear;
        slot.mipmaps = s.minFilter == -1 || s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
                       s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST ||
                       s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR ||
                       s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    }
    slot.uv_set = tex_coord;
    auto tt = extensions.find("KHR_texture_transform");
    if (tt != extensions.end()) apply_texture_transform(ctx, slot, tt->second, pointer + "/extensions/KHR_texture_transform");
    if (slot.uv_set < 0 || slot.uv_set > 1) {
        ctx.warn(pointer, "texCoord " + std::to_string(slot.uv_set) + " is not supported (only 0 and 1); using 0");
        slot.uv_set = 0;
    }
    return slot;
}

void read_height_parameters(GltfContext& ctx, const tinygltf::Material& m, Material& out, const std::string& p,
                            ExtraImages& extra_images) {
    auto ext = m.extensions.find("ECLAT_materials_height");
    if (ext != m.extensions.end()) {
        const tinygltf::Value& e = ext->second;
        std::string ep = p + "/extensions/ECLAT_materials_height";
        if (!e.Has("heightTexture") || !e.Get("heightTexture").Has("index")) ctx.fail(ep, "needs heightTexture.index");
        const tinygltf::Value& t = e.Get("heightTexture");
        int tex_coord = t.Has("texCoord") ? t.Get("texCoord").GetNumberAsInt() : 0;
        out.map(MapKind::height) = texture_slot(ctx, t.Get("index").GetNumberAsInt(), tex_coord, {}, ep + "/heightTexture");
        read_height_extension_params(e, ep, out, fail_with(ctx));
        return;
    }
    const tinygltf::Value& x = m.extras;
    if (x.IsObject() && x.Has("height_texture")) {
        // Parameters first: a bad value is reported before any file is opened.
        read_extras_params(x, p + "/extras", ExtrasParams::height, out, fail_with(ctx));
        const tinygltf::Value& v = x.Get("height_texture");
        if (!v.IsString()) ctx.fail(p + "/extras/height_texture", "expected a path relative to the glTF file");
        std::filesystem::path path = named_path(ctx.source, v.Get<std::string>(), p + "/extras/height_texture");
        auto known = extra_images.find(path.string());
        if (known == extra_images.end()) {
            try {
                ctx.asset.images.push_back(ctx.source.decode_images ? load_image(path) : load_image_header(path));
            } catch (const Error& e) {
                ctx.fail(p + "/extras/height_texture", e.what());
            }
            ctx.asset.image_names.push_back(v.Get<std::string>());
            known = extra_images.emplace(path.string(), static_cast<int>(ctx.asset.images.size() - 1)).first;
        }
        out.map(MapKind::height).image = known->second;
    }
}

PendingMeans convert_materials(GltfContext& ctx) {
    const tinygltf::Model& model = ctx.model;
    PendingMeans pending;
    ExtraImages extra_images;
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& m = model.materials[i];
        std::string p = "/materials/" + std::to_string(i);
        Material out;
        out.name = m.name.empty() ? "material " + std::to_string(i) : m.name;
        const auto& pbr = m.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
            out.base_color = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                                       pbr.baseColorFactor[3]);
        if (pbr.baseColorTexture.index >= 0)
            out.map(MapKind::base_color) = texture_slot(ctx, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                                        pbr.baseColorTexture.extensions,
                                                        p + "/pbrMetallicRoughness/baseColorTexture");
        if (m.occlusionTexture.index >= 0) {
            out.map(MapKind::occlusion) = texture_slot(ctx, m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                                       m.occlusionTexture.extensions, p + "/occlusionTexture");
            out.occlusion_strength = static_cast<float>(std::clamp(m.occlusionTexture.strength, 0.0, 1.0));
        }
        if (m.normalTexture.index >= 0) {
            out.map(MapKind::normal) = texture_slot(ctx, m.normalTexture.index, m.normalTexture.texCoord,
                                                    m.normalTexture.extensions, p + "/normalTexture");
            out.normal_scale = static_cast<float>(m.normalTexture.scale);
        }
        float metallic = static_cast<float>(pbr.metallicFactor), roughness = static_cast<float>(pbr.roughnessFactor);
        if (pbr.metallicRoughnessTexture.index >= 0) {
            // Phong has one k_s and shininess per material: the texture's mean stands for it
            // (glTF: green = roughness, blue = metallic, both scaled by the factors).
            // Its image may still be decoding: apply_texture_means() finishes the job.
            TextureSlot mr = texture_slot(ctx, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                          pbr.metallicRoughnessTexture.extensions,
                                          p + "/pbrMetallicRoughness/metallicRoughnessTexture");
            pending.push_back({i, mr.image});
        }
        out.phong =
            phong_from_metallic_roughness(metallic, roughness,
                                          dielectric_f0(
                                              m, [&](const std::string& at, const std::string& what) { ctx.warn(at, what); }, p));
        out.specular_tint = std::clamp(metallic, 0.0f, 1.0f);
        if (m.emissiveFactor.size() == 3) out.emissive = glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
        auto strength = m.extensions.find("KHR_materials_emissive_strength");
        if (strength != m.extensions.end() && strength->second.Has("emissiveStrength"))
            out.emissive *= static_cast<float>(strength->second.Get("emissiveStrength").GetNumberAsDouble());
        if (m.emissiveTexture.index >= 0)
            out.map(MapKind::emissive) = texture_slot(ctx, m.emissiveTexture.index, m.emissiveTexture.texCoord,
                                                      m.emissiveTexture.extensions, p + "/emissiveTexture");
        out.alpha_mode = m.alphaMode == "MASK" ? AlphaMode::mask : m.alphaMode == "BLEND" ? AlphaMode::blend : AlphaMode::opaque;
        out.alpha_cutoff = static_cast<float>(m.alphaCutoff);
        out.double_sided = m.doubleSided;
        read_height_parameters(ctx, m, out, p, extra_images);
        read_phong_extras(ctx, m.extras, out, p + "/extras");
        out.displacement = Displacement::vertex;
        ctx.asset.materials.push_back(std::move(out));
    }
    return pending;
}

void apply_texture_means(GltfContext& ctx, const PendingMeans& pending, const std::map<int, glm::vec4>& means) {
    for (const auto& [index, image] : pending) {
        const tinygltf::Material& m = ctx.model.materials[index];
        Material& out = ctx.asset.materials[index];
        auto known = means.find(image);
        const glm::vec4 mean = known != means.end() ? known->second
                                                    : mean_texel(ctx.asset.images[static_cast<std::size_t>(image)]);
        const float roughness = static_cast<float>(m.pbrMetallicRoughness.roughnessFactor) * mean.g;
        const float metallic = static_cast<float>(m.pbrMetallicRoughness.metallicFactor) * mean.b;
        out.phong = phong_from_metallic_roughness(metallic, roughness,
                                                  dielectric_f0(
                                                      m, [](const std::string&, const std::string&) {}, ""));
        out.specular_tint = std::clamp(metallic, 0.0f, 1.0f);
        read_phong_extras(ctx, m.extras, out, "/materials/" + std::to_string(index) + "/extras");
    }
}

}  // namespace eclat::gltf_detail
