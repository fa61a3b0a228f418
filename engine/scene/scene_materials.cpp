// Scene materials: definitions by name across a file and its includes, every key a material
// takes (shared with overrides), textures and the images they name.
#include <future>

#include "assets/material_params.hpp"
#include "core/suggest.hpp"
#include "scene/scene_reader.hpp"

namespace eclat::scene_reading {

// Later definitions of a name replace earlier ones (the including file is seen last); only the
// winner is read, so a library's textures for a replaced material are never opened.
void SceneReader::collect_material_defs(JsonObject materials) {
    for (const auto& [name, value] : materials.json().items()) {
        materials.allow(name);
        scope_.material_defs[name] = {this, &value, materials.pointer_of(name)};
    }
    materials.finish();
}

void SceneReader::read_material(const std::string& name, const Json& value, const std::string& pointer) {
    JsonObject m(doc_, value, pointer);
    Material mat;
    mat.name = name;
    read_material_keys(m, mat, false);
    m.finish();
    scope_.materials[name] = static_cast<std::uint32_t>(scene_.materials.size());
    if (chain_.size() == 1) scene_.file_materials[name] = scope_.materials[name];
    // Named by pointer alone in the file being loaded, with its file when an include or prefab.
    state_.material_pointer[scope_.materials[name]] = chain_.size() == 1 ? m.pointer() : doc_.file() + " " + m.pointer();
    scene_.materials.push_back(std::move(mat));
}

void SceneReader::read_material_keys(JsonObject& m, Material& mat, bool with_toggles, bool keep_maps) {
    // A texture alone should glow as painted (glTF's factor defaults to 0 instead).
    if (m.has("emissiveTexture") && !m.has("emissive")) mat.emissive = glm::vec3(1.0f);
    read_params(m, mat, false);
    for (int k = 0; k < kMapCount; ++k) {
        if (!m.has(kMapKeys[k])) continue;
        if (keep_maps) m.allow(kMapKeys[k]);
        else mat.maps[k] = read_texture(m, kMapKeys[k], static_cast<MapKind>(k));
    }
    read_params(m, mat, true);
    if (with_toggles && m.has("maps")) read_map_toggles(m.object("maps"), mat);
}

// The material parameters (assets/material_params.hpp) with a scene key: those a glTF
// override may also set (`overridable`), or those only a scene material sets. Absent keys
// keep the current value; rows of one scene_group are read from that sub-object ("phong").
void SceneReader::read_params(JsonObject& m, Material& mat, bool overridable) {
    std::string_view group_done;
    for (const MaterialParam& row : material_params()) {
        if (row.scene_key.empty() || row.scene_override != overridable) continue;
        if (row.scene_group.empty()) {
            read_param(m, row, mat);
            continue;
        }
        if (row.scene_group == group_done) continue;
        group_done = row.scene_group;
        const std::string group(row.scene_group);
        if (!m.has(group)) continue;
        JsonObject sub = m.object(group);
        for (const MaterialParam& member : material_params())
            if (member.scene_group == row.scene_group && !member.scene_key.empty()) read_param(sub, member, mat);
        sub.finish();
    }
}

// One row at its scene key, through JsonObject's checked readers (their messages are the
// scene file's, and the glTF door words its own errors alike).
void SceneReader::read_param(JsonObject& o, const MaterialParam& row, Material& mat) {
    const std::string key(row.scene_key);
    const ParamValue current = row.get(mat);
    switch (row.type) {
        case ParamType::number:
            row.set(mat, static_cast<float>(o.number(key, std::get<float>(current), row.min, row.max)));
            break;
        case ParamType::choice:
            if (o.has(key)) {
                int index = o.choice_index(key, 0, choice_names(row));
                row.set(mat, ParamValue(std::in_place_type<int>, row.choices[static_cast<std::size_t>(index)].value));
            }
            break;
        case ParamType::boolean: row.set(mat, o.boolean(key, std::get<bool>(current))); break;
        case ParamType::rgb: row.set(mat, o.vec3(key, std::get<glm::vec3>(current))); break;
        case ParamType::rgba: row.set(mat, o.vec4(key, std::get<glm::vec4>(current))); break;
    }
}

// "maps": {"baseColor": false, ...} switches a map off (or back on) keeping its file.
void SceneReader::read_map_toggles(JsonObject maps, Material& m) {
    m.map(MapKind::base_color).enabled = maps.boolean("baseColor", m.map(MapKind::base_color).enabled);
    m.map(MapKind::occlusion).enabled = maps.boolean("occlusion", m.map(MapKind::occlusion).enabled);
    m.map(MapKind::normal).enabled = maps.boolean("normal", m.map(MapKind::normal).enabled);
    m.map(MapKind::height).enabled = maps.boolean("height", m.map(MapKind::height).enabled);
    m.map(MapKind::emissive).enabled = maps.boolean("emissive", m.map(MapKind::emissive).enabled);
    maps.finish();
}

// A texture is a path string or {"file": path, "uvSet": 0|1, "enabled": bool,
// "wrap": ..., "filter": ..., "mipmaps": ...}.
TextureSlot SceneReader::read_texture(JsonObject& owner, const std::string& key, MapKind kind) {
    TextureSlot slot;
    const Json& v = owner.at(key);
    std::string file;
    std::string pointer = owner.pointer_of(key);
    if (v.is_string()) {
        file = v.get<std::string>();
    } else if (v.is_object()) {
        JsonObject t(doc_, v, pointer);
        file = t.string("file");
        pointer = t.pointer_of("file");
        slot.uv_set = t.integer("uvSet", 0, 0, 1);
        slot.enabled = t.boolean("enabled", true);
        constexpr TextureWrap kWraps[] = {TextureWrap::repeat, TextureWrap::clamp, TextureWrap::mirror};
        constexpr TextureFilter kFilters[] = {TextureFilter::linear, TextureFilter::nearest};
        slot.wrap = kWraps[t.choice_index("wrap", 0, {"repeat", "clamp", "mirror"})];
        slot.wrap_t = slot.wrap;
        slot.filter = kFilters[t.choice_index("filter", 0, {"linear", "nearest"})];
        slot.mipmaps = t.boolean("mipmaps", true);
        t.finish();
    } else {
        owner.fail(key, "expected a texture path or object, found " + json_type_name(v));
    }
    std::filesystem::path path = resolve(file, pointer);
    auto found = state_.image_index.find(path.string());
    std::size_t pending;
    if (found != state_.image_index.end()) {
        pending = found->second;
    } else {
        // Reserve the image's slot now; glTF assets placed later append after it.
        pending = state_.pending.size();
        state_.image_index[path.string()] = pending;
        state_.pending.push_back({path, pointer, &doc_, {}, scene_.images.size()});
        scene_.images.emplace_back();
        scene_.image_files.push_back(path.string());
    }
    state_.pending[pending].uses.push_back({kind, pointer});
    slot.image = static_cast<int>(state_.pending[pending].index);
    return slot;
}

std::uint32_t SceneReader::default_material() {
    if (!state_.default_material) {
        Material m;
        m.name = "(default)";
        state_.default_material = static_cast<std::uint32_t>(scene_.materials.size());
        scene_.materials.push_back(m);
        state_.material_pointer[*state_.default_material] = "(default material)";
    }
    return *state_.default_material;
}

// A map sampled with UV set 1 needs a mesh that has one.
void SceneReader::check_uv_sets(JsonObject& entity, const MeshRenderer& r) const {
    const Material& mat = scene_.materials[r.material];
    const MeshData& mesh = scene_.meshes[r.mesh];
    for (int k = 0; k < kMapCount; ++k) {
        if (mat.maps[k].image >= 0 && mat.maps[k].uv_set == 1 && mesh.uv1.empty())
            entity.fail("material", "material '" + mat.name + "' samples its " + kMapKeys[k] +
                                        " with uvSet 1, but this mesh has only one UV set (see " +
                                        state_.material_pointer.at(r.material) + ")");
    }
}

namespace {

// What each map needs from its file, checked once the image (or its header) is read.
void check_image_use(const ImageData& image, const PendingImage& pending) {
    for (const auto& use : pending.uses) {
        if (is_color_map(use.kind) && image.type != PixelType::u8)
            pending.doc->fail(use.pointer, pending.path.string() +
                                               ": a colour texture (base colour, emissive) must be 8-bit sRGB, this one has " +
                                               (image.type == PixelType::u16 ? "16-bit" : "floating-point") + " pixels");
        if (use.kind == MapKind::normal && image.source_channels < 3)
            pending.doc->fail(use.pointer, pending.path.string() +
                                               ": a normal map needs RGB (tangent-space xyz), this image has " +
                                               std::to_string(image.source_channels) + " channel(s)");
    }
}

}  // namespace

// Every referenced image in parallel; each failure is reported with the JSON pointer of the
// key that named the file (a load stops at the first, in scene order).
void read_images(LoadState& state) {
    const bool decode = state.options.decode_images;
    std::vector<std::future<ImageData>> jobs;
    for (const auto& p : state.pending)
        jobs.push_back(std::async(std::launch::async,
                                  [path = p.path, decode] { return decode ? load_image(path) : load_image_header(path); }));
    auto wait_rest = [&](std::size_t i) {
        for (std::size_t k = i + 1; k < jobs.size(); ++k) jobs[k].wait();
    };
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        const PendingImage& pending = state.pending[i];
        try {
            state.attempt([&] {
                ImageData& image = state.scene.images[pending.index];
                try {
                    image = jobs[i].get();
                } catch (const Error& e) {
                    if (!e.where().pointer.empty()) throw;
                    pending.doc->fail(pending.pointer, e.what());
                }
                check_image_use(image, pending);
            });
        } catch (...) {
            wait_rest(i);
            throw;
        }
    }
}

}  // namespace eclat::scene_reading
