// Radiance HDR (.hdr), as an equirect environment reads it: the input is the whole file.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path =
        fuzz::writeFile("image.hdr", std::string_view(reinterpret_cast<const char*>(data), size));
    try {
        speculum::readHdrImage(path);
    } catch (const speculum::Error&) {
    }
    return 0;
}
