// File access for scene loading: the disk, and resources embedded at build time under "builtin:/".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace speculum {

inline constexpr const char* kBuiltinPrefix = "builtin:/";

// The most bytes read from one file (docs/scene-format.md, "Resource bounds"). A scene is text a
// person writes (4,096 objects with every key are about 2.5 MiB), and its JSON document takes
// up to 20 times the text in memory; models and images carry geometry and pixels.
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t(8) << 20;   // 8 MiB
inline constexpr std::size_t kMaxDataFileBytes = std::size_t(1) << 30;    // 1 GiB
// Images: 64 Mpixel uncompressed (the largest allowed) is 256 MiB of RGBA8, twice that is room.
inline constexpr std::size_t kMaxImageFileBytes = std::size_t(512) << 20;  // 512 MiB

bool isBuiltinPath(const std::string& path);
bool fileExists(const std::string& path);
// Reads a whole regular file (or built-in resource) of at most `max_bytes`. Throws
// speculum::Error(path, "", reason) when it cannot be read, is a directory, device, pipe or socket
// (which may never end), or is larger than `max_bytes`.
std::vector<std::uint8_t> readFileBytes(const std::string& path,
                                        std::size_t max_bytes = kMaxDataFileBytes);
std::string readFileText(const std::string& path, std::size_t max_bytes = kMaxDataFileBytes);
// "64 MiB", "1 GiB", "512 bytes": a size for messages.
std::string describeBytes(std::size_t bytes);
// The directory of `path` (builtin paths keep their prefix), and `relative` resolved against it.
std::string parentDirectory(const std::string& path);
std::string resolvePath(const std::string& base_dir, const std::string& relative);

}  // namespace speculum
