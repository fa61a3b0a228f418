#include "scene/gltf_instance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/transform.hpp"
#include "scene/animation.hpp"
#include "scene/bounds.hpp"

namespace eclat {

GltfResources append_gltf_resources(Scene& scene, GltfAsset& asset) {
    GltfResources r;
    r.first_mesh = static_cast<std::uint32_t>(scene.meshes.size());
    r.first_material = static_cast<std::uint32_t>(scene.materials.size());
    r.first_image = static_cast<int>(scene.images.size());
    for (auto& mesh : asset.mesh_data) scene.meshes.push_back(std::move(mesh));
    asset.mesh_data.clear();
    for (std::size_t i = 0; i < asset.images.size(); ++i) {
        scene.images.push_back(std::move(asset.images[i]));
        scene.image_files.push_back(asset.file.string() + ": " + asset.image_names[i]);
    }
    asset.images.clear();
    for (Material m : asset.materials) {
        for (auto& slot : m.maps)
            if (slot.image >= 0) slot.image += r.first_image;
        scene.materials.push_back(std::move(m));
    }
    Material fallback;  // glTF's default material: white, metallic 1, roughness 1
    fallback.name = asset.file.filename().string() + " (default material)";
    fallback.phong = PhongParameters{0.25f, 1.0f, 0.0f, 2.0f};
    r.default_material = static_cast<std::uint32_t>(scene.materials.size());
    scene.materials.push_back(fallback);
    return r;
}

float phong_intensity_from_gltf(const GltfLight& light) {
    // lux (lm/m²) or candela (lm/sr) → W/m² or W/sr at 683 lm/W, Blender's exporter's constant;
    // then Lambert's 1/π: a white diffuse surface lit by E W/m² has radiance E/π (docs/gltf.md).
    return light.intensity / (683.0f * glm::pi<float>());
}

namespace {

struct Instancer {
    Scene& scene;
    const GltfAsset& asset;
    const GltfResources& r;
    GltfCameraPlacement* camera;
    std::vector<Entity> nodes = std::vector<Entity>(asset.nodes.size());                    // glTF node → entity
    std::vector<std::vector<Entity>> primitives = std::vector<std::vector<Entity>>(asset.nodes.size());  // → its draws

    Entity make(Entity parent, const std::string& name, const Transform& local) {
        World& w = scene.world;
        Entity e = w.create();
        w.emplace<Name>(e, Name{name});
        w.emplace<Transform>(e, local);
        w.emplace<WorldTransform>(e);
        w.emplace<SourceRef>(e, SourceRef{asset.file.string(), ""});
        if (parent) set_parent(w, e, parent);
        return e;
    }

    void add_mesh(Entity e, const GltfPrimitive& p) {
        std::uint32_t material = p.material >= 0 ? r.first_material + static_cast<std::uint32_t>(p.material) : r.default_material;
        scene.world.emplace<MeshRenderer>(e, MeshRenderer{r.first_mesh + p.mesh_data, material});
    }

    void node(int index, Entity parent) {
        const GltfNode& n = asset.nodes[static_cast<std::size_t>(index)];
        Entity e = make(parent, n.name, n.local);
        scene.world.get<SourceRef>(e).pointer = "/nodes/" + std::to_string(index);
        nodes[static_cast<std::size_t>(index)] = e;
        if (n.mesh >= 0) {
            const GltfMesh& mesh = asset.meshes[static_cast<std::size_t>(n.mesh)];
            // The node's own entity takes the first primitive, children the others. Instanced
            // nodes (EXT_mesh_gpu_instancing) keep one entity per primitive carrying all the
            // instance matrices, drawn in one instanced call.
            for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
                Entity target = k == 0 ? e : make(e, mesh.name + " #" + std::to_string(k), Transform{});
                add_mesh(target, mesh.primitives[k]);
                primitives[static_cast<std::size_t>(index)].push_back(target);
                if (!n.instances.empty()) scene.world.emplace<Instances>(target, Instances{n.instances});
            }
        }
        if (n.light >= 0) {
            const GltfLight& gl = asset.lights[static_cast<std::size_t>(n.light)];
            Light light;
            light.type = gl.type == GltfLight::Type::directional ? LightType::directional
                         : gl.type == GltfLight::Type::spot      ? LightType::spot
                                                                 : LightType::point;
            light.color = gl.color;
            light.intensity = phong_intensity_from_gltf(gl);
            light.direction = {0, 0, -1};  // glTF lights point down their node's −Z
            light.inverse_square = gl.type != GltfLight::Type::directional;
            light.range = gl.range;
            light.inner_cone = gl.inner_cone;
            light.outer_cone = gl.outer_cone;
            light.cast_shadows = true;  // as in Blender; the scene's "shadows" or --no-shadows turn them off
            scene.world.emplace<Light>(e, light);
        }
        if (n.camera >= 0 && camera && !camera->found) {
            camera->found = true;
            camera->node = e;
            camera->camera = asset.cameras[static_cast<std::size_t>(n.camera)];
        }
        for (int child : n.children) node(child, e);
    }
};

}  // namespace

Entity instantiate_gltf(Scene& scene, const GltfAsset& asset, const GltfResources& resources, const Transform& root_transform,
                        Entity parent, GltfCameraPlacement* camera) {
    Instancer inst{scene, asset, resources, camera};
    Entity root = inst.make(parent, asset.file.filename().string(), root_transform);
    for (int r : asset.roots) inst.node(r, root);
    attach_animation(scene.world, asset, scene.meshes, resources.first_mesh, root, inst.nodes, inst.primitives);
    return root;
}

CameraSettings frame_bounds(const Scene& scene) {
    Bounds bounds = world_bounds(scene);
    CameraSettings cam;
    if (bounds.empty) return cam;  // nothing to frame
    glm::vec3 centre = bounds.centre();
    float radius = std::max(bounds.radius(), 1e-4f);
    float half_fov = glm::radians(cam.fov_y_degrees) * 0.5f;
    // Distance at which the bounding sphere fits the vertical field of view, with a margin.
    float distance = radius / std::sin(half_fov) * 1.05f;
    glm::vec3 dir = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));  // glTF is +Y up, looking down −Z
    cam.target = centre;
    cam.position = centre + dir * distance;
    cam.near_plane = std::max(distance - radius * 1.5f, distance * 1e-3f);
    cam.far_plane = distance + radius * 1.5f;
    return cam;
}

void refresh_camera(Scene& scene) {
    bool followed = false;
    scene.world.view<CameraFollow>().each([&](Entity e, const CameraFollow& node) {
        if (followed) return;
        followed = true;
        const GltfCamera camera = node.camera;
        use_gltf_camera(scene, e, camera);
    });
    if (!followed && scene.camera_automatic) scene.camera = frame_bounds(scene);
}

void follow_gltf_camera(Scene& scene, Entity node, const GltfCamera& camera) {
    std::vector<Entity> marked;
    scene.world.view<CameraFollow>().each([&](Entity e, const CameraFollow&) { marked.push_back(e); });
    for (Entity e : marked) scene.world.remove<CameraFollow>(e);
    scene.world.emplace<CameraFollow>(node, CameraFollow{camera});
    use_gltf_camera(scene, node, camera);
}

void use_gltf_camera(Scene& scene, Entity node, const GltfCamera& camera) {
    const glm::mat4& m = scene.world.get<WorldTransform>(node).matrix;
    CameraSettings& c = scene.camera;
    c.position = glm::vec3(m[3]);
    c.target = c.position + glm::normalize(glm::vec3(m * glm::vec4(0, 0, -1, 0)));
    c.up = glm::normalize(glm::vec3(m * glm::vec4(0, 1, 0, 0)));
    c.near_plane = camera.znear > 0 ? camera.znear : 0.05f;
    c.far_plane = camera.zfar > c.near_plane ? camera.zfar : c.near_plane * 1e5f;
    c.orthographic = camera.orthographic;
    if (camera.orthographic) {
        c.ortho_half_height = std::abs(camera.ymag);
        c.aspect_ratio = camera.ymag != 0.0f ? std::abs(camera.xmag / camera.ymag) : 0.0f;
    } else {
        c.fov_y_degrees = glm::degrees(camera.yfov);
        c.aspect_ratio = camera.aspect > 0.0f ? camera.aspect : 0.0f;
    }
}

}  // namespace eclat
