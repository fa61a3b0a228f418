#include "assets/gltf_animations.hpp"

#include <cmath>
#include <set>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "assets/gltf_accessors.hpp"

namespace eclat::gltf_detail {

namespace {

const tinygltf::Accessor& accessor_at(GltfContext& ctx, int index, const std::string& p) {
    if (index < 0 || static_cast<std::size_t>(index) >= ctx.model.accessors.size())
        ctx.fail(p, "accessor " + std::to_string(index) + " does not exist");
    return ctx.model.accessors[static_cast<std::size_t>(index)];
}

std::vector<float> read_accessor(GltfContext& ctx, int index, const std::string& p) {
    return read_all_components(ctx.model, index, [&](const std::string&, const std::string& m) { ctx.fail(p, m); });
}

Interpolation interpolation_of(GltfContext& ctx, const std::string& text, const std::string& p) {
    if (text.empty() || text == "LINEAR") return Interpolation::linear;
    if (text == "STEP") return Interpolation::step;
    if (text == "CUBICSPLINE") return Interpolation::cubic_spline;
    ctx.fail(p, "unknown interpolation '" + text + "' (expected LINEAR, STEP or CUBICSPLINE)");
}

// The sampler's key times: SCALAR float, finite, >= 0, strictly increasing.
std::vector<float> read_input(GltfContext& ctx, int index, const std::string& p) {
    const tinygltf::Accessor& a = accessor_at(ctx, index, p);
    if (a.type != TINYGLTF_TYPE_SCALAR || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        ctx.fail(p, "key times must be a SCALAR float accessor");
    std::vector<float> t = read_accessor(ctx, index, p);
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (!std::isfinite(t[k]) || t[k] < 0.0f)
            ctx.fail(p, "key time " + std::to_string(k) + " is " + std::to_string(t[k]) + " (times must be finite and >= 0)");
        if (k > 0 && !(t[k] > t[k - 1]))
            ctx.fail(p, "key times must increase strictly: key " + std::to_string(k) + " (" + std::to_string(t[k]) +
                            " s) is not after key " + std::to_string(k - 1) + " (" + std::to_string(t[k - 1]) + " s)");
    }
    return t;
}

struct PathInfo {
    AnimatedPath path;
    int type;  // accessor type of one value
};

PathInfo path_of(GltfContext& ctx, const std::string& text, const std::string& p) {
    if (text == "translation") return {AnimatedPath::translation, TINYGLTF_TYPE_VEC3};
    if (text == "rotation") return {AnimatedPath::rotation, TINYGLTF_TYPE_VEC4};
    if (text == "scale") return {AnimatedPath::scale, TINYGLTF_TYPE_VEC3};
    if (text == "weights") return {AnimatedPath::weights, TINYGLTF_TYPE_SCALAR};
    ctx.fail(p, "unknown path '" + text + "' (expected translation, rotation, scale or weights)");
}

std::size_t morph_target_count(const GltfAsset& asset, int node) {
    const GltfNode& n = asset.nodes[static_cast<std::size_t>(node)];
    return n.mesh < 0 ? 0 : asset.meshes[static_cast<std::size_t>(n.mesh)].weights.size();
}

void convert_animation(GltfContext& ctx, std::size_t ai, std::vector<AnimationClip>& clips) {
    const tinygltf::Animation& anim = ctx.model.animations[ai];
    const std::string ap = "/animations/" + std::to_string(ai);
    AnimationClip clip;
    clip.name = anim.name.empty() ? "animation " + std::to_string(ai) : anim.name;
    // The width of a sampler's values is known only from the channels using it.
    std::vector<int> sampler_width(anim.samplers.size(), -1);
    std::vector<int> sampler_type(anim.samplers.size(), -1);
    std::set<std::pair<int, AnimatedPath>> targets;
    for (std::size_t ci = 0; ci < anim.channels.size(); ++ci) {
        const tinygltf::AnimationChannel& ch = anim.channels[ci];
        const std::string cp = ap + "/channels/" + std::to_string(ci);
        if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size())
            ctx.fail(cp + "/sampler", "sampler " + std::to_string(ch.sampler) + " does not exist (the animation has " +
                                          std::to_string(anim.samplers.size()) + ")");
        if (ch.target_node < 0) {
            // No node: the channel targets something an extension names (KHR_animation_pointer).
            ctx.warn(cp + "/target", "channel without a node is not played");
            continue;
        }
        if (static_cast<std::size_t>(ch.target_node) >= ctx.asset.nodes.size())
            ctx.fail(cp + "/target/node", "node " + std::to_string(ch.target_node) + " does not exist");
        const PathInfo info = path_of(ctx, ch.target_path, cp + "/target/path");
        if (!targets.insert({ch.target_node, info.path}).second)
            ctx.fail(cp + "/target", "node " + std::to_string(ch.target_node) + " " + ch.target_path +
                                         " is animated by two channels of this animation");
        if (ctx.asset.nodes[static_cast<std::size_t>(ch.target_node)].local.matrix)
            ctx.fail(cp + "/target/node", "node " + std::to_string(ch.target_node) +
                                              " has a matrix; animated nodes must use translation, rotation and scale");
        int width = info.path == AnimatedPath::rotation ? 4 : info.path == AnimatedPath::weights ? 0 : 3;
        if (info.path == AnimatedPath::weights) {
            width = static_cast<int>(morph_target_count(ctx.asset, ch.target_node));
            if (width == 0)
                ctx.fail(cp + "/target/node",
                         "animates the weights of node " + std::to_string(ch.target_node) + ", whose mesh has no morph targets");
        }
        const auto s = static_cast<std::size_t>(ch.sampler);
        if (sampler_width[s] >= 0 && (sampler_width[s] != width || sampler_type[s] != info.type))
            ctx.fail(cp + "/sampler", "sampler " + std::to_string(s) + " is shared by channels of different value types");
        sampler_width[s] = width;
        sampler_type[s] = info.type;
        clip.channels.push_back({static_cast<std::uint32_t>(s), ch.target_node, info.path});
    }
    for (std::size_t si = 0; si < anim.samplers.size(); ++si) {
        const tinygltf::AnimationSampler& in = anim.samplers[si];
        const std::string sp = ap + "/samplers/" + std::to_string(si);
        AnimationSampler out;
        out.interpolation = interpolation_of(ctx, in.interpolation, sp + "/interpolation");
        out.input = read_input(ctx, in.input, sp + "/input");
        if (sampler_width[si] < 0) {  // no channel uses it: checked, kept empty
            clip.samplers.push_back(std::move(out));
            continue;
        }
        out.width = sampler_width[si];
        const tinygltf::Accessor& oa = accessor_at(ctx, in.output, sp + "/output");
        if (oa.type != sampler_type[si])
            ctx.fail(sp + "/output", std::string("values must be ") +
                                         (sampler_type[si] == TINYGLTF_TYPE_VEC3   ? "VEC3"
                                          : sampler_type[si] == TINYGLTF_TYPE_VEC4 ? "VEC4"
                                                                                   : "SCALAR") +
                                         " for the path its channel animates");
        if (oa.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !oa.normalized)
            ctx.fail(sp + "/output", "values must be float or normalized integers");
        const bool cubic = out.interpolation == Interpolation::cubic_spline;
        if (cubic && out.input.size() < 2) ctx.fail(sp + "/input", "CUBICSPLINE needs at least two keys");
        const std::size_t elements_per_key = (sampler_type[si] == TINYGLTF_TYPE_SCALAR ? static_cast<std::size_t>(out.width)
                                                                                       : 1) *
                                             (cubic ? 3 : 1);
        const std::size_t expected = out.input.size() * elements_per_key;
        if (oa.count != expected)
            ctx.fail(sp + "/output",
                     "has " + std::to_string(oa.count) + " elements but " + std::to_string(out.input.size()) + " keys of " +
                         (cubic                      ? "CUBICSPLINE (in-tangent, value, out-tangent)"
                          : in.interpolation.empty() ? "LINEAR"
                                                     : in.interpolation) +
                         (sampler_type[si] == TINYGLTF_TYPE_SCALAR ? " with " + std::to_string(out.width) + " morph targets"
                                                                   : "") +
                         " need " + std::to_string(expected));
        out.output = read_accessor(ctx, in.output, sp + "/output");
        for (float v : out.output)
            if (!std::isfinite(v)) ctx.fail(sp + "/output", "contains a non-finite value");
        clip.duration = std::max(clip.duration, out.input.back());
        clip.samplers.push_back(std::move(out));
    }
    clips.push_back(std::move(clip));
}

}  // namespace

void convert_skins(GltfContext& ctx) {
    const std::size_t node_count = ctx.asset.nodes.size();
    for (std::size_t si = 0; si < ctx.model.skins.size(); ++si) {
        const tinygltf::Skin& in = ctx.model.skins[si];
        const std::string p = "/skins/" + std::to_string(si);
        GltfSkin out;
        out.name = in.name.empty() ? "skin " + std::to_string(si) : in.name;
        if (in.joints.empty()) ctx.fail(p + "/joints", "a skin needs at least one joint");
        std::set<int> seen;
        for (std::size_t j = 0; j < in.joints.size(); ++j) {
            const int node = in.joints[j];
            if (node < 0 || static_cast<std::size_t>(node) >= node_count)
                ctx.fail(p + "/joints/" + std::to_string(j), "node " + std::to_string(node) + " does not exist");
            if (!seen.insert(node).second)
                ctx.fail(p + "/joints/" + std::to_string(j), "node " + std::to_string(node) + " is listed twice");
            out.joints.push_back(node);
        }
        if (in.skeleton >= 0 && static_cast<std::size_t>(in.skeleton) >= node_count)
            ctx.fail(p + "/skeleton", "node " + std::to_string(in.skeleton) + " does not exist");
        out.skeleton = in.skeleton;
        out.inverse_bind.assign(out.joints.size(), glm::mat4(1.0f));
        if (in.inverseBindMatrices >= 0) {
            const std::string ip = p + "/inverseBindMatrices";
            const tinygltf::Accessor& a = accessor_at(ctx, in.inverseBindMatrices, ip);
            if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                ctx.fail(ip, "inverse bind matrices must be a MAT4 float accessor");
            if (a.count < out.joints.size())
                ctx.fail(ip, "has " + std::to_string(a.count) + " matrices but the skin has " +
                                 std::to_string(out.joints.size()) + " joints");
            std::vector<float> m = read_accessor(ctx, in.inverseBindMatrices, ip);
            for (std::size_t j = 0; j < out.joints.size(); ++j) {
                for (int k = 0; k < 16; ++k) {
                    const float v = m[j * 16 + static_cast<std::size_t>(k)];
                    if (!std::isfinite(v)) ctx.fail(ip, "matrix " + std::to_string(j) + " has a non-finite value");
                    glm::value_ptr(out.inverse_bind[j])[k] = v;
                }
            }
        }
        ctx.asset.skins.push_back(std::move(out));
    }
    for (std::size_t ni = 0; ni < ctx.model.nodes.size(); ++ni) {
        const int skin = ctx.model.nodes[ni].skin;
        if (skin < 0) continue;
        const std::string p = "/nodes/" + std::to_string(ni) + "/skin";
        if (static_cast<std::size_t>(skin) >= ctx.asset.skins.size())
            ctx.fail(p, "skin " + std::to_string(skin) + " does not exist");
        GltfNode& node = ctx.asset.nodes[ni];
        if (node.mesh < 0) ctx.fail(p, "a node with a skin needs a mesh");
        node.skin = skin;
        const std::size_t joints = ctx.asset.skins[static_cast<std::size_t>(skin)].joints.size();
        for (const GltfPrimitive& prim : ctx.asset.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
            const MeshData& m = ctx.asset.mesh_data[prim.mesh_data];
            for (const auto* stream : {&m.joints0, &m.joints1})
                for (const glm::u16vec4& j : *stream)
                    for (int c = 0; c < 4; ++c)
                        if (j[c] >= joints)
                            ctx.fail(p, "mesh " + std::to_string(node.mesh) + " names joint " + std::to_string(j[c]) +
                                            " but skin " + std::to_string(skin) + " has " + std::to_string(joints) + " joints");
        }
    }
}

void convert_animations(GltfContext& ctx) {
    auto clips = std::make_shared<std::vector<AnimationClip>>();
    for (std::size_t ai = 0; ai < ctx.model.animations.size(); ++ai) convert_animation(ctx, ai, *clips);
    ctx.asset.animations = std::move(clips);
}

}  // namespace eclat::gltf_detail
