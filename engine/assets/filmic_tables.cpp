#include "assets/filmic_tables.hpp"

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <system_error>

#include "core/error.hpp"

namespace eclat {

namespace {
const char* kNeededFor = "--tonemap filmic";

struct Baked {
    std::once_flag once;
    FilmicTables tables;
    std::string failure;
};

// Look None is no look at all: OCIO is given "".
std::string ocio_look(const std::string& look) { return look == "None" ? std::string() : look; }
}  // namespace

std::vector<std::filesystem::path> filmic_config_candidates() {
    std::vector<std::filesystem::path> paths;
    // $OCIO is OpenColorIO's own variable; when set it is the user's choice, so only it is tried.
    if (const char* set = std::getenv("OCIO"); set && *set) return {set};
    // Debian 12's blender-data installs the config without a version folder; Blender's own
    // builds keep it under <version>/datafiles.
    paths.emplace_back("/usr/share/blender/datafiles/colormanagement/config.ocio");
    paths.emplace_back("/usr/share/blender/3.4/datafiles/colormanagement/config.ocio");
    return paths;
}

std::filesystem::path find_filmic_config() {
    std::string tried;
    for (const std::filesystem::path& path : filmic_config_candidates()) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(path, ec)) return path;
        tried += (tried.empty() ? "" : ", ") + path.string();
    }
    throw Error({kNeededFor}, "needs Blender's OpenColorIO config for the Filmic view (looked for " + tried +
                                  "); install Debian's blender-data or set OCIO to a Blender config.ocio");
}

const FilmicTables& filmic_tables(const std::string& look_name) {
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<Baked>> baked_looks;  // entries never move or go
    const std::string look = ocio_look(look_name);
    Baked* entry = nullptr;
    {
        std::lock_guard<std::mutex> lock(mutex);
        std::unique_ptr<Baked>& slot = baked_looks[look];
        if (!slot) slot = std::make_unique<Baked>();
        entry = slot.get();
    }
    Baked& baked = *entry;
    std::call_once(baked.once, [&] {
        try {
            const std::filesystem::path config = find_filmic_config();
            std::string error;
            if (!load_oiio_module(kNeededFor).bake_filmic(config.c_str(), look.c_str(), &baked.tables, &error))
                baked.failure = config.string() + ": " + error;
        } catch (const Error& e) {
            baked.failure = e.what();
        }
    });
    if (!baked.failure.empty()) throw Error(baked.failure);
    return baked.tables;
}

void apply_filmic_reference(std::vector<float>& rgb, const std::string& look) {
    const std::filesystem::path config = find_filmic_config();
    std::string error;
    if (!load_oiio_module(kNeededFor).apply_filmic(config.c_str(), ocio_look(look).c_str(), rgb.data(), rgb.size() / 3, &error))
        throw Error({config.string()}, error);
}

}  // namespace eclat
