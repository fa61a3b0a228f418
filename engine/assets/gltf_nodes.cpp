#include "assets/gltf_nodes.hpp"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "assets/gltf_accessors.hpp"

namespace eclat::gltf_detail {

namespace {

void read_instances(GltfContext& ctx, const tinygltf::Value& ext, GltfNode& out, const std::string& p) {
    if (!ext.Has("attributes")) return;
    const tinygltf::Value& attrs = ext.Get("attributes");
    auto read = [&](const char* name) -> std::vector<glm::vec4> {
        if (!attrs.Has(name)) return {};
        std::string ap = p + "/attributes/" + name;
        return read_floats(ctx.model, attrs.Get(name).GetNumberAsInt(),
                           [&](const std::string&, const std::string& m) { ctx.fail(ap, m); });
    };
    auto t = read("TRANSLATION"), r = read("ROTATION"), s = read("SCALE");
    std::size_t count = std::max({t.size(), r.size(), s.size()});
    if ((!t.empty() && t.size() != count) || (!r.empty() && r.size() != count) || (!s.empty() && s.size() != count))
        ctx.fail(p + "/attributes", "instance attributes have different counts");
    for (std::size_t i = 0; i < count; ++i) {
        Transform tr;
        if (!t.empty()) tr.translation = glm::vec3(t[i]);
        if (!r.empty()) tr.rotation = glm::normalize(glm::quat(r[i].w, r[i].x, r[i].y, r[i].z));
        if (!s.empty()) tr.scale = glm::vec3(s[i]);
        out.instances.push_back(local_matrix(tr));
    }
}

}  // namespace

void convert_cameras_and_lights(GltfContext& ctx) {
    for (const auto& c : ctx.model.cameras) {
        GltfCamera out;
        out.name = c.name;
        out.orthographic = c.type == "orthographic";
        if (out.orthographic) {
            out.xmag = static_cast<float>(c.orthographic.xmag);
            out.ymag = static_cast<float>(c.orthographic.ymag);
            out.znear = static_cast<float>(c.orthographic.znear);
            out.zfar = static_cast<float>(c.orthographic.zfar);
        } else {
            out.yfov = static_cast<float>(c.perspective.yfov);
            out.aspect = static_cast<float>(c.perspective.aspectRatio);
            out.znear = static_cast<float>(c.perspective.znear);
            out.zfar = static_cast<float>(c.perspective.zfar);
        }
        ctx.asset.cameras.push_back(out);
    }
    for (const auto& l : ctx.model.lights) {
        GltfLight out;
        out.name = l.name;
        out.type = l.type == "directional" ? GltfLight::Type::directional
                   : l.type == "spot"      ? GltfLight::Type::spot
                                           : GltfLight::Type::point;
        if (l.color.size() == 3) out.color = glm::vec3(l.color[0], l.color[1], l.color[2]);
        out.intensity = static_cast<float>(l.intensity);
        out.range = static_cast<float>(l.range);
        out.inner_cone = static_cast<float>(l.spot.innerConeAngle);
        out.outer_cone = static_cast<float>(l.spot.outerConeAngle);
        ctx.asset.lights.push_back(out);
    }
}

void convert_nodes(GltfContext& ctx) {
    const tinygltf::Model& model = ctx.model;
    std::vector<GltfNode>& nodes = ctx.asset.nodes;
    const std::size_t n = model.nodes.size();
    nodes.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const tinygltf::Node& node = model.nodes[i];
        std::string p = "/nodes/" + std::to_string(i);
        GltfNode& out = nodes[i];
        out.name = node.name.empty() ? "node " + std::to_string(i) : node.name;
        if (node.matrix.size() == 16) {
            glm::mat4 m;
            for (int k = 0; k < 16; ++k) glm::value_ptr(m)[k] = static_cast<float>(node.matrix[static_cast<std::size_t>(k)]);
            out.local.matrix = m;
        } else {
            if (node.translation.size() == 3)
                out.local.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
            if (node.rotation.size() == 4)
                out.local.rotation = glm::normalize(
                    glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                              static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2])));
            if (node.scale.size() == 3) out.local.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
        }
        if (node.mesh >= 0) {
            if (static_cast<std::size_t>(node.mesh) >= model.meshes.size())
                ctx.fail(p + "/mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
            out.mesh = node.mesh;
        }
        if (node.camera >= 0) {
            if (static_cast<std::size_t>(node.camera) >= model.cameras.size())
                ctx.fail(p + "/camera", "camera " + std::to_string(node.camera) + " does not exist");
            out.camera = node.camera;
        }
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end() && light->second.Has("light")) {
            int li = light->second.Get("light").GetNumberAsInt();
            if (li < 0 || static_cast<std::size_t>(li) >= model.lights.size())
                ctx.fail(p + "/extensions/KHR_lights_punctual/light", "light " + std::to_string(li) + " does not exist");
            out.light = li;
        }
        auto inst = node.extensions.find("EXT_mesh_gpu_instancing");
        if (inst != node.extensions.end()) read_instances(ctx, inst->second, out, p + "/extensions/EXT_mesh_gpu_instancing");
        if (!node.weights.empty()) {
            const std::size_t targets = out.mesh < 0 ? 0 : ctx.asset.meshes[static_cast<std::size_t>(out.mesh)].weights.size();
            if (node.weights.size() != targets)
                ctx.fail(p + "/weights", "has " + std::to_string(node.weights.size()) + " weights but its mesh has " +
                                             std::to_string(targets) + " morph targets");
            for (double w : node.weights) out.weights.push_back(static_cast<float>(w));
        }
        for (std::size_t c = 0; c < node.children.size(); ++c) {
            int child = node.children[c];
            std::string cp = p + "/children/" + std::to_string(c);
            if (child < 0 || static_cast<std::size_t>(child) >= n)
                ctx.fail(cp, "node " + std::to_string(child) + " does not exist");
            if (static_cast<std::size_t>(child) == i) ctx.fail(cp, "a node cannot be its own child");
            if (nodes[static_cast<std::size_t>(child)].parent >= 0)
                ctx.fail(cp, "node " + std::to_string(child) + " already has parent " +
                                 std::to_string(nodes[static_cast<std::size_t>(child)].parent) +
                                 " (the node graph must be a tree)");
            nodes[static_cast<std::size_t>(child)].parent = static_cast<int>(i);
            out.children.push_back(child);
        }
    }
    // Cycles: every node has at most one parent, so the walk up from a node reaches a root, a
    // node already known to reach one, or a node of this same walk (a cycle). Each node is
    // walked once: O(n) however deep the tree.
    auto parent_of = [&](int node) { return nodes[static_cast<std::size_t>(node)].parent; };
    std::vector<char> state(n, 0);  // 0 not walked yet, 1 on the current walk, 2 reaches a root
    for (std::size_t i = 0; i < n; ++i) {
        int at = static_cast<int>(i);
        for (; at >= 0 && state[static_cast<std::size_t>(at)] == 0; at = parent_of(at)) state[static_cast<std::size_t>(at)] = 1;
        if (at >= 0 && state[static_cast<std::size_t>(at)] == 1)
            ctx.fail("/nodes/" + std::to_string(i), "node hierarchy has a cycle");
        for (at = static_cast<int>(i); at >= 0 && state[static_cast<std::size_t>(at)] == 1; at = parent_of(at))
            state[static_cast<std::size_t>(at)] = 2;
    }
    std::vector<int>& roots = ctx.asset.roots;
    int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (!model.scenes.empty()) {
        if (static_cast<std::size_t>(scene) >= model.scenes.size())
            ctx.fail("/scene", "scene " + std::to_string(scene) + " does not exist");
        const auto& scene_roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
        for (std::size_t r = 0; r < scene_roots.size(); ++r) {
            const std::string rp = "/scenes/" + std::to_string(scene) + "/nodes/" + std::to_string(r);
            if (scene_roots[r] < 0 || static_cast<std::size_t>(scene_roots[r]) >= n)
                ctx.fail(rp, "node " + std::to_string(scene_roots[r]) + " does not exist");
            if (nodes[static_cast<std::size_t>(scene_roots[r])].parent >= 0) ctx.fail(rp, "a scene root must not have a parent");
            if (std::find(roots.begin(), roots.end(), scene_roots[r]) != roots.end()) {
                ctx.warn(rp, "node " + std::to_string(scene_roots[r]) + " is listed twice; drawn once");
                continue;
            }
            roots.push_back(scene_roots[r]);
        }
    } else {
        for (std::size_t i = 0; i < n; ++i)
            if (nodes[i].parent < 0) roots.push_back(static_cast<int>(i));
    }
}

}  // namespace eclat::gltf_detail
