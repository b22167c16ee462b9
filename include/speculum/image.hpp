// An RGBA8 image, row 0 at the top, and PNG or JPEG output.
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

enum class ImageFormat { Png, Jpeg };

// The format a file name asks for by its extension: .png, or .jpg/.jpeg (any case). A device
// or FIFO without an extension (/dev/null, /dev/stdout) gets PNG. Throws speculum::Error naming
// `path` for any other extension, so that `-o out.exr` is refused rather than written as PNG.
ImageFormat imageFormatFor(const std::string& path);

// Checks, before any rendering, that writeImage(…, path) can succeed as far as the path goes:
// a known extension, an existing writable directory, and something that may be written (see
// writeImage). Writes nothing. Throws speculum::Error naming `path`.
void checkImageOutput(const std::string& path);

// Writes `image` in the format its extension names (imageFormatFor), completely or not at all.
// A regular file is replaced atomically (a temporary file beside it, renamed into place, its
// permissions kept); a symbolic link is written through to the file it names; a character
// device or a FIFO (/dev/null, /dev/stdout) is written in place and never replaced; a
// directory, a block device or a socket is refused. Throws speculum::Error on failure.
void writeImage(const Image& image, const std::string& path);

// The same, always as PNG whatever the file name says.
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

// Linear RGB OpenEXR (tinyexr): half floats by default, 32-bit floats with half = false; written
// completely or not at all, like writeImage. Throws speculum::Error naming `path` on failure.
void writeExr(const HdrImage& image, const std::string& path, bool half = true);

// Checks, before any work, that writeExr(…, path) can succeed as far as the path goes: the
// extension .exr (any case) and a writable place (as checkImageOutput). Writes nothing.
void checkExrOutput(const std::string& path);

// Reads an OpenEXR image's RGB channels as linear floats. Throws speculum::Error on failure.
HdrImage readExr(const std::string& path);

}  // namespace speculum
