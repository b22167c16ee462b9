// File access for scene loading: disk files, and "builtin:/" resources embedded at build time.
#include "scene/files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "resources/resources.hpp"
#include "speculum/error.hpp"

namespace speculum {

bool isBuiltinPath(const std::string& path) { return path.rfind(kBuiltinPrefix, 0) == 0; }

bool fileExists(const std::string& path) {
    if (isBuiltinPath(path)) return findResource(path.substr(std::strlen(kBuiltinPrefix))).has_value();
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

std::vector<std::uint8_t> readFileBytes(const std::string& path) {
    if (isBuiltinPath(path)) {
        auto resource = findResource(path.substr(std::strlen(kBuiltinPrefix)));
        if (!resource) throw Error(path, "", "no such built-in resource");
        return {resource->data, resource->data + resource->size};
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw Error(path, "", "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "", std::string("cannot open: ") + std::strerror(errno));
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    if (in.bad()) throw Error(path, "", "read failed");
    return bytes;
}

std::string readFileText(const std::string& path) {
    auto bytes = readFileBytes(path);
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
