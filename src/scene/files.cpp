// File access for scene loading: disk files, and "builtin:/" resources embedded at build time.
#include "scene/files.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "resources/resources.hpp"
#include "speculum/error.hpp"

namespace speculum {

bool isBuiltinPath(const std::string& path) { return path.rfind(kBuiltinPrefix, 0) == 0; }

bool fileExists(const std::string& path) {
    if (isBuiltinPath(path)) return findResource(path.substr(std::strlen(kBuiltinPrefix))).has_value();
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

namespace {

// Only regular files end: a device (/dev/zero) or a pipe with no writer reads forever or blocks.
void expectRegularFile(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        throw Error(path, "", std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) throw Error(path, "", "is a directory, not a file");
    if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode))
        throw Error(path, "", "is a device, not a file");
    if (S_ISFIFO(info.st_mode)) throw Error(path, "", "is a pipe (FIFO), not a file");
    if (S_ISSOCK(info.st_mode)) throw Error(path, "", "is a socket, not a file");
    if (!S_ISREG(info.st_mode)) throw Error(path, "", "is not a regular file");
}

[[noreturn]] void tooLarge(const std::string& path, std::size_t max_bytes) {
    throw Error(path, "", "is larger than the " + describeBytes(max_bytes) + " limit for this kind of file");
}

// Closes the descriptor on every path out.
struct FileDescriptor {
    int fd;
    ~FileDescriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string describeBytes(std::size_t bytes) {
    if (bytes >= (std::size_t(1) << 30) && bytes % (std::size_t(1) << 30) == 0)
        return std::to_string(bytes >> 30) + " GiB";
    if (bytes >= (std::size_t(1) << 20) && bytes % (std::size_t(1) << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

std::vector<std::uint8_t> readFileBytes(const std::string& path, std::size_t max_bytes) {
    if (isBuiltinPath(path)) {
        auto resource = findResource(path.substr(std::strlen(kBuiltinPrefix)));
        if (!resource) throw Error(path, "", "no such built-in resource");
        return {resource->data, resource->data + resource->size};
    }
    expectRegularFile(path);  // before open(): opening a FIFO blocks until a writer comes
    const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (file.fd < 0) throw Error(path, "", std::string("cannot open: ") + std::strerror(errno));
    struct stat info {};
    if (::fstat(file.fd, &info) != 0 || !S_ISREG(info.st_mode))
        throw Error(path, "", "is not a regular file");
    if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) tooLarge(path, max_bytes);

    // A regular file of known size is read straight into a buffer of st_size + 1 bytes (one more
    // shows whether it grew); reading ends at end of file.
    std::vector<std::uint8_t> bytes;
    if (info.st_size > 0) {
        const std::size_t expected = static_cast<std::size_t>(info.st_size);
        bytes.resize(expected + 1);
        std::size_t filled = 0;
        while (filled < bytes.size()) {
            const ssize_t got = ::read(file.fd, bytes.data() + filled, bytes.size() - filled);
            if (got < 0) {
                if (errno == EINTR) continue;
                throw Error(path, "", std::string("read failed: ") + std::strerror(errno));
            }
            if (got == 0) {
                bytes.resize(filled);
                return bytes;
            }
            filled += static_cast<std::size_t>(got);
        }
        // It grew while being read: go on in chunks, bounded as below.
        if (bytes.size() > max_bytes) tooLarge(path, max_bytes);
    }

    // Otherwise in chunks up to one byte past the limit: st_size may be 0 (/proc) or the file may grow.
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    for (;;) {
        const std::size_t old_size = bytes.size();
        const std::size_t want = std::min(kChunk, max_bytes + 1 - old_size);
        bytes.resize(old_size + want);
        const ssize_t got = ::read(file.fd, bytes.data() + old_size, want);
        if (got < 0) {
            if (errno == EINTR) {
                bytes.resize(old_size);
                continue;
            }
            throw Error(path, "", std::string("read failed: ") + std::strerror(errno));
        }
        bytes.resize(old_size + static_cast<std::size_t>(got));
        if (bytes.size() > max_bytes) tooLarge(path, max_bytes);
        if (got == 0) return bytes;
    }
}

std::string readFileText(const std::string& path, std::size_t max_bytes) {
    auto bytes = readFileBytes(path, max_bytes);
    return {bytes.begin(), bytes.end()};
}

std::string parentDirectory(const std::string& path) {
    if (isBuiltinPath(path)) {
        auto slash = path.rfind('/');
        return path.substr(0, slash + 1);
    }
    auto parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

std::string resolvePath(const std::string& base_dir, const std::string& relative) {
    if (isBuiltinPath(relative)) return relative;
    if (isBuiltinPath(base_dir)) {
        std::string base = base_dir;
        if (base.back() != '/') base += '/';
        // Normalise "a/../b" inside the embedded namespace.
        auto joined = std::filesystem::path(base.substr(std::strlen(kBuiltinPrefix))) / relative;
        return kBuiltinPrefix + joined.lexically_normal().generic_string();
    }
    std::filesystem::path rel(relative);
    if (rel.is_absolute()) return rel.string();
    return (std::filesystem::path(base_dir) / rel).lexically_normal().string();
}

}  // namespace speculum
