// glTF (.gltf) import: input = the glTF JSON, then optionally a NUL and the bytes of a companion
// file "buffer.bin" (seeds reference their buffer by that name; data: URIs work too).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "scene/model_import.hpp"
#include "speculum/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto parts = fuzz::splitAtNul(data, size, 2);
    fuzz::writeFile("buffer.bin", parts.size() > 1 ? parts[1] : std::string_view());
    const std::string path = fuzz::writeFile("model.gltf", parts[0]);
    try {
        speculum::Scene scene;
        speculum::importModel(path, scene);
    } catch (const speculum::Error&) {
    }
    return 0;
}
