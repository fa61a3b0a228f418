#pragma once
// Checked access to glTF binary data (internal to engine/assets). Every range is validated
// against its bufferView and buffer before a byte is read; errors name the JSON pointer.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "assets/gltf_tinygltf.hpp"

namespace eclat::gltf_detail {

// Raised through `fail(pointer, message)` so the loader can add file and line:col.
using Fail = std::function<void(const std::string& pointer, const std::string& message)>;

// Zero-filled (bufferView-less) accessors may have at most this many elements (64 MiB as vec4).
inline constexpr std::size_t kMaxUnbackedElements = std::size_t{1} << 22;

int component_count(int type);     // SCALAR 1 ... MAT4 16; 0 if unknown
int component_size(int component);  // bytes; 0 if unknown

// Checks every bufferView against its buffer and every accessor (dense and sparse parts)
// against its bufferViews, plus element counts against `max_elements`.
void validate_buffers(const tinygltf::Model& model, std::size_t max_elements, const Fail& fail);

// Reads accessor `index` as floats, up to 4 components per element (normalized integers are
// mapped to [0, 1] / [-1, 1] as the spec says; sparse substitutions applied).
std::vector<glm::vec4> read_floats(const tinygltf::Model& model, int index, const Fail& fail);

// Reads accessor `index` as floats with every component of every element (MAT4: 16, column
// major), converted as read_floats() does.
std::vector<float> read_all_components(const tinygltf::Model& model, int index, const Fail& fail);

// Reads an index accessor (unsigned byte, short or int scalars).
std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int index, const Fail& fail);

}  // namespace eclat::gltf_detail
