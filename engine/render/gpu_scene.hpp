#pragma once
// A scene's assets on the GPU: meshes, material textures (one per image and colour space, full
// mip chain unless no map sampling it reads mipmaps), sampler objects and instance buffers. Uploaded once, drawn every frame.
#include <cstddef>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "render/gl_object.hpp"
#include "render/gpu_mesh.hpp"
#include "render/gpu_texture.hpp"
#include "scene/scene.hpp"

namespace eclat {

struct UploadOptions {
    // Frees each image's pixels right after its last texture is uploaded and each mesh's vertex
    // and index arrays after its buffers, keeping what is read later (image sizes and type,
    // mesh bounds). For one-shot renders (`eclat render`): uploading the scene again throws.
    bool release_cpu_copies = false;
    // Mip chains built ahead of the texture being uploaded, on worker threads; more keeps the
    // cores busy, fewer keeps fewer CPU bytes alive. 0 = one per hardware thread.
    unsigned mip_chains_ahead = 0;
    // Textures uploaded while the scene loaded (OffscreenRenderer::upload_while_loading): each
    // map whose image has one in its colour space adopts it instead of uploading; upload()
    // clears the pool, freeing what no map adopted.
    EarlyTextures* early = nullptr;
};

class GpuScene {
public:
    GpuScene();

    // Replaces what is on the GPU with `scene`'s meshes, instance buffers and every map of every
    // material. `release` is the scene itself when its CPU copies may go as they reach the GPU
    // (UploadOptions::release_cpu_copies); uploading a scene whose copies went throws.
    void upload(const Scene& scene, Scene* release, const UploadOptions& options);
    // Frees every mesh, texture and instance buffer (sampler objects stay: they hold no data).
    void release();

    // Bytes of what upload() and lazily uploaded textures put on the GPU: textures with their
    // mip chains, vertex, index and instance buffers.
    std::size_t bytes() const { return bytes_; }

    std::size_t mesh_count() const { return meshes_.size(); }
    const GpuMesh& mesh(std::size_t index) const { return meshes_[index]; }
    // The entity's EXT_mesh_gpu_instancing matrices, or 0 when it has none.
    GLuint instance_buffer(Entity entity) const;
    // One identity matrix, bound for uninstanced draws.
    GLuint identity_instance() const { return identity_instance_.get(); }
    // `count` matrices in a buffer of this frame's automatic instanced draws (draw_list.hpp),
    // orphaned at each call so draws still reading the previous contents never stall this one.
    GLuint stream_instances(const glm::mat4* matrices, std::size_t count);

    // `slot`'s image as an sRGB or linear texture; a map upload() did not see (the materials
    // changed since), or one that reads mipmaps from a texture uploaded without, is uploaded now.
    GLuint texture(const Scene& scene, const TextureSlot& slot, bool srgb);
    // Sampling state lives in sampler objects, not in textures: one image may be sampled
    // several ways (glTF samplers are per texture, images are shared).
    GLuint sampler(const TextureSlot& slot);

    // Uploads the entity's joint matrices (Skin) and morph weights (MorphWeights) for its next
    // draw of mesh `mesh`, binds them and the mesh's morph deltas at UNIT_JOINT_MATRICES and
    // UNIT_MORPH_TARGETS, and returns the Object block's u_deform (zero: nothing to deform).
    glm::ivec4 bind_deformation(const Scene& scene, Entity entity, std::uint32_t mesh);

private:
    std::vector<GpuMesh> meshes_;
    struct GpuTexture {
        GlTexture texture;
        bool mipmaps = true;  // has its full mip chain (else level 0 alone)
    };
    std::map<std::pair<int, bool>, GpuTexture> textures_;  // (Scene::images index, sRGB) → texture
    std::map<std::tuple<GLenum, GLenum, GLenum, GLenum>, GlSampler> samplers_;  // wrap s, wrap t, min, mag
    std::map<std::uint32_t, GlBuffer> instance_buffers_;  // by entity bits
    GlBuffer identity_instance_;
    GlBuffer stream_instances_;
    std::size_t stream_capacity_ = 0;  // matrices stream_instances_ holds
    GlBuffer deform_buffer_;     // this draw's joint matrices and morph weights
    GlTexture deform_texture_;   // deform_buffer_ as an RGBA32F buffer texture
    std::vector<glm::vec4> deform_scratch_;
    std::size_t bytes_ = 0;
};

}  // namespace eclat
