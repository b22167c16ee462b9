// Radiance RGBE (.hdr) images, decoded with every length checked against the bytes there are.
// stb_image's decoder reads zeros past the end of its input and loops forever on a truncated
// run-length scanline, so Speculum reads the format itself (docs/scene-format.md, "Resource bounds").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "speculum/image.hpp"

namespace speculum {

// Bounds on a panorama: 16384 pixels a side (the GL 4.5 minimum texture size) and 64 Mpixel in
// all (768 MiB of RGB floats; an 8192 x 4096 "8K" panorama is 32 Mpixel).
inline constexpr int kMaxHdrSide = 16384;
inline constexpr std::size_t kMaxHdrPixels = std::size_t(64) << 20;

struct RadianceHeader {
    int width = 0;
    int height = 0;
    std::size_t pixel_offset = 0;  // where the scanlines start
};

// True when the bytes start with a Radiance signature ("#?RADIANCE" or "#?RGBE").
bool hasRadianceSignature(std::span<const std::uint8_t> bytes);

// The header: signature, FORMAT=32-bit_rle_rgbe (or no FORMAT line), a blank line, then the
// standard resolution line "-Y height +X width". Throws Error(name, "", reason) otherwise, or when
// the size is beyond the bounds above.
RadianceHeader parseRadianceHeader(std::span<const std::uint8_t> bytes, const std::string& name);

// The whole image as linear RGB floats, row 0 at the top. Throws Error(name, "", reason) for a
// bad header, a truncated or corrupt scanline; allocates only once the header and the data size
// are plausible.
HdrImage decodeRadianceHdr(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace speculum
