// load_gltf on small valid files written at test time (data: URI buffers, a PNG beside them):
// index widths, non-indexed, strips and fans as CCW lists, normalized (quantized) attributes,
// sparse substitution, node TRS and matrix, roots, generated normals and tangents,
// KHR_texture_transform as T·R·S rows (the spec's examples), two UV sets, skipped modes and the
// default scene.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "assets/gltf_asset.hpp"
#include "assets/image.hpp"
#include "core/error.hpp"
#include "core/transform.hpp"

namespace eclat {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kByte = 5120, kUByte = 5121, kUShort = 5123, kUInt = 5125, kFloat = 5126;

std::string base64(const std::string& in) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const auto b = (std::uint32_t(std::uint8_t(in[i])) << 16) | (std::uint32_t(std::uint8_t(in[i + 1])) << 8) |
                       std::uint8_t(in[i + 2]);
        for (int k = 3; k >= 0; --k) out += table[(b >> (6 * k)) & 63];
    }
    if (i < in.size()) {
        std::uint32_t b = std::uint32_t(std::uint8_t(in[i])) << 16;
        if (i + 1 < in.size()) b |= std::uint32_t(std::uint8_t(in[i + 1])) << 8;
        out += table[(b >> 18) & 63];
        out += table[(b >> 12) & 63];
        out += i + 1 < in.size() ? table[(b >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// A glTF document with one buffer that the helpers append to (each view 4-byte aligned).
class Builder {
public:
    Json doc = {{"asset", {{"version", "2.0"}}}};

    template <typename T>
    int view(const std::vector<T>& values, int stride = 0) {
        return raw_view(values.data(), values.size() * sizeof(T), stride);
    }
    int raw_view(const void* data, std::size_t size, int stride = 0) {
        bin_.resize((bin_.size() + 3) / 4 * 4, '\0');
        Json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", size}};
        if (stride) v["byteStride"] = stride;
        bin_.append(static_cast<const char*>(data), size);
        return push("bufferViews", v);
    }
    int accessor(int view, int component, const char* type, std::size_t count, bool normalized = false) {
        Json a = {{"bufferView", view}, {"componentType", component}, {"type", type}, {"count", count}};
        if (normalized) a["normalized"] = true;
        return push("accessors", a);
    }
    int vec3s(const std::vector<glm::vec3>& v) {
        std::vector<float> f;
        for (auto p : v) f.insert(f.end(), {p.x, p.y, p.z});
        return accessor(view(f), kFloat, "VEC3", v.size());
    }
    int vec2s(const std::vector<glm::vec2>& v) {
        std::vector<float> f;
        for (auto p : v) f.insert(f.end(), {p.x, p.y});
        return accessor(view(f), kFloat, "VEC2", v.size());
    }
    template <typename T>
    int indices(const std::vector<T>& v, int component) {
        return accessor(view(v), component, "SCALAR", v.size());
    }
    int push(const char* array, Json value) {
        doc[array].push_back(std::move(value));
        return static_cast<int>(doc[array].size()) - 1;
    }
    // One mesh of the given primitives, one node showing it, one scene.
    void single_mesh(std::vector<Json> primitives) {
        push("meshes", {{"primitives", primitives}});
        push("nodes", {{"mesh", static_cast<int>(doc["meshes"].size()) - 1}});
        doc["scenes"] = Json::array({{{"nodes", {0}}}});
    }

    fs::path write(const fs::path& dir, const std::string& name) {
        if (!bin_.empty())
            doc["buffers"] = Json::array(
                {{{"byteLength", bin_.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin_)}}});
        fs::path path = dir / name;
        std::ofstream(path, std::ios::binary) << doc.dump(2);
        return path;
    }
    const std::string& bin() const { return bin_; }

private:
    std::string bin_;
};

const std::vector<glm::vec3> kQuad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
// u grows with x, v grows downward (toward -y), as glTF's image-top-left origin has it.
const std::vector<glm::vec2> kQuadUv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};

class GltfLoader : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("eclat-gltf-loader-" + std::to_string(::getpid())) / info->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_.parent_path()); }

    GltfAsset load(Builder& b, const std::string& name = "test.gltf") {
        const fs::path file = b.write(dir_, name);
        try {
            return load_gltf(file);
        } catch (const Error& e) {
            ADD_FAILURE() << e.what();
            throw;
        }
    }
    // A 2x2 PNG beside the file, as image 0 / texture 0.
    void add_texture(Builder& b) {
        save_image_rgba8(dir_ / "tex.png", 2, 2, std::vector<std::uint8_t>(16, 200));
        b.push("images", {{"uri", "tex.png"}});
        b.push("textures", {{"source", 0}});
    }
    static bool has_warning(const GltfAsset& a, const std::string& text) {
        for (const auto& w : a.warnings)
            if (w.find(text) != std::string::npos) return true;
        return false;
    }

    fs::path dir_;
};

glm::vec3 face_normal(const MeshData& m, std::size_t tri) {
    const glm::vec3 a = m.positions[m.indices[3 * tri]], b = m.positions[m.indices[3 * tri + 1]],
                    c = m.positions[m.indices[3 * tri + 2]];
    return glm::normalize(glm::cross(b - a, c - a));
}

void expect_near(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// uv' = (rows[0] · (u, v, 1), rows[1] · (u, v, 1)), as TextureSlot documents it.
glm::vec2 apply(const TextureSlot& s, glm::vec2 uv) {
    const glm::vec3 h(uv, 1.0f);
    return {glm::dot(s.uv_transform[0], h), glm::dot(s.uv_transform[1], h)};
}

// ---- indices and primitive modes ------------------------------------------------------------

TEST_F(GltfLoader, IndicesOfEveryWidth) {
    const std::vector<std::uint32_t> expected = {0, 1, 2, 0, 2, 3};
    for (int component : {kUByte, kUShort, kUInt}) {
        SCOPED_TRACE("componentType " + std::to_string(component));
        Builder b;
        int pos = b.vec3s(kQuad);
        int idx = component == kUByte    ? b.indices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, kUByte)
                  : component == kUShort ? b.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort)
                                         : b.indices(std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}, kUInt);
        b.single_mesh({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}});
        GltfAsset a = load(b);
        ASSERT_EQ(a.mesh_data.size(), 1u);
        EXPECT_EQ(a.mesh_data[0].indices, expected);
        EXPECT_EQ(a.triangle_count, 2u);
    }
}

TEST_F(GltfLoader, NonIndexedPrimitiveUsesVertexOrder) {
    Builder b;
    int pos = b.vec3s({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    b.single_mesh({{{"attributes", {{"POSITION", pos}}}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    EXPECT_EQ(a.mesh_data[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST_F(GltfLoader, TriangleStripBecomesCcwList) {
    // Zigzag v0 (0,1), v1 (0,0), v2 (1,1), v3 (1,0), v4 (2,1): every strip triangle faces +z.
    Builder b;
    int pos = b.vec3s({{0, 1, 0}, {0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {2, 1, 0}});
    b.single_mesh({{{"attributes", {{"POSITION", pos}}}, {"mode", 5}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    const MeshData& m = a.mesh_data[0];
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
    for (std::size_t t = 0; t < m.triangle_count(); ++t) expect_near(face_normal(m, t), {0, 0, 1});
    for (auto n : m.normals) expect_near(n, {0, 0, 1});  // the generated flat normals agree
}

TEST_F(GltfLoader, TriangleFanBecomesCcwList) {
    Builder b;
    int pos = b.vec3s({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}});
    int idx = b.indices(std::vector<std::uint16_t>{0, 1, 2, 3, 4}, kUShort);
    b.single_mesh({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"mode", 6}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    const MeshData& m = a.mesh_data[0];
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    for (std::size_t t = 0; t < m.triangle_count(); ++t) expect_near(face_normal(m, t), {0, 0, 1});
}

TEST_F(GltfLoader, PointsAndLinesSkippedWithWarning) {
    Builder b;
    int pos = b.vec3s(kQuad);
    Json attrs = {{"POSITION", pos}};
    b.single_mesh({{{"attributes", attrs}, {"mode", 0}},
                   {{"attributes", attrs}, {"mode", 1}},
                   {{"attributes", attrs}, {"mode", 3}},
                   {{"attributes", attrs}, {"mode", 4}}});
    GltfAsset a = load(b);
    EXPECT_EQ(a.mesh_data.size(), 1u);
    ASSERT_EQ(a.meshes.size(), 1u);
    EXPECT_EQ(a.meshes[0].primitives.size(), 1u);
    EXPECT_TRUE(has_warning(a, "/meshes/0/primitives/0/mode: mode points is not drawn"));
    EXPECT_TRUE(has_warning(a, "/meshes/0/primitives/1/mode: mode lines is not drawn"));
    EXPECT_TRUE(has_warning(a, "/meshes/0/primitives/2/mode: mode line strip is not drawn"));
    EXPECT_EQ(a.triangle_count, 1u);  // 4 vertices as a list: one whole triangle
}

// ---- attribute data -------------------------------------------------------------------------

TEST_F(GltfLoader, NormalizedAttributesReadAsUnitRange) {
    // KHR_mesh_quantization: u8 and u16 UVs, i8 normals, each element padded to 4 bytes.
    Builder b;
    b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    int pos = b.vec3s(kQuad);
    std::vector<std::uint8_t> uv8 = {0, 0, 0, 0, 255, 0, 0, 0, 255, 255, 0, 0, 0, 128, 0, 0};
    int uv0 = b.accessor(b.view(uv8, 4), kUByte, "VEC2", 4, true);
    std::vector<std::uint16_t> uv16 = {0, 65535, 65535, 65535, 65535, 0, 32768, 0};
    int uv1 = b.accessor(b.view(uv16, 4), kUShort, "VEC2", 4, true);
    std::vector<std::int8_t> n8 = {0, 0, 127, 0, 0, 127, 0, 0, 0, -128, 0, 0, 0, 127, 0, 0};
    int nrm = b.accessor(b.view(n8, 4), kByte, "VEC3", 4, true);
    int idx = b.indices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, kUByte);
    b.single_mesh(
        {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv0}, {"TEXCOORD_1", uv1}}}, {"indices", idx}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    const MeshData& m = a.mesh_data[0];
    ASSERT_EQ(m.uv0.size(), 4u);
    ASSERT_EQ(m.uv1.size(), 4u);
    ASSERT_EQ(m.normals.size(), 4u);
    EXPECT_EQ(m.uv0[0], glm::vec2(0, 0));
    EXPECT_EQ(m.uv0[1], glm::vec2(1, 0));
    EXPECT_EQ(m.uv0[2], glm::vec2(1, 1));
    EXPECT_FLOAT_EQ(m.uv0[3].y, 128.0f / 255.0f);
    EXPECT_EQ(m.uv1[0], glm::vec2(0, 1));
    EXPECT_EQ(m.uv1[2], glm::vec2(1, 0));
    EXPECT_FLOAT_EQ(m.uv1[3].x, 32768.0f / 65535.0f);
    expect_near(m.normals[0], {0, 0, 1});
    expect_near(m.normals[1], {0, 1, 0});
    expect_near(m.normals[2], {0, -1, 0});  // -128 clamps to -1
    EXPECT_EQ(a.extensions_used, std::vector<std::string>{"KHR_mesh_quantization"});
}

TEST_F(GltfLoader, SparseAccessorSubstitutesValues) {
    Builder b;
    int pos = b.vec3s(kQuad);
    int sparse_idx = b.view(std::vector<std::uint8_t>{1, 3});
    int sparse_val = b.view(std::vector<float>{5, 6, 7, 8, 9, 10});
    b.doc["accessors"][pos]["sparse"] = {{"count", 2},
                                         {"indices", {{"bufferView", sparse_idx}, {"componentType", kUByte}}},
                                         {"values", {{"bufferView", sparse_val}}}};
    // No bufferView at all: zeros, then the substitution.
    int uv_idx = b.view(std::vector<std::uint16_t>{2, 0});
    int uv_val = b.view(std::vector<float>{0.25f, 0.75f});
    int uv = b.push("accessors", {{"componentType", kFloat},
                                  {"type", "VEC2"},
                                  {"count", 4},
                                  {"sparse",
                                   {{"count", 1},
                                    {"indices", {{"bufferView", uv_idx}, {"componentType", kUShort}}},
                                    {"values", {{"bufferView", uv_val}}}}}});
    int nrm = b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});  // given, so no vertex is split
    int idx = b.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort);
    b.single_mesh({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}}, {"indices", idx}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    const MeshData& m = a.mesh_data[0];
    ASSERT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(m.positions[1], glm::vec3(5, 6, 7));
    EXPECT_EQ(m.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(m.positions[3], glm::vec3(8, 9, 10));
    EXPECT_EQ(m.uv0, (std::vector<glm::vec2>{{0, 0}, {0, 0}, {0.25f, 0.75f}, {0, 0}}));
}

TEST_F(GltfLoader, ByteStrideInterleavedAttributes) {
    // POSITION and TEXCOORD_0 interleaved in one view, 20 bytes per vertex.
    Builder b;
    std::vector<float> v;
    for (std::size_t i = 0; i < 4; ++i) v.insert(v.end(), {kQuad[i].x, kQuad[i].y, kQuad[i].z, kQuadUv[i].x, kQuadUv[i].y});
    int view = b.view(v, 20);
    int pos = b.accessor(view, kFloat, "VEC3", 4);
    int uv = b.accessor(view, kFloat, "VEC2", 4);
    b.doc["accessors"][uv]["byteOffset"] = 12;
    b.single_mesh({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    EXPECT_EQ(a.mesh_data[0].positions, kQuad);
    EXPECT_EQ(a.mesh_data[0].uv0, kQuadUv);
}

TEST_F(GltfLoader, ExternalBinLoadsLikeDataUri) {
    Builder b;
    int pos = b.vec3s(kQuad);
    int idx = b.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort);
    b.single_mesh({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}});
    b.write(dir_, "unused.gltf");  // sets "buffers"
    std::ofstream(dir_ / "quad data.bin", std::ios::binary) << b.bin();
    b.doc["buffers"][0]["uri"] = "quad%20data.bin";  // percent-encoded, as URIs may be
    const fs::path file = dir_ / "external.gltf";
    std::ofstream(file) << b.doc.dump(2);
    GltfAsset a;
    ASSERT_NO_THROW(a = load_gltf(file));
    ASSERT_EQ(a.mesh_data.size(), 1u);
    EXPECT_EQ(a.mesh_data[0].positions, kQuad);
}

// ---- nodes and scenes -----------------------------------------------------------------------

TEST_F(GltfLoader, NodeTrsAndMatrix) {
    Builder b;
    const float h = std::sqrt(0.5f);
    b.push("nodes", {{"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}, {"scale", {2, 2, 2}}});
    b.push("nodes", {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}});
    b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.nodes.size(), 2u);
    const Transform& t = a.nodes[0].local;
    EXPECT_FALSE(t.matrix.has_value());
    EXPECT_EQ(t.translation, glm::vec3(1, 2, 3));
    EXPECT_NEAR(t.rotation.w, h, 1e-6f);  // glTF stores (x, y, z, w)
    EXPECT_NEAR(t.rotation.y, h, 1e-6f);
    EXPECT_EQ(t.scale, glm::vec3(2));
    // T·R·S: (1,0,0) scaled to (2,0,0), turned 90 degrees about +y to (0,0,-2), moved by (1,2,3).
    const glm::vec4 p = local_matrix(t) * glm::vec4(1, 0, 0, 1);
    expect_near(glm::vec3(p), {1, 2, 1});
    ASSERT_TRUE(a.nodes[1].local.matrix.has_value());
    EXPECT_EQ((*a.nodes[1].local.matrix)[3], glm::vec4(5, 6, 7, 1));  // column-major, as glTF
    expect_near(glm::vec3(local_matrix(a.nodes[1].local) * glm::vec4(1, 1, 1, 1)), {6, 7, 8});
}

TEST_F(GltfLoader, HierarchyRootsAndParents) {
    for (bool with_scene : {true, false}) {
        SCOPED_TRACE(with_scene ? "scene lists the roots" : "no scenes: parentless nodes are the roots");
        Builder b;
        b.push("nodes", {{"name", "a"}, {"children", {1, 2}}});
        b.push("nodes", {{"name", "b"}});
        b.push("nodes", {{"name", "c"}, {"children", {3}}});
        b.push("nodes", {{"name", "d"}});
        b.push("nodes", {{"name", "e"}});
        if (with_scene) b.doc["scenes"] = Json::array({{{"nodes", {4, 0}}}});
        GltfAsset a = load(b);
        ASSERT_EQ(a.nodes.size(), 5u);
        EXPECT_EQ(a.roots, with_scene ? (std::vector<int>{4, 0}) : (std::vector<int>{0, 4}));
        EXPECT_EQ(a.nodes[0].children, (std::vector<int>{1, 2}));
        EXPECT_EQ(a.nodes[0].parent, -1);
        EXPECT_EQ(a.nodes[1].parent, 0);
        EXPECT_EQ(a.nodes[3].parent, 2);
        EXPECT_EQ(a.nodes[4].parent, -1);
        EXPECT_EQ(a.nodes[3].name, "d");
    }
}

TEST_F(GltfLoader, DeepHierarchyLoads) {
    // A chain of 20000 nodes: the cycle check walks each node once.
    Builder b;
    const int n = 20000;
    for (int i = 0; i < n; ++i) b.push("nodes", i + 1 < n ? Json{{"children", {i + 1}}} : Json::object());
    b.doc["scenes"] = Json::array({{{"nodes", {0}}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.nodes.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(a.roots, std::vector<int>{0});
    EXPECT_EQ(a.nodes[n - 1].parent, n - 2);
}

TEST_F(GltfLoader, DefaultSceneChoice) {
    for (int chosen : {-1, 0, 1}) {
        SCOPED_TRACE("scene " + std::to_string(chosen));
        Builder b;
        b.push("nodes", {{"name", "in scene 0"}});
        b.push("nodes", {{"name", "in scene 1"}});
        b.doc["scenes"] = Json::array({{{"nodes", {0}}}, {{"nodes", {1}}}});
        if (chosen >= 0) b.doc["scene"] = chosen;
        GltfAsset a = load(b);
        EXPECT_EQ(a.roots, std::vector<int>{chosen == 1 ? 1 : 0});  // no "scene": the first
    }
}

// ---- generated normals and tangents ---------------------------------------------------------

TEST_F(GltfLoader, MissingNormalsBecomeFlatNormals) {
    Builder b;
    int pos = b.vec3s(kQuad);
    int idx = b.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort);
    b.single_mesh({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    const MeshData& m = a.mesh_data[0];
    ASSERT_EQ(m.normals.size(), m.vertex_count());
    for (auto n : m.normals) expect_near(n, {0, 0, 1});
    EXPECT_TRUE(has_warning(a, "/meshes/0/primitives/0/attributes: no NORMAL: flat normals generated"));
}

TEST_F(GltfLoader, NormalMapWithoutTangentGetsTangents) {
    Builder b;
    add_texture(b);
    b.push("materials", {{"normalTexture", {{"index", 0}}}});
    int pos = b.vec3s(kQuad);
    int nrm = b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    int uv = b.vec2s(kQuadUv);
    int idx = b.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort);
    b.single_mesh(
        {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}}, {"indices", idx}, {"material", 0}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    const MeshData& m = a.mesh_data[0];
    ASSERT_EQ(m.tangents.size(), m.vertex_count());
    for (auto t : m.tangents) {
        expect_near(glm::vec3(t), {1, 0, 0});  // along +u
        EXPECT_EQ(t.w, 1.0f);                  // cross(N, T) * w = +y, the image's up (-v)
    }
}

// ---- materials ------------------------------------------------------------------------------

TEST_F(GltfLoader, TextureTransformIsTrsRowsAsInTheSpecExamples) {
    Builder b;
    add_texture(b);
    b.doc["extensionsUsed"] = {"KHR_texture_transform"};
    const double quarter_turn = 1.57079632679;
    // The spec's first example: "only the lower left quadrant of the source image, rotated
    // clockwise 90°". Its second: offset [0, 1], scale [1, -1] "inverts the T axis".
    Json first = {{"offset", {0, 1}}, {"rotation", quarter_turn}, {"scale", {0.5, 0.5}}};
    Json second = {{"offset", {0, 1}}, {"scale", {1, -1}}};
    Json general = {{"offset", {0.25, -0.5}}, {"rotation", 0.3}, {"scale", {2, 3}}, {"texCoord", 1}};
    b.push("materials",
           {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", first}}}}}}},
            {"normalTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", second}}}}},
            {"occlusionTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", general}}}}}});
    int pos = b.vec3s(kQuad);
    int uv = b.vec2s(kQuadUv);
    int uv1 = b.vec2s(kQuadUv);
    b.single_mesh({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}, {"TEXCOORD_1", uv1}}}, {"material", 0}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.materials.size(), 1u);
    const Material& mat = a.materials[0];

    const TextureSlot& s1 = mat.map(MapKind::base_color);
    expect_near(s1.uv_transform[0], {0, 0.5f, 0});
    expect_near(s1.uv_transform[1], {-0.5f, 0, 1});
    // The unit square lands on the lower-left quadrant, u in [0, 0.5], v in [0.5, 1]; the
    // corner at uv (0, 0) (the image's top-left) goes to the quadrant's bottom-left (0, 1)
    // and (1, 0) to its top-left (0, 0.5): a clockwise quarter turn of the image.
    auto near2 = [](glm::vec2 p, glm::vec2 q) { return glm::length(p - q) < 1e-5f; };
    EXPECT_TRUE(near2(apply(s1, {0, 0}), {0, 1}));
    EXPECT_TRUE(near2(apply(s1, {1, 0}), {0, 0.5f}));
    EXPECT_TRUE(near2(apply(s1, {1, 1}), {0.5f, 0.5f}));
    EXPECT_TRUE(near2(apply(s1, {0, 1}), {0.5f, 1}));

    const TextureSlot& s2 = mat.map(MapKind::normal);
    expect_near(s2.uv_transform[0], {1, 0, 0});
    expect_near(s2.uv_transform[1], {0, -1, 1});  // v' = 1 - v
    EXPECT_EQ(s2.uv_set, 0);

    // T·R·S in general, R = [cos sin; -sin cos] (the reading that gives the example above).
    const TextureSlot& s3 = mat.map(MapKind::occlusion);
    const float c = std::cos(0.3f), s = std::sin(0.3f);
    expect_near(s3.uv_transform[0], {c * 2, s * 3, 0.25f});
    expect_near(s3.uv_transform[1], {-s * 2, c * 3, -0.5f});
    EXPECT_EQ(s3.uv_set, 1);  // the extension's texCoord overrides the textureInfo's
}

TEST_F(GltfLoader, TwoUvSets) {
    Builder b;
    add_texture(b);
    b.push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                         {"occlusionTexture", {{"index", 0}, {"texCoord", 1}, {"strength", 0.5}}}});
    const std::vector<glm::vec2> second = {{0.5f, 0.5f}, {0.75f, 0.5f}, {0.75f, 0.25f}, {0.5f, 0.25f}};
    int pos = b.vec3s(kQuad);
    int uv0 = b.vec2s(kQuadUv);
    int uv1 = b.vec2s(second);
    int idx = b.indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, kUShort);
    b.single_mesh(
        {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv0}, {"TEXCOORD_1", uv1}}}, {"indices", idx}, {"material", 0}}});
    GltfAsset a = load(b);
    ASSERT_EQ(a.mesh_data.size(), 1u);
    EXPECT_EQ(a.mesh_data[0].uv0, kQuadUv);
    EXPECT_EQ(a.mesh_data[0].uv1, second);
    ASSERT_EQ(a.materials.size(), 1u);
    EXPECT_EQ(a.materials[0].map(MapKind::base_color).uv_set, 0);
    EXPECT_EQ(a.materials[0].map(MapKind::occlusion).uv_set, 1);
    EXPECT_FLOAT_EQ(a.materials[0].occlusion_strength, 0.5f);
    EXPECT_EQ(a.meshes[0].primitives[0].material, 0);
}

}  // namespace
}  // namespace eclat
