#include "core/file_io.hpp"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <sys/stat.h>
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

namespace {

[[noreturn]] void fail_errno(const std::filesystem::path& file, const std::string& what) {
    throw Error({file.string()}, what + ": " + std::strerror(errno));
}

void sync_folder(const std::filesystem::path& target) {
    std::filesystem::path dir = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
    int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) fail_errno(dir, "cannot open the folder to sync it");
    int rc = ::fsync(fd);
    ::close(fd);
    if (rc != 0) fail_errno(dir, "cannot sync the folder");
}

}  // namespace

void write_text_file_durably(const std::filesystem::path& target, const std::string& text, const DurableWrite& how) {
    struct stat existing {};
    const bool replaces = ::stat(target.c_str(), &existing) == 0;
    write_atomically(target, [&](const std::filesystem::path& tmp) {
        int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) fail_errno(tmp, "cannot create the temporary file");
        std::size_t written = 0;
        while (written < text.size()) {
            ssize_t n = ::write(fd, text.data() + written, text.size() - written);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                int saved = errno;
                ::close(fd);
                errno = saved;
                fail_errno(target, "write failed");
            }
            written += static_cast<std::size_t>(n);
        }
        if (replaces) (void)::fchmod(fd, existing.st_mode & 07777);
        if (::fsync(fd) != 0) {
            int saved = errno;
            ::close(fd);
            errno = saved;
            fail_errno(target, "cannot sync the file");
        }
        if (::close(fd) != 0) fail_errno(target, "write failed");
        if (how.before_rename) how.before_rename(tmp);
    });
    sync_folder(target);
}

std::size_t remove_stale_temporaries(const std::filesystem::path& target) {
    // temporary_sibling(): "." + stem + ".tmp" + pid + "-" + counter + extension.
    const std::string prefix = "." + target.stem().string() + ".tmp";
    const std::string extension = target.extension().string();
    std::filesystem::path dir = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
    std::error_code ec;
    std::size_t removed = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.size() <= prefix.size() + extension.size() || name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
            continue;
        std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - extension.size());
        std::size_t dash = middle.find('-');
        if (dash == 0 || dash == std::string::npos || middle.find_first_not_of("0123456789-") != std::string::npos) continue;
        long pid = std::strtol(middle.substr(0, dash).c_str(), nullptr, 10);
        if (pid <= 0 || pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // its writer may still run
        if (std::filesystem::remove(entry.path(), ec)) ++removed;
    }
    return removed;
}

}  // namespace eclat
