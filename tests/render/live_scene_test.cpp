// `eclat view`'s reload logic (apps/cli_support/live_scene) with the scene's CPU copies freed as
// they reach the GPU (LiveSceneOptions::release_cpu_copies, what `eclat view` sets): the copies
// are gone, a pass-graph edit draws what a fresh renderer of the same files draws, and a reload
// whose first frame fails brings back the state before without needing the freed copies.
#include <unistd.h>

#include <fstream>
#include <string>

#include "graph/pass_graph_parse.hpp"
#include "live_scene.hpp"
#include "render_fixture.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::test {
namespace {

namespace fs = std::filesystem;

constexpr glm::ivec2 kSize{160, 90};

std::string read_text(const fs::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& file, const std::string& text) {
    // By rename, as editors save: a reader never sees half a file.
    const fs::path tmp = file.string() + ".tmp";
    std::ofstream(tmp) << text;
    fs::rename(tmp, file);
}

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
    std::string text = read_text(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << file;
    text.replace(at, from.size(), to);
    write_text(file, text);
}

// A project of its own: scenes/lab/phong.json as scene.json, the shipped pipelines and shaders
// copied beside it, and the forward pass's phong.frag taken from the copy ("../shaders/..."), so
// the test can edit both.
struct Project {
    fs::path dir, scene, phong_frag;

    explicit Project(const std::string& name) {
        dir = fs::temp_directory_path() / ("eclat-live-scene-" + name + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir / ".git");  // the project root (core/path_policy.hpp)
        fs::copy(source_path("scenes/pipelines"), dir / "pipelines", fs::copy_options::recursive);
        fs::copy(source_path("shaders"), dir / "shaders", fs::copy_options::recursive);
        fs::copy_file(source_path("assets/textures/rock/basecolor.png"), dir / "basecolor.png");
        phong_frag = dir / "shaders/phong.frag";
        replace_in(dir / "pipelines/parts/forward-scene.json", "\"phong.frag\"", "\"../shaders/phong.frag\"");
        scene = dir / "scene.json";
        std::string text = read_text(source_path("scenes/lab/phong.json"));
        write_text(scene, text);
        replace_in(scene, "../pipelines/forward.json", "pipelines/forward.json");
        replace_in(scene, "../../assets/textures/rock/basecolor.png", "basecolor.png");
    }
    ~Project() {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
    }
};

HeadlessContext& context() {
    HeadlessContext& c = shared_renderer().context();
    c.resize(kSize);
    return c;
}

cli::LiveSceneOptions view_options(const fs::path& scene) {
    cli::LiveSceneOptions o;
    o.scene_file = scene;
    o.release_cpu_copies = true;  // as `eclat view` sets it
    return o;
}

std::vector<std::uint8_t> drawn(cli::LiveScene& live) {
    EXPECT_FALSE(live.render().has_value());
    return live.renderer().read_output();
}

// What a fresh Renderer of the files on disk draws now: the scene loaded again, its pipeline
// built again, uploaded keeping its copies.
std::vector<std::uint8_t> fresh_render(const fs::path& scene_file) {
    Scene scene = load_any_scene(scene_file);
    Renderer renderer(context(), load_pass_graph(scene.pipeline));
    renderer.upload(scene);
    renderer.render(scene, FrameSettings{});  // what LiveSceneOptions::prepare returns by default
    return renderer.read_output();
}

bool copies_gone(const Scene& scene) {
    for (const MeshData& m : scene.meshes)
        if (!m.positions.empty() || !m.indices.empty() || !m.normals.empty() || !m.uv0.empty()) return false;
    for (const ImageData& image : scene.images)
        if (!image.pixels.empty()) return false;
    return true;
}

TEST(LiveScene, ViewFreesTheCopiesAndTheEditorKeepsThem) {
    Project p("copies");
    cli::LiveScene view(context(), view_options(p.scene));
    ASSERT_FALSE(view.scene().meshes.empty());
    ASSERT_FALSE(view.scene().images.empty());
    EXPECT_TRUE(copies_gone(view.scene())) << "eclat view's scene still holds its CPU copies after the upload";
    EXPECT_GT(view.renderer().gpu_bytes(), 0u);
    EXPECT_EQ(drawn(view), fresh_render(p.scene)) << "the scene drawn from its upload alone differs from a fresh render";

    cli::LiveSceneOptions editor = view_options(p.scene);
    editor.release_cpu_copies = false;  // the editor's default: it patches materials in place
    cli::LiveScene kept(context(), editor);
    EXPECT_FALSE(kept.scene().meshes.front().positions.empty());
    EXPECT_FALSE(kept.scene().images.front().pixels.empty());
}

// Only the pass graph changes (an exposure edit in an included part): the new renderer takes the old one's upload,
// since the scene's copies are gone, and draws what a fresh renderer of the edited files draws.
TEST(LiveScene, PassGraphEditDrawsAsAFreshRender) {
    Project p("pass-graph");
    cli::LiveScene live(context(), view_options(p.scene));
    const std::vector<std::uint8_t> before = drawn(live);

    // An included part: the pipeline file itself is also one of the scene's files (it names it),
    // and editing it reloads both.
    const fs::path part = p.dir / "pipelines/parts/tonemap.json";
    replace_in(part, "\"programs\"", "\"exposure\": -1.5, \"programs\"");
    const cli::ReloadResult r = live.reload({part});
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.pipeline);
    EXPECT_FALSE(r.scene) << "a pass-graph edit reloaded the scene";
    EXPECT_TRUE(copies_gone(live.scene()));
    const std::vector<std::uint8_t> after = drawn(live);
    EXPECT_NE(after, before) << "the exposure edit did not change the image";
    EXPECT_EQ(after, fresh_render(p.scene)) << "after the pass-graph edit the view differs from a fresh render";

    // And back: the upload went to the second renderer and goes on to a third.
    replace_in(part, "\"exposure\": -1.5, ", "");
    ASSERT_TRUE(live.reload({part}).ok);
    EXPECT_EQ(drawn(live), before);
}

// A program variant that only the first frame builds fails (the fragment shader refuses any
// per-object variant): the renderer before comes back with its upload, which the failed
// renderer had taken over, and draws the image before.
TEST(LiveScene, FailedFirstFrameAfterPassGraphEditHandsTheUploadBack) {
    Project p("pass-graph-fails");
    cli::LiveScene live(context(), view_options(p.scene));
    const std::vector<std::uint8_t> before = drawn(live);

    const std::string shader = read_text(p.phong_frag);
    std::string broken = shader;
    broken.insert(broken.find('\n') + 1, "#ifdef ECLAT_VARIANT_OBJECT\n#error first frame of the edit\n#endif\n");
    write_text(p.phong_frag, broken);
    const cli::ReloadResult r = live.reload({p.phong_frag});
    ASSERT_TRUE(r.ok) << "the up-front programs were meant to build: " << r.error;
    ASSERT_TRUE(r.pipeline);
    const std::optional<cli::ReloadResult> failed = live.render();
    ASSERT_TRUE(failed.has_value()) << "the variant with #error built";
    EXPECT_NE(failed->error.find("first frame of the edit"), std::string::npos) << failed->error;
    EXPECT_EQ(live.renderer().read_output(), before) << "the renderer before the edit drew another image";

    write_text(p.phong_frag, shader);
    ASSERT_TRUE(live.reload({p.phong_frag}).ok);
    EXPECT_EQ(drawn(live), before);
}

// A scene edit whose first frame fails (the edited material has no texture, and the shader
// refuses that variant): the scene before comes back with the upload it had, not uploaded again
// from copies that were freed.
TEST(LiveScene, FailedFirstFrameAfterSceneEditKeepsTheUploadBefore) {
    Project p("scene-fails");
    std::string broken = read_text(p.phong_frag);
    broken.insert(broken.find('\n') + 1, "#if defined(ECLAT_VARIANT_OBJECT) && ECLAT_MAPS == 0\n#error untextured\n#endif\n");
    write_text(p.phong_frag, broken);
    cli::LiveScene live(context(), view_options(p.scene));
    const std::vector<std::uint8_t> before = drawn(live);
    const std::uint64_t version = live.scene_version();

    replace_in(p.scene, "\"baseColorTexture\": \"basecolor.png\",", "\"baseColor\": [0.2, 0.8, 0.3, 1],");
    const cli::ReloadResult r = live.reload({p.scene});
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.scene);
    ASSERT_FALSE(r.pipeline);
    const std::optional<cli::ReloadResult> failed = live.render();
    ASSERT_TRUE(failed.has_value()) << "the untextured variant built";
    EXPECT_NE(failed->error.find("untextured"), std::string::npos) << failed->error;
    EXPECT_EQ(live.scene_version(), version + 2) << "the edited scene is still the one drawn";
    EXPECT_TRUE(copies_gone(live.scene()));
    EXPECT_EQ(live.renderer().read_output(), before) << "the scene before the edit drew another image";
    EXPECT_EQ(drawn(live), before);
}

}  // namespace
}  // namespace eclat::test
