// Output files that never destroy what a path names (see output_file.hpp). POSIX calls, since
// std::filesystem neither writes through a FIFO nor tells a device from a file before opening.
#include "image/output_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "speculum/error.hpp"

namespace speculum {

namespace {

namespace fs = std::filesystem;

// Linux's own bound on symbolic links followed in one lookup (MAXSYMLINKS).
constexpr int kMaxSymlinkHops = 40;

std::string lastError() { return std::strerror(errno); }

// The file a dangling symbolic link would create: follow the chain of links while each exists.
std::string followDanglingLinks(const std::string& given) {
    std::string current = given;
    for (int hop = 0; hop < kMaxSymlinkHops; ++hop) {
        struct stat st {};
        if (::lstat(current.c_str(), &st) != 0) return current;  // the end of the chain
        if (!S_ISLNK(st.st_mode)) return current;
        std::error_code ec;
        const fs::path target = fs::read_symlink(current, ec);
        if (ec) throw Error(given, "", "cannot read the symbolic link " + current + ": " + ec.message());
        current = target.is_absolute() ? target.string() : (fs::path(current).parent_path() / target).string();
    }
    throw Error(given, "", "too many levels of symbolic links");
}

std::string describeFileType(mode_t mode) {
    if (S_ISDIR(mode)) return "is a directory";
    if (S_ISBLK(mode)) return "is a block device: refusing to write an image over it";
    if (S_ISSOCK(mode)) return "is a socket";
    return "is not a regular file, a character device or a FIFO";
}

void requireWritableDirectory(const std::string& given, const fs::path& dir) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw Error(given, "", "cannot write: directory " + dir.string() + " does not exist");
    if (::access(dir.c_str(), W_OK) != 0)
        throw Error(given, "", "cannot write into directory " + dir.string() + ": " + lastError());
}

fs::path directoryOf(const std::string& file) {
    const fs::path parent = fs::path(file).parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// Writes all of `bytes` to `fd`, retrying short writes; false with errno set on failure.
bool writeAll(int fd, std::span<const std::uint8_t> bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        done += static_cast<std::size_t>(n);
    }
    return true;
}

void writeStream(const OutputPath& out, std::span<const std::uint8_t> bytes) {
    // O_NONBLOCK so that opening a FIFO nobody reads fails (ENXIO) instead of waiting forever.
    const int fd = ::open(out.resolved.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENXIO) throw Error(out.given, "", "is a FIFO that no process is reading");
        throw Error(out.given, "", "cannot open for writing: " + lastError());
    }
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    const bool written = writeAll(fd, bytes);
    const std::string why = written ? "" : lastError();
    ::close(fd);
    if (!written) throw Error(out.given, "", "cannot write: " + why);
}

void writeReplacing(const OutputPath& out, std::span<const std::uint8_t> bytes) {
    static std::atomic<unsigned> counter{0};
    const fs::path target(out.resolved);
    const fs::path tmp = directoryOf(out.resolved) /
                         ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                          std::to_string(counter++));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw Error(out.given, "", "cannot create a temporary file beside it: " + lastError());
    // A replaced file keeps its permissions (and, where allowed, its owner).
    struct stat old {};
    if (::stat(out.resolved.c_str(), &old) == 0) {
        ::fchmod(fd, old.st_mode & 07777);
        if (::fchown(fd, old.st_uid, old.st_gid) != 0) { /* not ours to give away: keep ours */ }
    }
    bool ok = writeAll(fd, bytes);
    std::string why = ok ? "" : lastError();
    if (::close(fd) != 0 && ok) {
        ok = false;
        why = lastError();
    }
    if (ok && ::rename(tmp.c_str(), out.resolved.c_str()) != 0) {
        ok = false;
        why = "cannot move the finished file into place: " + lastError();
    } else if (!ok) {
        why = "cannot write: " + why;
    }
    if (!ok) {
        ::unlink(tmp.c_str());
        throw Error(out.given, "", why);
    }
}

// The names of a process's own open files: the file behind one (a terminal, a pipe, or the file
// a shell redirected to) must be written through the descriptor, never replaced by a rename.
bool namesOwnDescriptor(const std::string& path) {
    return path == "/dev/stdout" || path == "/dev/stderr" || path.rfind("/dev/fd/", 0) == 0 ||
           path.rfind("/proc/self/fd/", 0) == 0;
}

}  // namespace

OutputPath resolveOutputPath(const std::string& path) {
    if (path.empty()) throw Error("", "", "the output file name is empty");
    OutputPath out{path, path, OutputPath::Kind::File};
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || (S_ISREG(st.st_mode) && namesOwnDescriptor(path))) {
            // Opened by the name given, so that the kernel follows /dev/stdout's magic links.
            out.kind = OutputPath::Kind::Stream;
            if (::access(path.c_str(), W_OK) != 0) throw Error(path, "", "cannot write: " + lastError());
            return out;
        }
        if (!S_ISREG(st.st_mode)) throw Error(path, "", describeFileType(st.st_mode));
        std::error_code ec;
        out.resolved = fs::canonical(path, ec).string();
        if (ec) throw Error(path, "", "cannot resolve the path: " + ec.message());
    } else if (errno == ENOENT) {
        out.resolved = followDanglingLinks(path);  // a new file, or a link to one yet to exist
    } else if (errno == ELOOP) {
        throw Error(path, "", "too many levels of symbolic links");
    } else if (errno == ENOTDIR) {
        throw Error(path, "", "cannot write: a part of the path is not a directory");
    } else {
        throw Error(path, "", "cannot examine the path: " + lastError());
    }
    requireWritableDirectory(path, directoryOf(out.resolved));
    return out;
}

void writeOutputFile(const std::string& path, std::span<const std::uint8_t> bytes) {
    const OutputPath out = resolveOutputPath(path);
    if (out.kind == OutputPath::Kind::Stream)
        writeStream(out, bytes);
    else
        writeReplacing(out, bytes);
}

}  // namespace speculum
