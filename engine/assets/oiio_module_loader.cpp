// Finds and dlopen()s libeclat_oiio.so the first time something needs OpenImageIO (see
// oiio_module.hpp for why it is a module and where it is looked for).
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

#include "assets/oiio_module.hpp"
#include "core/error.hpp"

namespace eclat {

namespace {
constexpr const char* kModuleFile = "libeclat_oiio.so";

std::vector<std::filesystem::path> candidates() {
    if (const char* set = std::getenv("ECLAT_OIIO_MODULE"); set && *set) return {set};
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        paths.push_back(exe.parent_path() / kModuleFile);
        paths.push_back(exe.parent_path().parent_path() / "lib" / "eclat" / kModuleFile);
    }
#ifdef ECLAT_OIIO_MODULE_BUILD_PATH
    paths.emplace_back(ECLAT_OIIO_MODULE_BUILD_PATH);
#endif
    return paths;
}

struct Loaded {
    const oiio_module::Api* api = nullptr;
    std::string failure;  // why not, with every path tried
};

Loaded load() {
    Loaded out;
    std::string tried;
    for (const std::filesystem::path& path : candidates()) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            tried += (tried.empty() ? "" : ", ") + path.string();
            continue;
        }
        // RTLD_LOCAL: OpenImageIO's symbols stay the module's; nothing else sees them.
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            out.failure = "cannot load the OpenImageIO module " + path.string() + ": " + (why ? why : "unknown error");
            return out;
        }
        using Entry = const oiio_module::Api* (*)(int);
        auto entry = reinterpret_cast<Entry>(dlsym(handle, "eclat_oiio_module_api"));
        out.api = entry ? entry(oiio_module::kApiVersion) : nullptr;
        if (!out.api)
            out.failure = "the OpenImageIO module " + path.string() +
                          " is from another build of eclat (no table for interface version " +
                          std::to_string(oiio_module::kApiVersion) + "); rebuild the target eclat_oiio";
        // The handle is never closed: the table is used until the process exits.
        return out;
    }
    out.failure = "the OpenImageIO module " + std::string(kModuleFile) + " was not found (looked for " + tried +
                  "); build the target eclat_oiio, install it beside eclat, or set ECLAT_OIIO_MODULE to its path";
    return out;
}
}  // namespace

const oiio_module::Api& load_oiio_module(const std::string& needed_for) {
    static std::once_flag once;
    static Loaded loaded;
    std::call_once(once, [] { loaded = load(); });
    if (!loaded.api) throw Error({needed_for}, "needs OpenImageIO: " + loaded.failure);
    return *loaded.api;
}

}  // namespace eclat
