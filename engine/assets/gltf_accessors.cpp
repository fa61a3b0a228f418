#include "assets/gltf_accessors.hpp"

#include <cstring>

namespace eclat::gltf_detail {

int component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

int component_size(int component) {
    switch (component) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

namespace {

std::string at(const char* array, std::size_t i) { return std::string("/") + array + "/" + std::to_string(i); }

// Checks that `count` elements of `elem` bytes, `stride` apart, starting `offset` bytes into
// bufferView `view`, fit inside it.
void check_range(const tinygltf::Model& model, int view, std::size_t offset, std::size_t stride, std::size_t count,
                 std::size_t elem, const std::string& pointer, const Fail& fail) {
    if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size())
        fail(pointer, "bufferView " + std::to_string(view) + " does not exist (the file has " +
                          std::to_string(model.bufferViews.size()) + ")");
    const auto& bv = model.bufferViews[static_cast<std::size_t>(view)];
    std::size_t end = offset + stride * (count - 1) + elem;
    if (count == 0) end = offset;
    if (end > bv.byteLength || end < offset)
        fail(pointer, "count " + std::to_string(count) + " × stride " + std::to_string(stride) + " from byteOffset " +
                          std::to_string(offset) + " runs past bufferView " + std::to_string(view) + " (" +
                          std::to_string(bv.byteLength) + " bytes)");
}

const std::uint8_t* view_data(const tinygltf::Model& model, int view, std::size_t offset) {
    const auto& bv = model.bufferViews[static_cast<std::size_t>(view)];
    return model.buffers[static_cast<std::size_t>(bv.buffer)].data.data() + bv.byteOffset + offset;
}

std::size_t view_stride(const tinygltf::Model& model, int view, std::size_t elem) {
    std::size_t s = model.bufferViews[static_cast<std::size_t>(view)].byteStride;
    return s == 0 ? elem : s;
}

float decode(const std::uint8_t* p, int component, bool normalized) {
    switch (component) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            auto v = static_cast<std::int8_t>(*p);
            return normalized ? std::max(v / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0f : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return float(v);
        }
        default: return 0.0f;
    }
}

std::uint32_t decode_index(const std::uint8_t* p, int component) {
    switch (component) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

}  // namespace

void validate_buffers(const tinygltf::Model& model, std::size_t max_elements, const Fail& fail) {
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        const auto& bv = model.bufferViews[i];
        if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size())
            fail(at("bufferViews", i) + "/buffer", "buffer " + std::to_string(bv.buffer) + " does not exist");
        std::size_t size = model.buffers[static_cast<std::size_t>(bv.buffer)].data.size();
        if (bv.byteOffset + bv.byteLength > size || bv.byteOffset + bv.byteLength < bv.byteOffset)
            fail(at("bufferViews", i), "byteOffset " + std::to_string(bv.byteOffset) + " + byteLength " +
                                           std::to_string(bv.byteLength) + " runs past buffer " + std::to_string(bv.buffer) +
                                           " (" + std::to_string(size) + " bytes)");
        if (bv.byteStride != 0 && (bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4 != 0))
            fail(at("bufferViews", i) + "/byteStride",
                 "byteStride " + std::to_string(bv.byteStride) + " must be a multiple of 4 in 4..252");
    }
    for (std::size_t i = 0; i < model.accessors.size(); ++i) {
        const auto& a = model.accessors[i];
        std::string p = at("accessors", i);
        int comps = component_count(a.type);
        int csize = component_size(a.componentType);
        if (comps == 0) fail(p + "/type", "unknown accessor type");
        if (csize == 0) fail(p + "/componentType", "unknown componentType " + std::to_string(a.componentType));
        if (a.count == 0) fail(p + "/count", "count must be at least 1");
        if (a.count > max_elements)
            fail(p + "/count", "count " + std::to_string(a.count) + " exceeds the limit of " + std::to_string(max_elements));
        // An accessor without a bufferView is all zeros (plus sparse values): its size is not
        // backed by bytes in the file, so a few bytes of JSON could ask for gigabytes.
        if (a.bufferView < 0 && a.count > kMaxUnbackedElements)
            fail(p + "/count", "count " + std::to_string(a.count) + " without a bufferView exceeds the limit of " +
                                   std::to_string(kMaxUnbackedElements) + " for zero-filled accessors");
        std::size_t elem = static_cast<std::size_t>(comps) * static_cast<std::size_t>(csize);
        if (a.bufferView >= 0) {
            if (static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size())
                fail(p + "/bufferView", "bufferView " + std::to_string(a.bufferView) + " does not exist (the file has " +
                                            std::to_string(model.bufferViews.size()) + ")");
            std::size_t stride = view_stride(model, a.bufferView, elem);
            if (stride < elem)
                fail(p, "bufferView " + std::to_string(a.bufferView) + " byteStride " + std::to_string(stride) +
                            " is smaller than one element (" + std::to_string(elem) + " bytes)");
            if (a.byteOffset % static_cast<std::size_t>(csize) != 0)
                fail(p + "/byteOffset",
                     "byteOffset " + std::to_string(a.byteOffset) + " is not a multiple of the component size");
            check_range(model, a.bufferView, a.byteOffset, stride, a.count, elem, p, fail);
        }
        if (a.sparse.isSparse) {
            std::size_t n = static_cast<std::size_t>(std::max(a.sparse.count, 0));
            if (n == 0 || n > a.count) fail(p + "/sparse/count", "sparse count must be 1.." + std::to_string(a.count));
            int isize = component_size(a.sparse.indices.componentType);
            if (isize == 0 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
                a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
                a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
                fail(p + "/sparse/indices/componentType", "sparse indices must be unsigned byte, short or int");
            check_range(model, a.sparse.indices.bufferView, static_cast<std::size_t>(a.sparse.indices.byteOffset),
                        static_cast<std::size_t>(isize), n, static_cast<std::size_t>(isize), p + "/sparse/indices", fail);
            check_range(model, a.sparse.values.bufferView, static_cast<std::size_t>(a.sparse.values.byteOffset), elem, n, elem,
                        p + "/sparse/values", fail);
            const std::uint8_t* idx = view_data(model, a.sparse.indices.bufferView,
                                                static_cast<std::size_t>(a.sparse.indices.byteOffset));
            for (std::size_t k = 0; k < n; ++k) {
                std::uint32_t target = decode_index(idx + k * static_cast<std::size_t>(isize), a.sparse.indices.componentType);
                if (target >= a.count)
                    fail(p + "/sparse/indices", "sparse index " + std::to_string(target) + " is outside the accessor's " +
                                                    std::to_string(a.count) + " elements");
            }
        }
    }
}

std::vector<glm::vec4> read_floats(const tinygltf::Model& model, int index, const Fail& fail) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        fail("", "accessor " + std::to_string(index) + " does not exist");
    const auto& a = model.accessors[static_cast<std::size_t>(index)];
    int comps = std::min(component_count(a.type), 4);
    int csize = component_size(a.componentType);
    std::size_t elem = static_cast<std::size_t>(component_count(a.type)) * static_cast<std::size_t>(csize);
    std::vector<glm::vec4> out(a.count, glm::vec4(0.0f));
    if (a.bufferView >= 0) {
        const std::uint8_t* base = view_data(model, a.bufferView, a.byteOffset);
        std::size_t stride = view_stride(model, a.bufferView, elem);
        for (std::size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < comps; ++c)
                out[i][c] = decode(base + i * stride + static_cast<std::size_t>(c * csize), a.componentType, a.normalized);
    }
    if (a.sparse.isSparse) {
        int isize = component_size(a.sparse.indices.componentType);
        const std::uint8_t* idx = view_data(model, a.sparse.indices.bufferView,
                                            static_cast<std::size_t>(a.sparse.indices.byteOffset));
        const std::uint8_t* val = view_data(model, a.sparse.values.bufferView,
                                            static_cast<std::size_t>(a.sparse.values.byteOffset));
        for (std::size_t k = 0; k < static_cast<std::size_t>(a.sparse.count); ++k) {
            std::uint32_t target = decode_index(idx + k * static_cast<std::size_t>(isize), a.sparse.indices.componentType);
            for (int c = 0; c < comps; ++c)
                out[target][c] = decode(val + k * elem + static_cast<std::size_t>(c * csize), a.componentType, a.normalized);
        }
    }
    return out;
}

std::vector<float> read_all_components(const tinygltf::Model& model, int index, const Fail& fail) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        fail("", "accessor " + std::to_string(index) + " does not exist");
    const auto& a = model.accessors[static_cast<std::size_t>(index)];
    const std::size_t comps = static_cast<std::size_t>(component_count(a.type));
    const int csize = component_size(a.componentType);
    const std::size_t elem = comps * static_cast<std::size_t>(csize);
    std::vector<float> out(a.count * comps, 0.0f);
    if (a.bufferView >= 0) {
        const std::uint8_t* base = view_data(model, a.bufferView, a.byteOffset);
        std::size_t stride = view_stride(model, a.bufferView, elem);
        for (std::size_t i = 0; i < a.count; ++i)
            for (std::size_t c = 0; c < comps; ++c)
                out[i * comps + c] = decode(base + i * stride + c * static_cast<std::size_t>(csize), a.componentType,
                                            a.normalized);
    }
    if (a.sparse.isSparse) {
        int isize = component_size(a.sparse.indices.componentType);
        const std::uint8_t* idx = view_data(model, a.sparse.indices.bufferView,
                                            static_cast<std::size_t>(a.sparse.indices.byteOffset));
        const std::uint8_t* val = view_data(model, a.sparse.values.bufferView,
                                            static_cast<std::size_t>(a.sparse.values.byteOffset));
        for (std::size_t k = 0; k < static_cast<std::size_t>(a.sparse.count); ++k) {
            std::uint32_t target = decode_index(idx + k * static_cast<std::size_t>(isize), a.sparse.indices.componentType);
            for (std::size_t c = 0; c < comps; ++c)
                out[target * comps + c] = decode(val + k * elem + c * static_cast<std::size_t>(csize), a.componentType,
                                                 a.normalized);
        }
    }
    return out;
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int index, const Fail& fail) {
    std::string p = "/accessors/" + std::to_string(index);
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        fail("", "index accessor " + std::to_string(index) + " does not exist");
    const auto& a = model.accessors[static_cast<std::size_t>(index)];
    if (a.type != TINYGLTF_TYPE_SCALAR ||
        (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        fail(p, "indices must be SCALAR unsigned byte, short or int");
    // Decoded as integers, dense part and sparse substitutions alike: a float holds integers
    // exactly only up to 2^24, and converting 0xFFFFFFFF through one overflows uint32_t.
    // validate_buffers() has checked every range read here.
    const std::size_t csize = static_cast<std::size_t>(component_size(a.componentType));
    std::vector<std::uint32_t> out(a.count, 0);
    if (a.bufferView >= 0) {
        const std::uint8_t* base = view_data(model, a.bufferView, a.byteOffset);
        std::size_t stride = view_stride(model, a.bufferView, csize);
        for (std::size_t i = 0; i < a.count; ++i) out[i] = decode_index(base + i * stride, a.componentType);
    }
    if (a.sparse.isSparse) {
        const std::size_t isize = static_cast<std::size_t>(component_size(a.sparse.indices.componentType));
        const std::uint8_t* idx = view_data(model, a.sparse.indices.bufferView,
                                            static_cast<std::size_t>(a.sparse.indices.byteOffset));
        const std::uint8_t* val = view_data(model, a.sparse.values.bufferView,
                                            static_cast<std::size_t>(a.sparse.values.byteOffset));
        for (std::size_t k = 0; k < static_cast<std::size_t>(a.sparse.count); ++k)
            out[decode_index(idx + k * isize, a.sparse.indices.componentType)] = decode_index(val + k * csize, a.componentType);
    }
    return out;
}

}  // namespace eclat::gltf_detail
