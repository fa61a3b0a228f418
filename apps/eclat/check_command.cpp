// eclat check FILE...: everything a render would check, without GL (unless --shaders), every
// error printed (one line each, the format main uses), exit 2 if any. Quick enough for an
// editor's save hook: textures and glTF images are checked from their headers, never decoded
// (docs/scenes.md says what that checks).
#include <cstdio>

#include "assets/gltf_asset.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "core/file_io.hpp"
#include "core/json.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_through.hpp"
#include "render/offscreen_renderer.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::cli {

namespace {

struct CheckOptions {
    std::vector<std::string> files;
    bool shaders = false;
};

enum class FileKind { scene, pipeline, gltf };

// By extension, then by content: a JSON file with "passes" at the top is a pass graph.
FileKind kind_of(const std::filesystem::path& file) {
    const std::string ext = lowercase_extension(file);
    if (ext == ".gltf" || ext == ".glb") return FileKind::gltf;
    JsonDocument doc = JsonDocument::load(file);
    return doc.root().is_object() && doc.root().contains("passes") ? FileKind::pipeline : FileKind::scene;
}

// The graph-only rules, as a render applies them before compiling.
void check_pipeline(const std::filesystem::path& file) {
    PassGraph graph = load_pass_graph(file);
    apply_pass_throughs(graph);
    compile(graph);
}

// With --shaders: a tiny render compiles every program the frame uses (and checks what only
// GL can: sampler bindings, framebuffer completeness).
void render_tiny(OffscreenRenderer& renderer, const Scene& scene, const std::filesystem::path& pipeline) {
    OffscreenRequest request;
    request.size = {16, 16};
    request.pipeline = pipeline;
    request.frame.view = scene.view;  // the graph's "views" are checked against it
    renderer.render(scene, request);
}

void check_file(const std::filesystem::path& file, const CheckOptions& o, std::vector<Error>& errors,
                std::unique_ptr<OffscreenRenderer>& renderer) {
    auto attempt = [&](auto&& f) {
        try {
            f();
        } catch (const Error& e) {
            errors.push_back(e);
        }
    };
    auto gl = [&]() -> OffscreenRenderer& {
        if (!renderer) renderer = std::make_unique<OffscreenRenderer>();
        return *renderer;
    };
    FileKind kind = FileKind::scene;
    bool readable = true;
    attempt([&] {
        readable = false;
        kind = kind_of(file);
        readable = true;
    });
    if (!readable) return;
    switch (kind) {
        case FileKind::pipeline:
            attempt([&] { check_pipeline(file); });
            if (o.shaders && errors.empty()) attempt([&] { render_tiny(gl(), Scene{}, file); });
            break;
        case FileKind::gltf:
            attempt([&] {
                GltfLoadOptions headers_only;
                headers_only.decode_images = false;
                load_gltf(file, headers_only);
            });
            if (o.shaders && errors.empty())
                attempt([&] {
                    Scene scene = scene_from_gltf(file);
                    render_tiny(gl(), scene, scene.pipeline);
                });
            break;
        case FileKind::scene: {
            std::size_t before = errors.size();
            SceneLoadOptions options;
            options.errors = &errors;
            options.decode_images = o.shaders;  // a render needs the pixels
            Scene scene;
            attempt([&] { scene = load_scene(file, options); });
            std::error_code ec;
            // A missing pipeline file was reported by the load, at the scene's key.
            if (std::filesystem::is_regular_file(scene.pipeline, ec)) attempt([&] { check_pipeline(scene.pipeline); });
            if (o.shaders && errors.size() == before) attempt([&] { render_tiny(gl(), scene, scene.pipeline); });
            break;
        }
    }
}

int run_check(const CheckOptions& o) {
    std::vector<Error> errors;
    std::unique_ptr<OffscreenRenderer> renderer;
    for (const auto& file : o.files) {
        std::vector<Error> found;
        check_file(file, o, found, renderer);
        errors.insert(errors.end(), found.begin(), found.end());
    }
    for (const Error& e : errors) std::fprintf(stderr, "eclat: error: %s\n", e.what());
    return errors.empty() ? kExitOk : kExitBadInput;
}

}  // namespace

Action add_check_command(CLI::App& app) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* cmd =
        app.add_subcommand("check", "Check scenes, pipelines and glTF files without rendering; print every error; exit 2 if any");
    cmd->add_option("files", o->files, "Scene (.json), pipeline (.json with \"passes\") or glTF (.gltf, .glb) files")->required();
    cmd->add_flag("--shaders", o->shaders, "Also compile the shaders a render would use (makes a GL context)");
    return [o] { return run_check(*o); };
}

}  // namespace eclat::cli
