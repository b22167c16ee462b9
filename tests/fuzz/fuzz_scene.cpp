// The scene loader with overrides: input = scene JSON, then NUL-separated `--set` strings
// ("camera.fov_y=40"). Model, image and HDR paths resolve in an empty scratch directory, so they
// fail cheaply unless the input names a "builtin:/" resource or an absolute path.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto parts = fuzz::splitAtNul(data, size, 17);  // the scene and up to 16 overrides
    const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
    try {
        speculum::parseScene(std::string(parts[0]), "fuzz.json", fuzz::scratchDir(), overrides);
    } catch (const speculum::Error&) {
        // A clear rejection is the expected outcome; any other exception is a finding.
    }
    return 0;
}
