#include "core/file_io.hpp"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/error.hpp"
#include "core/limits.hpp"

namespace eclat {

void check_file_size(const std::filesystem::path& path) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > limit(Limit::file_bytes))
        throw Error({path.string()}, "the file has " + over_limit(Limit::file_bytes, size));
}

std::string read_text_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error({path.string()}, "file not found");
    if (std::filesystem::is_directory(path, ec)) throw Error({path.string()}, "is a directory, not a file");
    check_file_size(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error({path.string()}, std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error({path.string()}, "read failed");
    return text.str();
}

std::string lowercase_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::filesystem::path temporary_sibling(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    std::string name = "." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                       target.extension().string();
    return target.parent_path() / name;
}

void write_atomically(const std::filesystem::path& target, const std::function<void(const std::filesystem::path& tmp)>& write) {
    std::filesystem::path dir = target.parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
        throw Error({target.string()}, "output directory does not exist: " + dir.string());
    std::filesystem::path tmp = temporary_sibling(target);
    try {
        write(tmp);
    } catch (...) {
        std::filesystem::remove(tmp, ec);
        throw;
    }
    std::filesystem::rename(tmp, target, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw Error({target.string()}, "cannot replace file: " + ec.message());
    }
}

void write_text_file_atomically(const std::filesystem::path& target, const std::string& text) {
    write_atomically(target, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out) throw Error({target.string()}, "write failed");
    });
}

}  // namespace eclat
