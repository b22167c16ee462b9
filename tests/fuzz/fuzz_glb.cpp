// Binary glTF (.glb) import: the input is the whole file.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"
#include "scene/model_import.hpp"
#include "speculum/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path =
        fuzz::writeFile("model.glb", std::string_view(reinterpret_cast<const char*>(data), size));
    try {
        speculum::Scene scene;
        speculum::importModel(path, scene);
    } catch (const speculum::Error&) {
    }
    return 0;
}
