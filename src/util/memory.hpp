// Physical memory, for the up-front checks of large allocations: software rasterisers keep render
// targets in it, and the tracer its image buffers.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace speculum {

// Physical memory not in use now; 0 where the system does not say.
inline std::uint64_t availablePhysicalMemory() {
    const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
}

// "1.5 GiB", for messages.
inline std::string formatGib(std::uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f GiB", static_cast<double>(bytes) / double(1ull << 30));
    return text;
}

}  // namespace speculum
