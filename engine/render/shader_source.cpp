#include "render/shader_source.hpp"

#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/path_policy.hpp"
#include "core/paths.hpp"

namespace eclat {

std::filesystem::path shader_directory() { return data_directory() / "shaders"; }

namespace {

struct Assembler {
    ShaderSource out;
    std::vector<std::filesystem::path> stack;
    bool version_seen = false;
    const std::map<std::string, std::string>* defines = nullptr;
    PathPolicy paths;  // the top file's roots: an #include may not leave them

    void emit_file(const std::filesystem::path& path, const SourceLocation& included_from) {
        for (const auto& open : stack) {
            if (std::filesystem::equivalent(open, path))
                throw Error(included_from, "include cycle: " + path.string() + " includes itself");
        }
        std::string text;
        try {
            text = read_text_file(path);
        } catch (const Error& e) {
            if (included_from.file.empty()) throw;
            throw Error(included_from, "cannot include " + path.string() + ": " + e.message());
        }
        stack.push_back(path);
        int id = static_cast<int>(out.files.size());
        out.files.push_back(path.string());

        std::istringstream lines(text);
        std::string line;
        int number = 0;
        static const std::regex include_re(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*$)");
        static const std::regex version_re(R"(^\s*#\s*version\b.*)");
        if (version_seen) out.text += "#line 1 " + std::to_string(id) + "\n";
        while (std::getline(lines, line)) {
            ++number;
            std::smatch m;
            if (std::regex_match(line, m, version_re)) {
                if (version_seen) {
                    out.text += "\n";  // keep line numbers; only the first file may set it
                    continue;
                }
                version_seen = true;
                out.text += line + "\n";
                for (const auto& [name, value] : *defines) out.text += "#define " + name + " " + value + "\n";
                out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(id) + "\n";
            } else if (std::regex_match(line, m, include_re)) {
                const SourceLocation here{path.string(), number, 0, ""};
                ResolvedPath r = paths.resolve(path.parent_path(), m[1].str());
                if (!r.refusal.empty()) throw Error(here, "#include " + r.refusal);
                emit_file(r.path, here);
                out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(id) + "\n";
            } else {
                out.text += line + "\n";
            }
        }
        if (!version_seen) throw Error({path.string(), 1, 0, ""}, "shader has no #version line");
        stack.pop_back();
    }
};

}  // namespace

ShaderSource assemble_shader(const std::filesystem::path& path, const std::map<std::string, std::string>& defines) {
    Assembler a;
    a.defines = &defines;
    std::filesystem::path full = path.is_absolute() ? path : shader_directory() / path;
    a.paths = PathPolicy::for_file(full);
    a.emit_file(full, {});
    return a.out;
}

std::string translate_shader_log(const std::string& log, const ShaderSource& source) {
    // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error C0000: ...".
    static const std::regex mesa_re(R"((\d+):(\d+)\((\d+)\))");
    static const std::regex nvidia_re(R"((\d+)\((\d+)\)\s*:)");
    std::string out;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.empty()) continue;
        std::smatch m;
        auto name = [&](const std::string& id) {
            std::size_t k = std::stoul(id);
            return k < source.files.size() ? source.files[k] : "<source " + id + ">";
        };
        if (std::regex_search(line, m, mesa_re) && m.position(0) == 0) {
            line = name(m[1]) + ":" + m[2].str() + ":" + m[3].str() + m.suffix().str();
        } else if (std::regex_search(line, m, nvidia_re) && m.position(0) == 0) {
            line = name(m[1]) + ":" + m[2].str() + ":" + m.suffix().str();
        }
        out += (out.empty() ? "" : "\n") + line;
    }
    return out;
}

}  // namespace eclat
