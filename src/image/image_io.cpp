// Image input through stb_image, and the cube cross layout.
#include <stb_image.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "image/image_decode.hpp"
#include "image/radiance_hdr.hpp"
#include "scene/files.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"

namespace speculum {

Image readImage(const std::string& path) {
    // Format, size and length are checked before stb_image decodes (image/image_decode.cpp).
    return decodeLdrImage(readFileBytes(path, kMaxImageFileBytes), path);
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
    // Decoded here, not by stb_image, which loops forever on a truncated file (image/radiance_hdr.cpp).
    return decodeRadianceHdr(readFileBytes(path, kMaxImageFileBytes), path);
}

}  // namespace speculum
