#include "scene/scene_loader.hpp"

#include <algorithm>

#include "core/paths.hpp"
#include "graph/camera_exposure.hpp"
#include "scene/animation.hpp"
#include "scene/scene_cameras.hpp"
#include "scene/scene_reader.hpp"

namespace eclat {

std::filesystem::path default_pipeline_path() { return data_directory() / "scenes" / "pipelines" / "forward.json"; }

namespace scene_reading {

SceneReader::SceneReader(const JsonDocument& doc, Scene& scene, LoadState& state, Scope& scope, std::vector<std::string> chain)
    : doc_(doc),
      scene_(scene),
      state_(state),
      scope_(scope),
      chain_(std::move(chain)),
      base_(std::filesystem::path(doc.file()).parent_path()) {}

// Every path a scene names (pipeline, includes, prefabs, textures, glTF files) passes here:
// relative to this file's folder, confined to the load's roots (core/path_policy.hpp), which
// includes and prefabs share with the top-level file. A refusal fails at `pointer`, naming the
// path as written and as resolved, before the file is opened.
std::filesystem::path SceneReader::resolve(const std::string& named, const std::string& pointer) const {
    ResolvedPath r = state_.paths.resolve(base_, named);
    if (!r.refusal.empty()) doc_.fail(pointer, r.refusal);
    return r.path;
}

const JsonDocument& LoadState::document(const std::filesystem::path& path, const JsonDocument& from, const std::string& pointer,
                                        const std::vector<std::string>& chain) {
    const std::string key = path.string();
    if (std::find(chain.begin(), chain.end(), key) != chain.end()) {
        // Spell the loop from its first file back to itself: a.json → b.json → a.json.
        std::string text;
        for (auto it = std::find(chain.begin(), chain.end(), key); it != chain.end(); ++it)
            text += std::filesystem::path(*it).lexically_relative(top_directory).string() + " → ";
        from.fail(pointer, "cycle: " + text + path.lexically_relative(top_directory).string());
    }
    auto found = documents.find(key);
    if (found != documents.end()) return *found->second;
    std::unique_ptr<JsonDocument> doc;
    try {
        doc = std::make_unique<JsonDocument>(JsonDocument::load(path));
    } catch (const Error& e) {
        if (e.where().line > 0) throw;  // a syntax error: its own file:line:col says more
        from.fail(pointer, e.what());
    }
    scene.dependencies.push_back(path);
    return *documents.emplace(key, std::move(doc)).first->second;
}

void SceneReader::read() {
    std::vector<SceneReader*> files;  // includes first, this file last
    std::vector<std::unique_ptr<SceneReader>> owned;
    gather(files, owned);
    for (SceneReader* f : files) f->read_settings();
    for (const auto& [name, def] : scope_.material_defs)
        state_.attempt([&, &name = name, &def = def] { def.reader->read_material(name, *def.value, def.pointer); });
    for (SceneReader* f : files) f->read_entities();
    for (SceneReader* f : files) state_.attempt([f] { f->finish_root(); });
}

// This file's includes, each before the file that names it, depth first.
void SceneReader::gather(std::vector<SceneReader*>& files, std::vector<std::unique_ptr<SceneReader>>& owned) {
    state_.attempt([&] {
        root_.emplace(doc_, doc_.root(), "");
        if (!root_->has("include")) return;
        const Json& list = root_->at("include");
        if (!list.is_array()) root_->fail("include", "expected an array of scene file names, found " + json_type_name(list));
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string pointer = "/include/" + std::to_string(i);
            state_.attempt([&] {
                if (!list[i].is_string()) doc_.fail(pointer, "expected a scene file name, found " + json_type_name(list[i]));
                std::filesystem::path path = resolve(list[i].get<std::string>(), pointer);
                const JsonDocument& doc = state_.document(path, doc_, pointer, chain_);
                std::vector<std::string> chain = chain_;
                chain.push_back(path.string());
                auto reader = std::make_unique<SceneReader>(doc, scene_, state_, scope_, std::move(chain));
                SceneReader* r = reader.get();
                owned.push_back(std::move(reader));
                r->gather(files, owned);
            });
        }
    });
    files.push_back(this);
}

// Top-level settings, in file order so the including file (read last) wins. A prefab reads
// only its materials: its camera and the rest belong to the file when rendered alone.
void SceneReader::read_settings() {
    if (!root_) return;  // gather failed on this file (check mode)
    JsonObject& root = *root_;
    root.allow("$schema");
    root.allow("include");
    root.allow("entities");
    state_.attempt([&] { root.string("description", ""); });
    if (root.has("materials")) state_.attempt([&] { collect_material_defs(root.object("materials")); });
    if (scope_.prefab) {
        for (const char* key : {"pipeline", "camera", "cameras", "ambient", "view", "maps", "displacement", "exposure", "tonemap",
                                "shadows", "look"})
            root.allow(key);
        return;
    }
    if (root.has("pipeline")) {
        state_.attempt([&] {
            scene_.pipeline = resolve(root.string("pipeline"), "/pipeline");
            std::error_code ec;
            if (!std::filesystem::is_regular_file(scene_.pipeline, ec))
                root.fail("pipeline", "pipeline file not found: " + scene_.pipeline.string());
        });
    }
    if (root.has("camera")) {
        state_.scene_camera_given = true;
        state_.attempt([&] { read_camera(root.object("camera"), scene_.camera); });
    }
    if (root.has("cameras")) state_.attempt([&] { read_cameras(root.object("cameras")); });
    if (root.has("ambient")) {
        state_.attempt([&] { read_ambient(root.object("ambient"), scene_.ambient); });
    }
    if (root.has("view")) {
        state_.attempt([&] { scene_.view = *parse_view_mode(root.choice("view", "lit", view_mode_names())); });
    }
    if (root.has("maps")) {
        state_.attempt([&] {
            JsonObject maps = root.object("maps");
            scene_.maps.occlusion = maps.boolean("occlusion", true);
            scene_.maps.normal = maps.boolean("normal", true);
            scene_.maps.height = maps.boolean("height", true);
            maps.finish();
        });
    }
    if (root.has("displacement")) {
        state_.attempt([&] {
            // The scene-wide mode: the material row's choices, parsed straight to the enum.
            const MaterialParam& row = material_param("displacement");
            int index = root.choice_index("displacement", 0, choice_names(row));
            scene_.displacement = static_cast<Displacement>(row.choices[static_cast<std::size_t>(index)].value);
        });
    }
    if (root.has("exposure")) {
        state_.attempt([&] {
            scene_.display.exposure = static_cast<float>(root.number("exposure", -kMaxExposureStops, kMaxExposureStops));
        });
    }
    if (root.has("exposure_camera")) state_.attempt([&] { scene_.display.exposure = read_exposure_camera(root); });
    if (root.has("tonemap") || root.has("look")) state_.attempt([&] { read_tonemap_and_look(root, scene_.display); });
    if (root.has("shadows")) state_.attempt([&] { scene_.shadows = root.boolean("shadows", true); });
}

void SceneReader::read_camera(JsonObject camera, CameraSettings& c) const {
    c.position = camera.vec3("position", c.position);
    c.target = camera.vec3("target", c.target);
    c.up = camera.vec3("up", c.up);
    c.fov_y_degrees = static_cast<float>(camera.number("fovY", c.fov_y_degrees, 1.0, 179.0));
    c.near_plane = static_cast<float>(camera.number("near", c.near_plane, 1e-6, 1e6));
    c.far_plane = static_cast<float>(camera.number("far", c.far_plane, 1e-6, 1e9));
    if (c.far_plane <= c.near_plane) camera.fail("far", "far plane must be beyond the near plane");
    if (glm::length(c.position - c.target) < 1e-6f) camera.fail("target", "camera target equals its position");
    camera.finish();
}

void SceneReader::read_ambient(JsonObject ambient, AmbientLight& a) const {
    a.color = ambient.vec3("color", a.color);
    a.intensity = static_cast<float>(ambient.number("intensity", a.intensity, 0.0, 1e6));
    ambient.finish();
}

// "cameras": {"name": {camera}}: by name, a later file's camera replacing an earlier one's.
void SceneReader::read_cameras(JsonObject cameras) {
    for (const auto& [name, value] : cameras.json().items()) {
        cameras.allow(name);
        state_.attempt([&, &name = name, &value = value] {
            NamedCamera named{name, {}, CameraSettings{}};
            read_camera(JsonObject(doc_, value, cameras.pointer_of(name)), named.settings);
            auto same = std::find_if(scene_.cameras.begin(), scene_.cameras.end(),
                                     [&](const NamedCamera& c) { return c.name == name; });
            if (same != scene_.cameras.end()) *same = std::move(named);
            else scene_.cameras.push_back(std::move(named));
        });
    }
}

void SceneReader::read_entities() {
    if (!root_ || !root_->has("entities")) return;
    state_.attempt([&] {
        const Json& list = root_->at("entities");
        if (!list.is_array()) root_->fail("entities", "expected an array of entities, found " + json_type_name(list));
        for (std::size_t i = 0; i < list.size(); ++i)
            state_.attempt([&] { read_entity(list[i], "/entities/" + std::to_string(i), scope_.parent); });
    });
}

void SceneReader::finish_root() {
    if (root_) root_->finish();
}

void SceneReader::finish_scene() {
    if (scene_.pipeline.empty()) scene_.pipeline = default_pipeline_path();
    read_images(state_);
    pose_scene(scene_);  // each placement's "animation" (or its rest pose), skins after
    add_gltf_cameras(scene_, state_.gltf_cameras);
    scene_.gltf_camera_nodes = !state_.gltf_cameras.empty();
    if (state_.gltf_camera.found) follow_gltf_camera(scene_, state_.gltf_camera.node, state_.gltf_camera.camera);
}

}  // namespace scene_reading

Scene load_scene(const std::filesystem::path& file, const SceneLoadOptions& options) {
    return load_scene(JsonDocument::load(file), options);
}

Scene load_scene(const JsonDocument& doc, const SceneLoadOptions& options) {
    using namespace scene_reading;
    const std::filesystem::path file = doc.file();
    Scene scene;
    scene.file = file;
    LoadState state(scene, options);
    state.paths = PathPolicy::for_file(file);
    const std::filesystem::path top = std::filesystem::path(doc.file()).lexically_normal();
    state.top_directory = top.parent_path();
    Scope scope;
    SceneReader reader(doc, scene, state, scope, {top.string()});
    reader.read();
    reader.finish_scene();
    return scene;
}

}  // namespace eclat
