// File access for scene loading: the disk, and resources embedded at build time under "builtin:/".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace speculum {

inline constexpr const char* kBuiltinPrefix = "builtin:/";

bool isBuiltinPath(const std::string& path);
bool fileExists(const std::string& path);
// Throws speculum::Error(path, "", reason) when the file cannot be read.
std::vector<std::uint8_t> readFileBytes(const std::string& path);
std::string readFileText(const std::string& path);
// The directory of `path` (builtin paths keep their prefix), and `relative` resolved against it.
std::string parentDirectory(const std::string& path);
std::string resolvePath(const std::string& base_dir, const std::string& relative);

}  // namespace speculum
