#include "render/gpu_scene.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <string>

#include "core/error.hpp"
#include "render/frame/shader_interface.hpp"
#include "render/gpu_texture.hpp"
#include "scene/animation.hpp"

namespace eclat {

namespace {

GLenum gl_wrap(TextureWrap w) {
    return w == TextureWrap::clamp ? GL_CLAMP_TO_EDGE : w == TextureWrap::mirror ? GL_MIRRORED_REPEAT : GL_REPEAT;
}

SamplerSettings sampler_for(const TextureSlot& slot) {
    SamplerSettings s;
    s.wrap_s = gl_wrap(slot.wrap);
    s.wrap_t = gl_wrap(slot.wrap_t);
    s.mipmaps = slot.mipmaps;
    bool nearest = slot.filter == TextureFilter::nearest;
    s.mag_filter = nearest ? GL_NEAREST : GL_LINEAR;
    s.min_filter = slot.mipmaps ? (nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR)
                                : (nearest ? GL_NEAREST : GL_LINEAR);
    return s;
}

std::size_t buffer_bytes(GLuint buffer) {
    GLint64 size = 0;
    glGetNamedBufferParameteri64v(buffer, GL_BUFFER_SIZE, &size);
    return static_cast<std::size_t>(size);
}

std::string image_name(const Scene& scene, std::size_t index) {
    return index < scene.image_files.size() ? scene.image_files[index] : std::to_string(index);
}

}  // namespace

GpuScene::GpuScene() : identity_instance_(upload_instance_matrices({glm::mat4(1.0f)})) {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    deform_buffer_ = GlBuffer(name);
    glNamedBufferData(name, sizeof(glm::vec4), nullptr, GL_STREAM_DRAW);
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &name);
    deform_texture_ = GlTexture(name);
    glTextureBuffer(name, GL_RGBA32F, deform_buffer_.get());
}

glm::ivec4 GpuScene::bind_deformation(const Scene& scene, Entity entity, std::uint32_t mesh_index) {
    const GpuMesh& mesh = meshes_[mesh_index];
    const Skin* skin = mesh.skin ? scene.world.try_get<Skin>(entity) : nullptr;
    const MorphWeights* morph = mesh.morph_targets > 0 ? scene.world.try_get<MorphWeights>(entity) : nullptr;
    if (!skin && !morph) return glm::ivec4(0);
    // Joint matrices (four texels each), then the weights, four to a texel; orphaned each draw
    // so a draw still reading the previous contents never stalls this one.
    deform_scratch_.clear();
    const std::size_t joints = skin ? skin->joint_matrices.size() : 0;
    for (std::size_t j = 0; j < joints; ++j)
        for (int c = 0; c < 4; ++c) deform_scratch_.push_back(skin->joint_matrices[j][c]);
    const std::size_t targets = morph ? std::min<std::size_t>(morph->weights.size(), static_cast<std::size_t>(mesh.morph_targets))
                                      : 0;
    for (std::size_t t = 0; t < targets; t += 4) {
        glm::vec4 w(0.0f);
        for (std::size_t c = 0; c < 4 && t + c < targets; ++c) w[static_cast<int>(c)] = morph->weights[t + c];
        deform_scratch_.push_back(w);
    }
    if (deform_scratch_.empty()) deform_scratch_.emplace_back(0.0f);
    glNamedBufferData(deform_buffer_.get(), static_cast<GLsizeiptr>(deform_scratch_.size() * sizeof(glm::vec4)),
                      deform_scratch_.data(), GL_STREAM_DRAW);
    glBindTextureUnit(kUnitJointMatrices, deform_texture_.get());
    if (targets > 0) glBindTextureUnit(kUnitMorphTargets, mesh.morph_texture.get());
    return glm::ivec4(static_cast<int>(joints), mesh.eight_influences ? 1 : 0, static_cast<int>(targets), mesh.vertex_count);
}

void GpuScene::release() {
    meshes_.clear();
    textures_.clear();
    instance_buffers_.clear();
    bytes_ = 0;
}

GLuint GpuScene::instance_buffer(Entity entity) const {
    auto found = instance_buffers_.find(entity.bits());
    return found == instance_buffers_.end() ? 0 : found->second.get();
}

GLuint GpuScene::stream_instances(const glm::mat4* matrices, std::size_t count) {
    if (!stream_instances_) {
        GLuint name = 0;
        glCreateBuffers(1, &name);
        stream_instances_ = GlBuffer(name);
    }
    // Grown by doubling so a settled scene reallocates nothing; orphaned (same size) otherwise.
    if (count > stream_capacity_) stream_capacity_ = std::max(count, 2 * stream_capacity_);
    const auto bytes = static_cast<GLsizeiptr>(stream_capacity_ * sizeof(glm::mat4));
    glNamedBufferData(stream_instances_.get(), bytes, nullptr, GL_STREAM_DRAW);
    glNamedBufferSubData(stream_instances_.get(), 0, static_cast<GLsizeiptr>(count * sizeof(glm::mat4)), matrices);
    return stream_instances_.get();
}

void GpuScene::upload(const Scene& scene, Scene* release, const UploadOptions& options) {
    auto drop = [](auto& vector) { release_buffer(vector); };  // its pages too, so RSS falls now
    auto drop_image = [&](ImageData& image) {  // its pixels and the chain the load built with them
        drop(image.pixels);
        for (ImageData& level : image.mips) drop(level.pixels);
        std::vector<ImageData>().swap(image.mips);
    };
    auto freed_before = [&](const std::string& what) {
        return Error({scene.file.string()}, what +
                                                " was freed by an earlier upload (UploadOptions::release_cpu_copies); "
                                                "load the scene again to upload it again");
    };
    this->release();

    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const MeshData& mesh = scene.meshes[i];
        // compute_bounds() leaves an empty mesh at zero bounds; a released one keeps its own.
        if (mesh.positions.empty() && (mesh.bounds_min != glm::vec3(0.0f) || mesh.bounds_max != glm::vec3(0.0f)))
            throw freed_before("mesh " + std::to_string(i));
        meshes_.push_back(upload_mesh(mesh));
        bytes_ += buffer_bytes(meshes_.back().vertices.get()) + buffer_bytes(meshes_.back().indices.get());
        if (meshes_.back().skin) bytes_ += buffer_bytes(meshes_.back().skin.get());
        if (meshes_.back().morph) bytes_ += buffer_bytes(meshes_.back().morph.get());
        if (release) {
            // Drawing reads bounds_min/max only (depth sorting, world_bounds(), which takes a
            // skinned pose's boxes from the Skin component); they stay.
            MeshData& m = release->meshes[i];
            drop(m.positions), drop(m.normals), drop(m.tangents), drop(m.uv0), drop(m.uv1), drop(m.colors), drop(m.indices);
            drop(m.joints0), drop(m.joints1), drop(m.weights0), drop(m.weights1), drop(m.morph_targets);
        }
    }
    scene.world.view<Instances>().each([&](Entity e, const Instances& instances) {
        if (instances.matrices.empty()) return;
        GlBuffer& buffer = instance_buffers_.emplace(e.bits(), upload_instance_matrices(instances.matrices)).first->second;
        bytes_ += buffer_bytes(buffer.get());
    });

    // Every map of every material, once per (image, colour space); a texture gets its full mip
    // chain when a map sampling it reads mipmaps (a sampler whose minFilter is NEAREST or LINEAR
    // reads level 0 alone, and the same filter on a full chain draws the same pixels), and the
    // sampler object decides how it is sampled.
    std::vector<std::pair<int, bool>> keys;
    std::map<std::pair<int, bool>, bool> mipmapped;  // key → a map sampling it reads mipmaps
    for (const auto& material : scene.materials)
        for (int k = 0; k < kMapCount; ++k) {
            const TextureSlot& slot = material.maps[k];
            auto key = std::make_pair(slot.image, is_color_map(static_cast<MapKind>(k)));
            if (slot.image < 0) continue;
            auto [found, added] = mipmapped.emplace(key, slot.mipmaps);
            found->second = found->second || slot.mipmaps;
            if (!added) continue;
            (void)scene.images.at(static_cast<std::size_t>(slot.image));
            keys.push_back(key);
        }
    auto image_of = [&](const std::pair<int, bool>& key) -> const ImageData& {
        return scene.images[static_cast<std::size_t>(key.first)];
    };
    // Maps whose texture was uploaded while the scene loaded take it; the rest upload below.
    if (options.early) {
        std::set<int> adopted;
        std::erase_if(keys, [&](const std::pair<int, bool>& key) {
            const bool mips = mipmapped.at(key);
            std::optional<GlTexture> texture = options.early->take(image_of(key), key.second, mips);
            if (!texture) return false;
            bytes_ += texture_bytes(image_of(key), mips);
            textures_.emplace(key, GpuTexture{std::move(*texture), mips});
            adopted.insert(key.first);
            return true;
        });
        options.early->clear();
        if (release)
            for (int image : adopted)
                if (std::none_of(keys.begin(), keys.end(), [&](const auto& key) { return key.first == image; }))
                    drop_image(release->images[static_cast<std::size_t>(image)]);
    }
    // The rest need their pixels (an image the handoff freed has none: ImageHandoff(free_taken)).
    for (const auto& key : keys)
        if (image_of(key).pixels.empty() && image_of(key).width > 0)
            throw freed_before("image " + image_name(scene, static_cast<std::size_t>(key.first)));
    // Largest first: the peak of CPU + GPU bytes comes with the last upload, when every other
    // texture is already on the GPU and only the last image is still in memory as well.
    auto bytes_of = [&](const std::pair<int, bool>& key) { return texture_bytes(image_of(key), mipmapped.at(key)); };
    std::stable_sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) { return bytes_of(a) > bytes_of(b); });
    std::map<int, std::size_t> last_use;  // image → its last texture in `keys`
    std::vector<TextureUpload> uploads;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        last_use[keys[i].first] = i;
        uploads.push_back({&image_of(keys[i]), keys[i].second ? ColorSpace::srgb : ColorSpace::linear,
                           map_sampler_settings(mipmapped.at(keys[i]))});
    }
    upload_textures(uploads, options.mip_chains_ahead, [&](std::size_t i, GlTexture texture) {
        bytes_ += texture_bytes(*uploads[i].image, uploads[i].sampler.mipmaps);
        textures_.emplace(keys[i], GpuTexture{std::move(texture), uploads[i].sampler.mipmaps});
        if (release && last_use.at(keys[i].first) == i) drop_image(release->images[static_cast<std::size_t>(keys[i].first)]);
    });
    // Images no map samples (a metallic-roughness texture stands in through its mean) are never
    // uploaded and nothing reads them after loading.
    if (release)
        for (auto& image : release->images) drop_image(image);
}

GLuint GpuScene::texture(const Scene& scene, const TextureSlot& slot, bool srgb) {
    auto key = std::make_pair(slot.image, srgb);
    auto it = textures_.find(key);
    // A texture uploaded without a chain serves maps that read none; one that does gets the
    // full chain now, replacing it (the materials changed since the upload).
    if (it == textures_.end() || (slot.mipmaps && !it->second.mipmaps)) {
        const auto index = static_cast<std::size_t>(slot.image);
        const ImageData& image = scene.images.at(index);
        if (image.pixels.empty() && image.width > 0)
            throw Error({scene.file.string()}, "image " + image_name(scene, index) +
                                                   " was freed after upload (UploadOptions::release_cpu_copies) and is "
                                                   "not on the GPU; upload the scene again after changing its materials");
        const SamplerSettings sampler = map_sampler_settings(slot.mipmaps);
        GpuTexture texture{upload_texture(image, srgb ? ColorSpace::srgb : ColorSpace::linear, sampler), slot.mipmaps};
        if (it != textures_.end()) {
            bytes_ -= texture_bytes(image, false);
            it->second = std::move(texture);
        } else {
            it = textures_.emplace(key, std::move(texture)).first;
        }
        bytes_ += texture_bytes(image, sampler.mipmaps);
    }
    return it->second.texture.get();
}

GLuint GpuScene::sampler(const TextureSlot& slot) {
    SamplerSettings s = sampler_for(slot);
    auto key = std::make_tuple(s.wrap_s, s.wrap_t, s.min_filter, s.mag_filter);
    auto it = samplers_.find(key);
    if (it == samplers_.end()) {
        GLuint name = 0;
        glCreateSamplers(1, &name);
        glSamplerParameteri(name, GL_TEXTURE_WRAP_S, static_cast<GLint>(s.wrap_s));
        glSamplerParameteri(name, GL_TEXTURE_WRAP_T, static_cast<GLint>(s.wrap_t));
        glSamplerParameteri(name, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(s.min_filter));
        glSamplerParameteri(name, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(s.mag_filter));
        it = samplers_.emplace(key, GlSampler(name)).first;
    }
    return it->second.get();
}

}  // namespace eclat
