// 8-bit images (cube-map faces, models' textures) decoded through stb_image, after checks of
// their own: the format by its signature, the size from the header before any pixel is decoded,
// and the data's length.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "speculum/image.hpp"

namespace speculum {

// Bounds on an 8-bit image: 16384 pixels a side (the GL 4.5 minimum texture size) and 64 Mpixel
// (256 MiB as RGBA8; six 8192 x 8192 cube faces are 1.5 GiB).
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::size_t kMaxImagePixels = std::size_t(64) << 20;

// A PNG's width and height as its IHDR chunk gives them (ISO/IEC 15948 §11.2.2: big-endian, at
// bytes 16 and 20), where `bytes` start with the signature and that chunk; else none. stb_image
// refuses a PNG of more than 2^30 bytes without saying its size, so decodeLdrImage reads it here
// first to say what is wrong.
struct PngSize {
    std::uint32_t width = 0, height = 0;
};
std::optional<PngSize> pngHeaderSize(std::span<const std::uint8_t> bytes);

// What a caller of decodeLdrImage takes, beyond the bound on a side (kMaxImageSide).
struct LdrImageRules {
    // glTF's images are PNG or JPEG (glTF 2.0 §3.8.1); cube faces and OBJ textures may also be
    // BMP or TGA. No other format reaches stb_image, whose other loaders a hostile file can spin.
    bool png_or_jpeg_only = false;
    // Which images these are, for the message refusing another format ("glTF images").
    std::string what = "8-bit images";
    // Pixels an image may have; a model's textures are bounded together instead, by `admit`.
    std::size_t max_pixels = kMaxImagePixels;
    // Given the width and height once every check has passed, before stb_image allocates; throws
    // to refuse the image.
    std::function<void(int width, int height)> admit;
};

// An image of the formats `rules` take, as RGBA8: cube faces (readImage) and models' textures
// alike. Throws Error(name, "", reason): another format (named, where known), beyond the bounds,
// truncated, corrupt, or refused by rules.admit.
Image decodeLdrImage(std::span<const std::uint8_t> bytes, const std::string& name, const LdrImageRules& rules = {});

}  // namespace speculum
