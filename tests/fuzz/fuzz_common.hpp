// Shared by the fuzz targets: a per-process scratch directory for the files the loaders read,
// and splitting one input into several files (or override strings) at NUL bytes.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fuzz {

// The loaders read from paths (src/scene/files.hpp has no in-memory source besides the
// embedded resources), so each input is written to a file first: under $SPECULUM_FUZZ_SCRATCH
// (scripts/fuzz.sh removes it, also after a crash), else in /dev/shm when there is one, in a
// directory of this process's own so that parallel fuzzing jobs do not collide.
inline const std::string& scratchDir() {
    // Never destroyed: the exit handler that removes the directory runs after static destructors.
    static const std::string* dir = [] {
        const char* env = std::getenv("SPECULUM_FUZZ_SCRATCH");
        std::string base = env && *env ? env : std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
        std::string templ = base + "/speculum-fuzz-XXXXXX";
        if (!mkdtemp(templ.data())) std::abort();
        std::atexit([] { std::error_code ec; std::filesystem::remove_all(scratchDir(), ec); });
        return new std::string(templ);
    }();
    return *dir;
}

// Writes `data` to scratchDir()/name and returns the path.
inline std::string writeFile(const std::string& name, std::string_view data) {
    const std::string path = scratchDir() + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (!data.empty() && std::fwrite(data.data(), 1, data.size(), f) != data.size()) std::abort();
    std::fclose(f);
    return path;
}

// "a\0b\0c" -> {"a", "b", "c"}, at most `max_parts` (the last part keeps any further NULs).
// Text formats never hold a NUL, so a plain file from assets/ is a one-part seed as it is.
inline std::vector<std::string_view> splitAtNul(const std::uint8_t* data, std::size_t size,
                                                std::size_t max_parts) {
    std::string_view rest(reinterpret_cast<const char*>(data), size);
    std::vector<std::string_view> parts;
    while (parts.size() + 1 < max_parts) {
        const std::size_t nul = rest.find('\0');
        if (nul == std::string_view::npos) break;
        parts.push_back(rest.substr(0, nul));
        rest.remove_prefix(nul + 1);
    }
    parts.push_back(rest);
    return parts;
}

}  // namespace fuzz
