#include "scene/animation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace eclat {

void attach_animation(World& world, const GltfAsset& asset, const std::vector<MeshData>& meshes, std::uint32_t first_mesh,
                      Entity root, const std::vector<Entity>& nodes, const std::vector<std::vector<Entity>>& primitives) {
    for (std::size_t n = 0; n < asset.nodes.size(); ++n) {
        const GltfNode& node = asset.nodes[n];
        if (node.mesh < 0 || !nodes[n]) continue;
        const GltfMesh& mesh = asset.meshes[static_cast<std::size_t>(node.mesh)];
        for (std::size_t k = 0; k < mesh.primitives.size() && k < primitives[n].size(); ++k) {
            const Entity e = primitives[n][k];
            const MeshData& data = meshes[first_mesh + mesh.primitives[k].mesh_data];
            if (!mesh.weights.empty()) {
                MorphWeights w;
                w.weights = node.weights.empty() ? mesh.weights : node.weights;
                for (const MorphTarget& t : data.morph_targets) {
                    glm::vec3 extent(0.0f);
                    for (const glm::vec3& d : t.positions) extent = glm::max(extent, glm::abs(d));
                    w.extent.push_back(extent);
                }
                w.extent.resize(w.weights.size(), glm::vec3(0.0f));
                world.emplace<MorphWeights>(e, std::move(w));
            }
            if (node.skin >= 0 && data.skinned()) {
                const GltfSkin& gs = asset.skins[static_cast<std::size_t>(node.skin)];
                Skin skin;
                for (int j : gs.joints) skin.joints.push_back(nodes[static_cast<std::size_t>(j)]);
                skin.inverse_bind = gs.inverse_bind;
                skin.joint_lo.assign(gs.joints.size(), glm::vec3(std::numeric_limits<float>::max()));
                skin.joint_hi.assign(gs.joints.size(), glm::vec3(-std::numeric_limits<float>::max()));
                auto add = [&](const std::vector<glm::u16vec4>& joints, const std::vector<glm::vec4>& weights) {
                    for (std::size_t v = 0; v < joints.size(); ++v)
                        for (int c = 0; c < 4; ++c) {
                            if (weights[v][c] <= 0.0f) continue;
                            const std::size_t j = joints[v][c];
                            skin.joint_lo[j] = glm::min(skin.joint_lo[j], data.positions[v]);
                            skin.joint_hi[j] = glm::max(skin.joint_hi[j], data.positions[v]);
                        }
                };
                add(data.joints0, data.weights0);
                add(data.joints1, data.weights1);
                skin.joint_matrices.assign(gs.joints.size(), glm::mat4(1.0f));
                world.emplace<Skin>(e, std::move(skin));
            }
        }
    }
    if (asset.animations->empty()) return;
    AnimationPlayer player;
    player.clips = asset.animations;
    player.nodes = nodes;
    player.source = asset.file.string();
    for (const GltfNode& node : asset.nodes) player.rest.push_back(node.local);
    player.morph_entities.resize(asset.nodes.size());
    for (std::size_t n = 0; n < asset.nodes.size(); ++n)
        for (Entity e : primitives[n])
            if (world.has<MorphWeights>(e)) player.morph_entities[n].push_back(e);
    world.emplace<AnimationPlayer>(root, std::move(player));
}

void advance_animations(World& world, float seconds) {
    world.view<AnimationPlayer>().each([&](Entity, AnimationPlayer& p) {
        if (p.playing) p.time += seconds * p.speed;
    });
}

namespace {

void restore_rest_pose(World& world, AnimationPlayer& p, const AnimationClip& clip) {
    for (const AnimationChannel& ch : clip.channels) {
        const Entity e = p.nodes[static_cast<std::size_t>(ch.node)];
        if (ch.path == AnimatedPath::weights) continue;  // every weights channel rewrites all weights
        if (Transform* t = world.try_get<Transform>(e)) *t = p.rest[static_cast<std::size_t>(ch.node)];
    }
}

}  // namespace

void apply_animations(World& world) {
    world.view<AnimationPlayer>().each([&](Entity, AnimationPlayer& p) {
        const std::vector<AnimationClip>& clips = *p.clips;
        if (p.applied_clip != p.clip && p.applied_clip >= 0 && static_cast<std::size_t>(p.applied_clip) < clips.size())
            restore_rest_pose(world, p, clips[static_cast<std::size_t>(p.applied_clip)]);
        p.applied_clip = p.clip;
        if (p.clip < 0 || static_cast<std::size_t>(p.clip) >= clips.size()) return;
        const AnimationClip& clip = clips[static_cast<std::size_t>(p.clip)];
        const float t = clip_time(p.time, clip.duration, p.loop);
        float value[64];
        std::vector<float> weights;
        for (const AnimationChannel& ch : clip.channels) {
            const AnimationSampler& s = clip.samplers[ch.sampler];
            const std::size_t node = static_cast<std::size_t>(ch.node);
            if (ch.path == AnimatedPath::weights) {
                weights.resize(static_cast<std::size_t>(s.width));
                sample(s, t, false, weights.data());
                for (Entity e : p.morph_entities[node]) {
                    MorphWeights& w = world.get<MorphWeights>(e);
                    std::copy_n(weights.begin(), std::min(weights.size(), w.weights.size()), w.weights.begin());
                }
                continue;
            }
            Transform* tr = world.try_get<Transform>(p.nodes[node]);
            if (!tr) continue;
            sample(s, t, ch.path == AnimatedPath::rotation, value);
            switch (ch.path) {
                case AnimatedPath::translation: tr->translation = glm::vec3(value[0], value[1], value[2]); break;
                case AnimatedPath::rotation: tr->rotation = glm::quat(value[3], value[0], value[1], value[2]); break;
                case AnimatedPath::scale: tr->scale = glm::vec3(value[0], value[1], value[2]); break;
                case AnimatedPath::weights: break;
            }
        }
    });
}

void update_skins(World& world) {
    world.view<Skin, WorldTransform>().each([&](Entity, Skin& skin, const WorldTransform& self) {
        const glm::mat4 to_mesh = glm::inverse(self.matrix);
        for (std::size_t j = 0; j < skin.joints.size(); ++j) {
            const WorldTransform* joint = world.try_get<WorldTransform>(skin.joints[j]);
            skin.joint_matrices[j] = to_mesh * (joint ? joint->matrix : glm::mat4(1.0f)) * skin.inverse_bind[j];
        }
    });
}

void pose_scene(Scene& scene) {
    apply_animations(scene.world);
    update_world_transforms(scene.world);
    update_skins(scene.world);
}

int find_clip(const std::vector<AnimationClip>& clips, const std::string& text) {
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (clips[i].name == text) return static_cast<int>(i);
    int index = -1;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, index);
    if (ec == std::errc() && ptr == end && index >= 0 && static_cast<std::size_t>(index) < clips.size()) return index;
    return -1;
}

namespace {

std::string clip_list(const std::vector<AnimationClip>& clips) {
    std::string list;
    for (std::size_t i = 0; i < clips.size(); ++i) list += (i ? ", " : "") + std::to_string(i) + " '" + clips[i].name + "'";
    return list.empty() ? "none" : list;
}

}  // namespace

void choose_animation(AnimationPlayer& p, const AnimationChoice& choice) {
    if (!choice.clip.empty()) {
        const int clip = find_clip(*p.clips, choice.clip);
        if (clip < 0) throw Error({p.source}, "no animation '" + choice.clip + "' (the file has " + clip_list(*p.clips) + ")");
        p.clip = clip;
    } else if (choice.time && p.clip < 0) {
        p.clip = 0;
    }
    if (choice.time) p.time = *choice.time;
}

std::size_t choose_animation(World& world, const AnimationChoice& choice) {
    std::size_t count = 0;
    std::string missing;
    world.view<AnimationPlayer>().each([&](Entity, AnimationPlayer& p) {
        if (!choice.clip.empty() && find_clip(*p.clips, choice.clip) < 0) {
            if (missing.empty()) missing = p.source + " has " + clip_list(*p.clips);
            return;
        }
        choose_animation(p, choice);
        ++count;
    });
    if (!choice.clip.empty() && count == 0)
        throw Error("--animation: no animation '" + choice.clip + "' in the scene" +
                    (missing.empty() ? " (it has no animations)" : " (" + missing + ")"));
    return count;
}

}  // namespace eclat
