// Wavefront OBJ with MTL: input = the .obj text, then optionally a NUL and the text of
// "model.mtl" (seeds say "mtllib model.mtl").
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "scene/model_import.hpp"
#include "speculum/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto parts = fuzz::splitAtNul(data, size, 2);
    fuzz::writeFile("model.mtl", parts.size() > 1 ? parts[1] : std::string_view());
    const std::string path = fuzz::writeFile("model.obj", parts[0]);
    try {
        speculum::Scene scene;
        speculum::importModel(path, scene);
    } catch (const speculum::Error&) {
    }
    return 0;
}
