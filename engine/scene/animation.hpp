#pragma once
// glTF animation in the ECS: components and the systems that pose a scene at a time.
//
// Order of systems for one frame (pose_scene() runs 2-5; `eclat view` runs 1 first):
//   1. advance_animations(world, dt)  AnimationPlayer::time += dt × speed (playing players)
//   2. apply_animations(world)        the clip sampled at clip_time() into Transform (T, R, S of
//                                     each targeted node) and MorphWeights
//   3. update_world_transforms(world) the existing propagation (core/transform.hpp)
//   4. update_skins(world)            Skin::joint_matrices from the joints' WorldTransforms
//   5. (on demand) world_bounds()     uses the skinned pose (scene/bounds.cpp)
// The renderer then reads WorldTransform, Skin::joint_matrices and MorphWeights.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "assets/animation_clip.hpp"
#include "assets/gltf_asset.hpp"
#include "core/ecs.hpp"
#include "core/transform.hpp"
#include "scene/scene.hpp"

namespace eclat {

// On the root entity of a glTF placement with animations.
struct AnimationPlayer {
    std::shared_ptr<const std::vector<AnimationClip>> clips;
    std::vector<Entity> nodes;           // glTF node index → its entity
    std::vector<Transform> rest;         // glTF node index → the file's local transform
    std::vector<std::vector<Entity>> morph_entities;  // glTF node index → entities drawing its mesh's primitives
    std::string source;                  // the glTF file, for messages
    int clip = -1;                       // index into *clips; -1 = none, the file's rest pose
    float time = 0.0f;                   // seconds, before wrapping (clip_time())
    float speed = 1.0f;
    bool loop = true;
    bool playing = true;
    int applied_clip = -1;               // the clip apply_animations() last wrote (to restore the rest pose)
};

// On every entity drawing a primitive of a skinned node (glTF 2.0 "Skins").
struct Skin {
    std::vector<Entity> joints;
    std::vector<glm::mat4> inverse_bind;
    // Mesh-space box of the vertices each joint moves (lo > hi where it moves none): the skinned
    // pose lies inside the union of each box through its joint matrix (a convex combination).
    std::vector<glm::vec3> joint_lo, joint_hi;
    // inverse(this entity's world) × world(joint) × inverse_bind, written by update_skins(); the
    // vertex shader applies them before the entity's model-view, so instancing still works.
    std::vector<glm::mat4> joint_matrices;
};

// On every entity drawing a primitive of a mesh with morph targets.
struct MorphWeights {
    std::vector<float> weights;     // one per target: the node's, else the mesh's, then animated
    std::vector<glm::vec3> extent;  // per target, the largest |POSITION delta| per axis (bounds)
};

// Attaches AnimationPlayer (to `root`), Skin and MorphWeights for one placement of `asset`;
// `nodes` maps each glTF node to its entity, `primitives` each node to the entities drawing its
// primitives. Reads the asset's mesh data where append_gltf_resources() moved it: mesh_data i
// is meshes[first_mesh + i].
void attach_animation(World& world, const GltfAsset& asset, const std::vector<MeshData>& meshes, std::uint32_t first_mesh,
                      Entity root, const std::vector<Entity>& nodes, const std::vector<std::vector<Entity>>& primitives);

void advance_animations(World& world, float seconds);
void apply_animations(World& world);
void update_skins(World& world);
// apply_animations, update_world_transforms, update_skins.
void pose_scene(Scene& scene);

// What --animation and --time select, for every AnimationPlayer of the scene: `clip` is a name
// or a 0-based index ("" keeps each player's clip, or its first when `time` is given). Throws
// Error naming the file when no player has that clip. Returns the number of players set.
struct AnimationChoice {
    std::string clip;
    std::optional<float> time;
};
std::size_t choose_animation(World& world, const AnimationChoice& choice);
// The same for one player (a scene file's "animation" key); `where` prefixes the message.
void choose_animation(AnimationPlayer& player, const AnimationChoice& choice);
// The clip `text` names in `clips` (its name, else a 0-based index); -1 when none.
int find_clip(const std::vector<AnimationClip>& clips, const std::string& text);

}  // namespace eclat
