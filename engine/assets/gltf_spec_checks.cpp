#include "assets/gltf_spec_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace eclat::gltf_detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string at(const std::string& array, std::size_t i) { return "/" + array + "/" + std::to_string(i); }

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

const Json* member(const Json& object, const char* key) {
    return object.is_object() && object.contains(key) ? &object.at(key) : nullptr;
}

const Json* member_object(const Json& object, const char* key) {
    const Json* m = member(object, key);
    return m && m->is_object() ? m : nullptr;
}

const Json* member_number(const Json& object, const char* key) {
    const Json* m = member(object, key);
    return m && m->is_number() ? m : nullptr;
}

// "2.0" → (2, 0); false when the text is not MAJOR.MINOR.
bool parse_version(const std::string& text, int& major, int& minor) {
    char tail = 0;
    return std::sscanf(text.c_str(), "%d.%d%c", &major, &minor, &tail) == 2;
}

void check_asset(GltfContext& ctx, const Json& root) {
    const Json* asset = member_object(root, "asset");
    if (!asset) return;  // tinygltf refuses a file without one
    int major = 0, minor = 0;
    const Json* version = member(*asset, "version");
    if (version && version->is_string()) {
        const std::string v = version->get<std::string>();
        if (!parse_version(v, major, minor)) ctx.fail("/asset/version", "'" + v + "' is not a MAJOR.MINOR version");
        if (major != 2) ctx.fail("/asset/version", "glTF " + v + " is not supported (only glTF 2.x; convert 1.0 files to 2.0)");
    }
    const Json* min_version = member(*asset, "minVersion");
    if (min_version && min_version->is_string()) {
        const std::string v = min_version->get<std::string>();
        if (!parse_version(v, major, minor)) ctx.fail("/asset/minVersion", "'" + v + "' is not a MAJOR.MINOR version");
        if (major != 2 || minor > 0) ctx.fail("/asset/minVersion", "the file needs glTF " + v + "; this loader reads glTF 2.0");
    }
}

void check_extension_lists(GltfContext& ctx, const Json& root) {
    const Json* required = member_array(root, "extensionsRequired");
    if (!required) return;
    const Json* used = member_array(root, "extensionsUsed");
    for (std::size_t i = 0; i < required->size(); ++i)
        if (!used || std::find(used->begin(), used->end(), (*required)[i]) == used->end())
            ctx.warn(at("extensionsRequired", i), (*required)[i].dump() + " is not listed in extensionsUsed; treated as used");
}

// Every top-level object's `name` is a string; tinygltf drops any other type.
void check_names(GltfContext& ctx, const Json& root) {
    for (const char* key : {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials", "meshes",
                            "nodes", "samplers", "scenes", "skins", "textures"}) {
        const Json* array = member_array(root, key);
        if (!array) continue;
        for (std::size_t i = 0; i < array->size(); ++i) {
            const Json* name = member((*array)[i], "name");
            if (name && !name->is_string()) ctx.warn(at(key, i) + "/name", "is not a string (" + name->dump() + "); ignored");
        }
    }
}

void check_accessors(GltfContext& ctx, const Json& root) {
    const Json* accessors = member_array(root, "accessors");
    if (!accessors) return;
    for (std::size_t i = 0; i < accessors->size(); ++i) {
        const Json& a = (*accessors)[i];
        const Json* type = member(a, "componentType");
        if (type && type->is_number_integer() && type->get<long long>() == 5124)
            ctx.fail(at("accessors", i) + "/componentType", "5124 (signed int) is not a glTF 2.0 component type");
        const Json* normalized = member(a, "normalized");
        if (normalized && normalized->is_boolean() && normalized->get<bool>() && type && type->is_number_integer() &&
            (type->get<long long>() == 5126 || type->get<long long>() == 5125))
            ctx.warn(at("accessors", i) + "/normalized", std::string("true is not allowed for ") +
                                                             (type->get<long long>() == 5126 ? "float" : "unsigned int") +
                                                             " components; ignored (values read as they are)");
    }
}

void check_meshes(GltfContext& ctx, const Json& root) {
    const Json* meshes = member_array(root, "meshes");
    if (!meshes) return;
    for (std::size_t i = 0; i < meshes->size(); ++i) {
        const Json* prims = member_array((*meshes)[i], "primitives");
        if (prims && prims->empty()) ctx.warn(at("meshes", i) + "/primitives", "is empty; the mesh draws nothing");
    }
}

// The spec: a node's matrix must decompose into translation × rotation × scale. The columns'
// lengths are the scale (one negated when the determinant is negative); what remains must be a
// rotation, and the last row (0, 0, 0, 1).
bool is_trs(const glm::dmat4& m) {
    if (std::abs(m[0][3]) > 1e-6 || std::abs(m[1][3]) > 1e-6 || std::abs(m[2][3]) > 1e-6 || std::abs(m[3][3] - 1.0) > 1e-6)
        return false;
    glm::dmat3 r(m);
    glm::dvec3 s(glm::length(r[0]), glm::length(r[1]), glm::length(r[2]));
    if (glm::determinant(r) < 0) s.x = -s.x;
    if (std::abs(s.x) < 1e-12 || std::abs(s.y) < 1e-12 || std::abs(s.z) < 1e-12) return false;
    r[0] /= s.x;
    r[1] /= s.y;
    r[2] /= s.z;
    const glm::dmat3 should_be_identity = glm::transpose(r) * r;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k)
            if (std::abs(should_be_identity[c][k] - (c == k ? 1.0 : 0.0)) > 1e-4) return false;
    return true;
}

void check_nodes(GltfContext& ctx, const Json& root) {
    const Json* nodes = member_array(root, "nodes");
    if (!nodes) return;
    for (std::size_t i = 0; i < nodes->size(); ++i) {
        const Json& node = (*nodes)[i];
        const std::string p = at("nodes", i);
        const Json* matrix = member_array(node, "matrix");
        if (matrix && (member(node, "translation") || member(node, "rotation") || member(node, "scale")))
            ctx.warn(p + "/matrix", "the node also has translation, rotation or scale; the matrix is used, they are ignored");
        if (matrix && matrix->size() == 16 &&
            std::all_of(matrix->begin(), matrix->end(), [](const Json& v) { return v.is_number(); })) {
            glm::dmat4 m;
            for (int k = 0; k < 16; ++k) glm::value_ptr(m)[k] = (*matrix)[static_cast<std::size_t>(k)].get<double>();
            if (!is_trs(m))
                ctx.warn(p + "/matrix", std::string("is not a translation × rotation × scale") +
                                            (glm::determinant(glm::dmat3(m)) == 0.0 ? " (it is singular)" : "") +
                                            "; used as given");
        }
        const Json* rotation = member_array(node, "rotation");
        if (rotation && rotation->size() == 4 &&
            std::all_of(rotation->begin(), rotation->end(), [](const Json& v) { return v.is_number(); })) {
            double length = 0;
            for (const Json& v : *rotation) length += v.get<double>() * v.get<double>();
            length = std::sqrt(length);
            if (std::abs(length - 1.0) > 1e-3)
                ctx.warn(p + "/rotation", "quaternion of length " + number(length) + ", not 1; normalised");
        }
    }
}

void check_materials(GltfContext& ctx, const Json& root) {
    const Json* materials = member_array(root, "materials");
    if (!materials) return;
    auto in_unit = [&](const Json* values, const std::string& pointer, const char* what_we_do) {
        if (!values) return;
        auto check = [&](const Json& v, const std::string& vp) {
            if (v.is_number() && (v.get<double>() < 0.0 || v.get<double>() > 1.0))
                ctx.warn(vp, number(v.get<double>()) + " is outside [0, 1]; " + what_we_do);
        };
        if (values->is_array())
            for (std::size_t k = 0; k < values->size(); ++k) check((*values)[k], pointer + "/" + std::to_string(k));
        else check(*values, pointer);
    };
    for (std::size_t i = 0; i < materials->size(); ++i) {
        const Json& m = (*materials)[i];
        const std::string p = at("materials", i);
        if (const Json* pbr = member_object(m, "pbrMetallicRoughness")) {
            in_unit(member(*pbr, "baseColorFactor"), p + "/pbrMetallicRoughness/baseColorFactor", "used as given");
            in_unit(member_number(*pbr, "metallicFactor"), p + "/pbrMetallicRoughness/metallicFactor", "clamped");
            in_unit(member_number(*pbr, "roughnessFactor"), p + "/pbrMetallicRoughness/roughnessFactor", "clamped");
        }
        in_unit(member(m, "emissiveFactor"), p + "/emissiveFactor", "used as given");
        if (const Json* occlusion = member_object(m, "occlusionTexture"))
            in_unit(member_number(*occlusion, "strength"), p + "/occlusionTexture/strength", "clamped");
        if (const Json* ext = member_object(m, "extensions"))
            if (const Json* strength = member_object(*ext, "KHR_materials_emissive_strength")) {
                const Json* value = member_number(*strength, "emissiveStrength");
                if (value && value->get<double>() < 0.0)
                    ctx.warn(p + "/extensions/KHR_materials_emissive_strength/emissiveStrength",
                             number(value->get<double>()) + " is negative; used as given");
            }
        const Json* cutoff = member_number(m, "alphaCutoff");
        if (cutoff && cutoff->get<double>() < 0.0)
            ctx.warn(p + "/alphaCutoff", number(cutoff->get<double>()) + " is negative; used as given (nothing is cut)");
    }
}

// A camera without a proper projection cannot draw the file; refused.
void check_cameras(GltfContext& ctx, const Json& root) {
    const Json* cameras = member_array(root, "cameras");
    if (!cameras) return;
    for (std::size_t i = 0; i < cameras->size(); ++i) {
        const std::string p = at("cameras", i);
        auto value = [](const Json* object, const char* key) {
            const Json* v = object ? member_number(*object, key) : nullptr;
            return v ? std::optional<double>(v->get<double>()) : std::nullopt;
        };
        if (const Json* c = member_object((*cameras)[i], "perspective")) {
            const std::string pp = p + "/perspective";
            auto yfov = value(c, "yfov"), znear = value(c, "znear"), zfar = value(c, "zfar"), aspect = value(c, "aspectRatio");
            if (yfov && !(*yfov > 0.0)) ctx.fail(pp + "/yfov", "must be greater than 0, found " + number(*yfov));
            if (znear && !(*znear > 0.0)) ctx.fail(pp + "/znear", "must be greater than 0, found " + number(*znear));
            if (aspect && !(*aspect > 0.0)) ctx.fail(pp + "/aspectRatio", "must be greater than 0, found " + number(*aspect));
            if (znear && zfar && !(*zfar > *znear))
                ctx.fail(pp, "zfar " + number(*zfar) + " must be greater than znear " + number(*znear));
        }
        if (const Json* c = member_object((*cameras)[i], "orthographic")) {
            const std::string op = p + "/orthographic";
            auto xmag = value(c, "xmag"), ymag = value(c, "ymag"), znear = value(c, "znear"), zfar = value(c, "zfar");
            if (xmag && *xmag == 0.0) ctx.fail(op + "/xmag", "must not be 0");
            if (ymag && *ymag == 0.0) ctx.fail(op + "/ymag", "must not be 0");
            if (znear && *znear < 0.0) ctx.fail(op + "/znear", "must not be negative, found " + number(*znear));
            if (znear && zfar && !(*zfar > *znear))
                ctx.fail(op, "zfar " + number(*zfar) + " must be greater than znear " + number(*znear));
        }
    }
}

// A spot cone must open outwards: 0 ≤ inner < outer ≤ π/2 (the falloff divides by their cosines'
// difference).
void check_lights(GltfContext& ctx, const Json& root) {
    const Json* ext = member_object(root, "extensions");
    const Json* punctual = ext ? member_object(*ext, "KHR_lights_punctual") : nullptr;
    const Json* lights = punctual ? member_array(*punctual, "lights") : nullptr;
    if (!lights) return;
    for (std::size_t i = 0; i < lights->size(); ++i) {
        const std::string p = "/extensions/KHR_lights_punctual/lights/" + std::to_string(i);
        const Json& light = (*lights)[i];
        const Json* type = member(light, "type");
        if (type && !(type->is_string() && (*type == "directional" || *type == "point" || *type == "spot")))
            ctx.warn(p + "/type", type->dump() + " is not directional, point or spot; drawn as a point light");
        const Json* intensity = member_number(light, "intensity");
        if (intensity && intensity->get<double>() < 0.0)
            ctx.warn(p + "/intensity", number(intensity->get<double>()) + " is negative; used as given (the light darkens)");
        const Json* range = member_number(light, "range");
        // The shaders apply the range window only for range > 0, so any other value means none.
        if (range && !(range->get<double>() > 0.0))
            ctx.warn(p + "/range", "must be greater than 0, found " + number(range->get<double>()) + "; no range applied");
        const Json* color = member_array(light, "color");
        for (std::size_t k = 0; color && k < color->size(); ++k)
            if ((*color)[k].is_number() && ((*color)[k].get<double>() < 0.0 || (*color)[k].get<double>() > 1.0))
                ctx.warn(p + "/color/" + std::to_string(k),
                         number((*color)[k].get<double>()) + " is outside [0, 1]; used as given");
        const Json* spot = member_object(light, "spot");
        if (!spot) continue;
        const Json* inner_json = member_number(*spot, "innerConeAngle");
        const Json* outer_json = member_number(*spot, "outerConeAngle");
        const double inner = inner_json ? inner_json->get<double>() : 0.0;
        const double outer = outer_json ? outer_json->get<double>() : kPi / 4.0;
        if (inner < 0.0) ctx.fail(p + "/spot/innerConeAngle", "must not be negative, found " + number(inner));
        if (!(outer > inner) || outer > kPi / 2.0)
            ctx.fail(p + "/spot/outerConeAngle",
                     "must be greater than innerConeAngle (" + number(inner) + ") and at most π/2, found " + number(outer));
    }
}

}  // namespace

void check_spec_rules(GltfContext& ctx) {
    const Json& root = ctx.source.json.root();
    check_asset(ctx, root);
    check_extension_lists(ctx, root);
    check_names(ctx, root);
    check_accessors(ctx, root);
    check_meshes(ctx, root);
    check_nodes(ctx, root);
    check_materials(ctx, root);
    check_cameras(ctx, root);
    check_lights(ctx, root);
}

}  // namespace eclat::gltf_detail
