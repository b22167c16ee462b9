// An RGBA8 image, row 0 at the top, and PNG output.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace speculum {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 is the top row

    glm::u8vec4 at(int x, int y) const {
        const std::size_t i = (std::size_t(y) * width + x) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
};

// Writes a PNG atomically: to a temporary file beside `path`, renamed into place when complete,
// so that a failure never leaves a half-written file. Throws speculum::Error on failure.
void writePng(const Image& image, const std::string& path);

// Reads a PNG (or any format stb_image decodes) as RGBA8. Throws speculum::Error on failure.
Image readImage(const std::string& path);

// Six cube faces (+X, −X, +Y, −Y, +Z, −Z, square, one size) laid out as a horizontal cross:
// +Y above +Z, then −X +Z +X −Z in a row, −Y below, the edges meeting as on the cube.
Image cubeCross(const Image faces[6]);

// An HDR image, linear RGB floats, row 0 at the top.
struct HdrImage {
    int width = 0;
    int height = 0;
    std::vector<float> rgb;
};

// Reads a Radiance HDR (.hdr) image; anything else is an error.
HdrImage readHdrImage(const std::string& path);

}  // namespace speculum
