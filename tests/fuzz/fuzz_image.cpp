// Cube-map faces: readImage on the input (any format stb_image decodes), then, for a small
// decoded image, a scene whose environment.cubemap names it six times, so that the loader's
// face checks (square, one size) run on what the decoder produced.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_common.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"
#include "speculum/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path =
        fuzz::writeFile("face.img", std::string_view(reinterpret_cast<const char*>(data), size));
    try {
        const speculum::Image image = speculum::readImage(path);
        if (std::size_t(image.width) * std::size_t(image.height) > 256 * 256) return 0;  // keep it fast
        std::string faces;
        for (int i = 0; i < 6; ++i) faces += std::string(i ? "," : "") + "\"face.img\"";
        speculum::parseScene("{\"environment\": {\"cubemap\": [" + faces + "]}, \"objects\": []}", "fuzz.json",
                             fuzz::scratchDir());
    } catch (const speculum::Error&) {
    }
    return 0;
}
