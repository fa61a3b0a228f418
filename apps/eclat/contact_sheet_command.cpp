// eclat contact-sheet DIR -o sheet.png: every glTF under a folder rendered into one labelled
// grid, so a person sees at a glance what loads and how it looks. Files that fail to load get
// a dark red cell, and their errors are printed.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "assets/image.hpp"
#include "assets/oiio_module.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "render/offscreen_renderer.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::cli {

namespace {

// The sheet: RGBA8, top row first.
struct Sheet {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;

    // As OpenImageIO's fill stored a float colour in 8 bits (rounded), which this replaced.
    void fill(const float (&colour)[4], int x0, int y0, int x1, int y1) {
        std::uint8_t px[4];
        for (int c = 0; c < 4; ++c) px[c] = static_cast<std::uint8_t>(std::lround(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f));
        for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
            for (int x = std::max(x0, 0); x < std::min(x1, width); ++x)
                std::copy(px, px + 4, rgba.begin() + (static_cast<std::ptrdiff_t>(y) * width + x) * 4);
    }
    void paste(const std::vector<std::uint8_t>& tile, int tile_width, int tile_height, int x0, int y0) {
        for (int y = 0; y < tile_height && y0 + y < height; ++y) {
            const int n = std::min(tile_width, width - x0);
            std::copy_n(tile.begin() + static_cast<std::ptrdiff_t>(y) * tile_width * 4, static_cast<std::ptrdiff_t>(n) * 4,
                        rgba.begin() + (static_cast<std::ptrdiff_t>(y0 + y) * width + x0) * 4);
        }
    }
};

struct SheetOptions {
    std::string folder;
    std::string output;
    std::string cell = "320x240";
    int columns = 0;  // 0 = about square
    AnimationOptions animation;
    CameraOptions camera;
    DisplayOptions display;
};

int run_contact_sheet(const SheetOptions& o) {
    glm::ivec2 cell = parse_size(o.cell);
    std::error_code ec;
    if (!std::filesystem::is_directory(o.folder, ec)) throw Error({o.folder}, "not a folder");
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(o.folder)) {
        std::string ext = lowercase_extension(e.path());
        if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb")) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw Error({o.folder}, "no .gltf or .glb files found");
    int columns = o.columns > 0 ? o.columns : static_cast<int>(std::ceil(std::sqrt(double(files.size()))));
    int rows = static_cast<int>((files.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns));
    const int label = 18;
    glm::ivec2 sheet_size{columns * cell.x, rows * (cell.y + label)};
    check_output_size(sheet_size);

    Sheet sheet{sheet_size.x, sheet_size.y, std::vector<std::uint8_t>(static_cast<std::size_t>(sheet_size.x) * sheet_size.y * 4)};
    const float background[4] = {0.12f, 0.12f, 0.12f, 1.0f};
    sheet.fill(background, 0, 0, sheet.width, sheet.height);
    // The labels' glyphs come from OpenImageIO's text renderer (its module).
    const oiio_module::Api& text = load_oiio_module("contact-sheet labels");
    OffscreenRenderer renderer;
    int failed = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
        int x = static_cast<int>(i % static_cast<std::size_t>(columns)) * cell.x;
        int y = static_cast<int>(i / static_cast<std::size_t>(columns)) * (cell.y + label);
        std::string name = std::filesystem::relative(files[i], o.folder).generic_string();
        // Labels name the file and its folder (sample variants differ only there), cut to the cell.
        std::string label_text = files[i].stem().string() + " (" + files[i].parent_path().filename().string() + ")";
        std::size_t fits = static_cast<std::size_t>(std::max(4, cell.x / 7));
        if (label_text.size() > fits) label_text = label_text.substr(0, fits - 1) + "…";
        try {
            // Each image is uploaded on this thread as it decodes, while the others still decode,
            // and its pixels go then (a bare glTF file, drawn once).
            Scene scene = renderer.load_uploading(
                [&](const SceneLoadOptions& options) { return scene_from_gltf(files[i], options); }, load_options_for_upload(),
                /*free_taken=*/true);
            apply_animation_options(o.animation, scene, /*lenient=*/true);
            apply_camera_options(o.camera, scene);  // a file without that camera fails its cell
            OffscreenRequest request;
            request.size = cell;
            apply_display_options(o.display, request.frame);
            // Each file is drawn once: its pixels and mesh arrays go as they reach the GPU.
            request.release_cpu_copies = true;
            RenderedImage image = renderer.render(scene, request);
            sheet.paste(image.rgba8, cell.x, cell.y, x, y);
        } catch (const Error& e) {
            ++failed;
            const float red[4] = {0.35f, 0.05f, 0.05f, 1.0f};
            sheet.fill(red, x, y, x + cell.x, y + cell.y);
            std::fprintf(stderr, "eclat: %s\n", e.what());
        }
        // The label under each cell; without a usable font the names are still printed below.
        const float white[4] = {0.9f, 0.9f, 0.9f, 1.0f};
        std::string error;
        (void)text.draw_text(sheet.rgba.data(), sheet.width, sheet.height, x + 4, y + cell.y + label - 5, label_text.c_str(), 12,
                             "DejaVuSans", white, 4, /*centre_y=*/false, &error);
        std::printf("%3zu  %s\n", i + 1, name.c_str());
    }
    std::filesystem::path out(o.output);
    save_image_rgba8(out, sheet.width, sheet.height, sheet.rgba);
    std::printf("%s: %zu files, %d failed to load\n", out.string().c_str(), files.size(), failed);
    return failed == 0 ? kExitOk : kExitBadInput;
}

}  // namespace

Action add_contact_sheet_command(CLI::App& app) {
    auto o = std::make_shared<SheetOptions>();
    CLI::App* cmd = app.add_subcommand("contact-sheet", "Render every glTF under a folder into one labelled grid image");
    cmd->add_option("folder", o->folder, "Folder searched recursively for .gltf and .glb")->required();
    cmd->add_option("-o,--output", o->output, "Sheet image (.png)")->required();
    cmd->add_option("--cell", o->cell, "Size of each cell WIDTHxHEIGHT")->capture_default_str();
    add_camera_options(*cmd, o->camera);
    add_display_options(*cmd, o->display);
    cmd->add_option("--columns", o->columns, "Cells per row (default: about square)")->check(CLI::Range(1, 1000));
    add_animation_options(*cmd, o->animation);
    return [o] { return run_contact_sheet(*o); };
}

}  // namespace eclat::cli
