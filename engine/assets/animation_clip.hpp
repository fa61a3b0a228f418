#pragma once
// glTF animation data as Éclat keeps it once loaded and checked (no tinygltf in here), and the
// sampler evaluation of the glTF 2.0 spec (appendix "Interpolation"): STEP, LINEAR (spherical
// for rotations) and CUBICSPLINE (Hermite with the file's in/out tangents).
#include <cstdint>
#include <string>
#include <vector>

namespace eclat {

enum class Interpolation { linear, step, cubic_spline };
enum class AnimatedPath { translation, rotation, scale, weights };

struct AnimationSampler {
    Interpolation interpolation = Interpolation::linear;
    std::vector<float> input;  // key times in seconds, strictly increasing, >= 0
    // Per key, `width` floats; CUBICSPLINE keys hold in-tangent, value, out-tangent (3 × width).
    std::vector<float> output;
    int width = 0;  // 3 translation/scale, 4 rotation (x, y, z, w), morph target count for weights
};

struct AnimationChannel {
    std::uint32_t sampler = 0;  // index into AnimationClip::samplers
    int node = -1;              // glTF node index
    AnimatedPath path = AnimatedPath::translation;
};

struct AnimationClip {
    std::string name;  // the file's, or "animation N"
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f;  // the last key time over all samplers: a clip runs from 0 to it
};

// The sampler's value at time `t` (seconds, clamped to its first and last key) into
// out[0..width). `rotation` interpolates unit quaternions: LINEAR slerps along the shorter arc,
// CUBICSPLINE and every result are normalised.
void sample(const AnimationSampler& sampler, float t, bool rotation, float* out);

// `time` mapped into the clip: wrapped into [0, duration) when looping (as three.js's
// LoopRepeat), clamped to [0, duration] otherwise.
float clip_time(float time, float duration, bool loop);

}  // namespace eclat
