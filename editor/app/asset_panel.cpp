// Assets: the scene files and assets of the project the scene lies in (its scenes/ and assets/
// folders); "place" on a .glb or .gltf adds an entity with "gltf" to the document (one `add`
// patch, undoable), its path relative to the scene file as a person would write it.
#include <algorithm>

#include <imgui.h>

#include "panels.hpp"

namespace eclat::editor {

namespace fs = std::filesystem;

namespace {

// The nearest folder above the scene file that has a scenes/ or assets/ folder.
fs::path project_root(const fs::path& scene) {
    std::error_code ec;
    fs::path dir = fs::absolute(scene, ec).parent_path();
    for (fs::path at = dir; !at.empty(); at = at.parent_path()) {
        if (fs::is_directory(at / "scenes", ec) || fs::is_directory(at / "assets", ec)) return at;
        if (at == at.root_path()) break;
    }
    return dir;
}

struct AssetList {
    fs::path root;
    std::vector<fs::path> files;  // relative to root
    int frame = -1000;
};

void refresh(AssetList& list, const fs::path& scene) {
    list.root = project_root(scene);
    list.files.clear();
    for (const char* top : {"scenes", "assets"}) {
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(list.root / top, ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec)) {
            if (it->is_regular_file(ec)) list.files.push_back(fs::relative(it->path(), list.root, ec));
            if (list.files.size() >= 2000) return;  // a huge folder is cut, not walked for seconds
        }
    }
    std::sort(list.files.begin(), list.files.end());
}

std::string unique_name(const DocJson& doc, const std::string& stem) {
    auto taken = [&](const std::string& n) {
        if (!doc.contains("entities") || !doc["entities"].is_array()) return false;
        for (const auto& e : doc["entities"])
            if (e.is_object() && e.value("name", std::string()) == n) return true;
        return false;
    };
    std::string name = stem;
    for (int i = 2; taken(name); ++i) name = stem + "-" + std::to_string(i);
    return name;
}

void place(Editor& editor, const fs::path& file) {
    const DocJson& doc = editor.doc().value();
    std::error_code ec;
    const fs::path relative = fs::relative(file, fs::absolute(editor.doc().path(), ec).parent_path(), ec);
    DocJson entity{{"name", unique_name(doc, file.stem().string())}, {"gltf", relative.generic_string()}};
    DocJson op = doc.contains("entities") ? DocJson{{"op", "add"}, {"path", "/entities/-"}, {"value", entity}}
                                          : DocJson{{"op", "add"}, {"path", "/entities"}, {"value", DocJson::array({entity})}};
    if (editor.edit(std::move(op))) {
        const std::size_t index = editor.doc().value()["entities"].size() - 1;
        editor.select_ref(EntityRef{editor.doc().path().string(), "/entities/" + std::to_string(index), ""});
    }
}

}  // namespace

void draw_asset_panel(Editor& editor) {
    static AssetList list;
    if (begin_panel("Assets", editor.layout().assets)) {
        // The folder is walked again once a second at most.
        if (ImGui::GetFrameCount() - list.frame > 60) {
            refresh(list, editor.doc().path());
            list.frame = ImGui::GetFrameCount();
        }
        ImGui::TextDisabled("%s", list.root.filename().c_str());
        for (const fs::path& f : list.files) {
            const std::string ext = f.extension().string();
            const bool gltf = ext == ".glb" || ext == ".gltf";
            if (gltf) {
                ImGui::PushID(f.c_str());
                if (ImGui::SmallButton("place")) place(editor, list.root / f);
                editor.note_widget("place:" + f.generic_string());
                ImGui::PopID();
                ImGui::SameLine();
            }
            ImGui::TextUnformatted(f.c_str());
        }
    }
    ImGui::End();
}

}  // namespace eclat::editor
