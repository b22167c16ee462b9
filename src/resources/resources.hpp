// Files embedded at build time (shaders, the default scene and its model), by name.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace speculum {

struct Resource {
    const char* name;
    const unsigned char* data;
    std::size_t size;
    std::string_view text() const { return {reinterpret_cast<const char*>(data), size}; }
};

std::span<const Resource> embeddedResources();

inline std::optional<Resource> findResource(std::string_view name) {
    for (const Resource& r : embeddedResources())
        if (name == r.name) return r;
    return std::nullopt;
}

}  // namespace speculum
