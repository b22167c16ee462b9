// Image input through stb_image, and the cube cross layout.
#include <stb_image.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "scene/files.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"

namespace speculum {

Image readImage(const std::string& path) {
    const auto bytes = readFileBytes(path);
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels, 4);
    if (!pixels) throw Error(path, "", std::string("cannot decode image: ") + stbi_failure_reason());
    Image image{w, h, std::vector<std::uint8_t>(pixels, pixels + std::size_t(w) * h * 4)};
    stbi_image_free(pixels);
    return image;
}

Image cubeCross(const Image faces[6]) {
    const int n = faces[0].width;
    Image cross{4 * n, 3 * n, std::vector<std::uint8_t>(std::size_t(4 * n) * (3 * n) * 4, 0)};
    // (column, row) of each face in the 4x3 grid.
    const int cell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < n; ++y)
            std::memcpy(&cross.rgba[(std::size_t(cell[f][1] * n + y) * (4 * n) + cell[f][0] * n) * 4],
                        &faces[f].rgba[std::size_t(y) * n * 4], std::size_t(n) * 4);
    return cross;
}

HdrImage readHdrImage(const std::string& path) {
    const auto bytes = readFileBytes(path);
    const int size = static_cast<int>(bytes.size());
    if (!stbi_is_hdr_from_memory(bytes.data(), size))
        throw Error(path, "", "is not a Radiance HDR (.hdr) image");
    int w = 0, h = 0, channels = 0;
    float* pixels = stbi_loadf_from_memory(bytes.data(), size, &w, &h, &channels, 3);
    if (!pixels) throw Error(path, "", std::string("cannot decode HDR image: ") + stbi_failure_reason());
    HdrImage image{w, h, std::vector<float>(pixels, pixels + std::size_t(w) * h * 3)};
    stbi_image_free(pixels);
    return image;
}

}  // namespace speculum
