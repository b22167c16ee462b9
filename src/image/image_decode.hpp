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

// Whether `bytes` start with the PNG signature (ISO/IEC 15948 §5.2).
bool hasPngSignature(std::span<const std::uint8_t> bytes);
// Whether `bytes` start as a JPEG does: the start-of-image marker and a marker after it (ITU T.81
// §B.1.1.3, §B.2.1).
bool hasJpegSignature(std::span<const std::uint8_t> bytes);

// A PNG's width and height as its IHDR chunk gives them (ISO/IEC 15948 §11.2.2: big-endian, at
// bytes 16 and 20), where `bytes` start with the signature and that chunk; else none. stb_image
// refuses a PNG of more than 2^30 bytes without saying its size, so both decoders read it here
// first to say what is wrong.
struct PngSize {
    std::uint32_t width = 0, height = 0;
};
std::optional<PngSize> pngHeaderSize(std::span<const std::uint8_t> bytes);

// Where a PNG's chunks (ISO/IEC 15948 §5.3: a 4-byte big-endian length, a 4-byte type, the
// data, a CRC) claim more data than `bytes` holds after them: the reason, naming the chunk,
// else empty. stb_image grows its buffer to an IDAT chunk's claimed length before reading the
// data, so a few bytes claiming 2^30 would cost it 1 to 2 GiB.
std::string pngChunkOverrun(std::span<const std::uint8_t> bytes);

// The width and height stb_image's header reader gives, but for a top-down BMP's height, which
// it gives negative (its loader flips the rows) and which comes back positive here. False where
// stb_image cannot read the header.
bool imageHeaderSize(std::span<const std::uint8_t> bytes, int& width, int& height);

// Where `bytes`, an image whose header (as stb_image reads it) gives `width` x `height`, hold less
// than that image needs: the reason, else empty. stb_image reads zeros past the end of a BMP, TGA
// or JPEG and returns a silently wrong image (a JPEG's with a large header after seconds), so both
// decoders ask this first: a BMP or TGA shorter than its rows or run-length packets, a JPEG with
// less than a bit for each 8 x 8 block or no end-of-image marker after its last scan. A PNG's
// chunks are pngChunkOverrun's to check, before the header is read.
std::string imageTruncation(std::span<const std::uint8_t> bytes, int width, int height);

// Where a JPEG's scan decodes with a Huffman table that no DHT segment before it defines (ITU
// T.81 §B.2.4.2: a table is specified before the scan that uses it): the reason, naming the
// scan and the table, else empty (also for any other format). stb_image 2.27 reads such a
// table from memory it never initialised, and asserts or decodes garbage.
std::string jpegUndefinedTable(std::span<const std::uint8_t> bytes);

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
