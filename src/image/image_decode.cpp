// 8-bit image decoding: stb_image decodes, but only what these checks let through. stb reads
// zeros past the end of a truncated BMP, TGA or JPEG and returns a silently wrong image, tries
// every format it knows (some with loops a hostile file can spin), and names a failure with a
// terse code; so the format, the size and the data's length are checked here first.
#include "image/image_decode.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <string_view>

#include "image/radiance_hdr.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

// Whether `bytes` start with the PNG signature (ISO/IEC 15948 §5.2).
bool hasPngSignature(std::span<const std::uint8_t> bytes) {
    static constexpr std::uint8_t kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    return bytes.size() >= sizeof kSignature && std::equal(std::begin(kSignature), std::end(kSignature), bytes.begin());
}

// Whether `bytes` start as a JPEG does: the start-of-image marker and a marker after it (ITU T.81
// §B.1.1.3, §B.2.1).
bool hasJpegSignature(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
}

enum class Format { Png, Jpeg, Bmp, Tga, Gif, Psd, Pic, Pnm, RadianceHdr, Unknown };

bool startsWith(std::span<const std::uint8_t> bytes, std::initializer_list<std::uint8_t> signature) {
    return bytes.size() >= signature.size() && std::equal(signature.begin(), signature.end(), bytes.begin());
}

std::uint32_t littleEndian(std::span<const std::uint8_t> bytes, std::size_t at, int size) {
    std::uint32_t value = 0;
    for (int i = size - 1; i >= 0; --i) value = (value << 8) | bytes[at + std::size_t(i)];
    return value;
}

std::uint32_t bigEndian32(std::span<const std::uint8_t> bytes, std::size_t at) {
    return (std::uint32_t(bytes[at]) << 24) | (std::uint32_t(bytes[at + 1]) << 16) |
           (std::uint32_t(bytes[at + 2]) << 8) | bytes[at + 3];
}

// The format by its signature (TGA has none: it is what stb_image recognises of the rest).
Format sniff(std::span<const std::uint8_t> bytes) {
    if (hasPngSignature(bytes)) return Format::Png;
    if (hasJpegSignature(bytes)) return Format::Jpeg;
    if (startsWith(bytes, {'B', 'M'})) return Format::Bmp;
    if (startsWith(bytes, {'G', 'I', 'F', '8'})) return Format::Gif;
    if (startsWith(bytes, {'8', 'B', 'P', 'S'})) return Format::Psd;
    if (startsWith(bytes, {0x53, 0x80, 0xf6, 0x34})) return Format::Pic;
    if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '6')) return Format::Pnm;
    if (hasRadianceSignature(bytes)) return Format::RadianceHdr;
    if (stbi_info_from_memory(bytes.data(), static_cast<int>(bytes.size()), nullptr, nullptr, nullptr))
        return Format::Tga;
    return Format::Unknown;
}

const char* nameOf(Format format) {
    switch (format) {
        case Format::Png: return "PNG";
        case Format::Jpeg: return "JPEG";
        case Format::Bmp: return "BMP";
        case Format::Tga: return "TGA";
        case Format::Gif: return "GIF";
        case Format::Psd: return "Photoshop (PSD)";
        case Format::Pic: return "Softimage PIC";
        case Format::Pnm: return "PNM";
        case Format::RadianceHdr: return "Radiance HDR";
        case Format::Unknown: break;
    }
    return "unknown";
}

// Where run-length TGA data (Truevision TGA 2.0 specification, image types 9 to 11) of `pixels`
// pixels of `pixel` bytes ends: each packet is a byte, then one pixel repeated (count - 127
// times, high bit set) or count + 1 literal pixels, of which stb_image reads only those the
// image still needs. One past the data where it ends early.
std::size_t tgaRunLengthEnd(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t pixels,
                            std::size_t pixel) {
    std::size_t done = 0;
    while (done < pixels) {
        if (at >= bytes.size()) return bytes.size() + 1;
        const std::uint8_t packet = bytes[at++];
        const std::size_t count = std::min(std::size_t(packet & 0x7f) + 1, pixels - done);
        at += (packet & 0x80) ? pixel : count * pixel;
        done += count;
    }
    return at;
}

// The fewest bytes the header's size needs, where the format says without decoding, as
// stb_image reads them; 0 where it does not (PNG: stb_image checks its zlib stream itself).
std::size_t leastBytes(Format format, std::span<const std::uint8_t> bytes, int width, int height) {
    const auto pixels = std::size_t(width) * std::size_t(height);
    if (format == Format::Bmp && bytes.size() >= 34 && littleEndian(bytes, 14, 4) >= 40 && height > 0) {
        // BITMAPINFOHEADER: bits per pixel at 28, compression at 30 (0: none, 3: bit fields).
        // Rows pad to 4 bytes, but stb_image does not need the last row's padding.
        const std::uint32_t bits = littleEndian(bytes, 28, 2);
        const std::uint32_t compression = littleEndian(bytes, 30, 4);
        if (compression != 0 && compression != 3) return 0;
        const std::size_t row = (std::size_t(width) * bits + 31) / 32 * 4;
        const std::size_t last_row = (std::size_t(width) * bits + 7) / 8;
        return littleEndian(bytes, 10, 4) + row * std::size_t(height - 1) + last_row;
    }
    if (format == Format::Tga && bytes.size() >= 18) {
        // After the header and the image ID, a colour map where its type (byte 1) says so:
        // stb_image skips its first-entry index in bytes, then reads its entries.
        const std::size_t id = bytes[0];
        const bool mapped = bytes[1] != 0;
        const std::size_t palette =
            mapped ? littleEndian(bytes, 3, 2) + littleEndian(bytes, 5, 2) * ((bytes[7] + 7u) / 8u) : 0;
        const std::size_t pixel = (bytes[16] + 7u) / 8u;
        const std::size_t start = 18 + id + palette;
        return bytes[2] >= 9 ? tgaRunLengthEnd(bytes, start, pixels, pixel) : start + pixels * pixel;
    }
    // JPEG (ITU T.81): every 8 x 8 block of the full-resolution component codes its DC value with
    // a Huffman code of at least one bit, in baseline and progressive files alike; stb_image
    // decodes a shorter file's missing blocks as zeros, taking seconds for a large header.
    if (format == Format::Jpeg) return pixels / 512;
    return 0;
}

// Walks a JPEG's marker segments from its start-of-image (ITU T.81 §B.1.1: 0xFF, a code, then
// for most codes a 2-byte length that counts itself), calling visit(code, segment) with each
// segment's bytes past its length (cut at the end of the file); a visit that returns false
// stops the walk. After a start-of-scan header come entropy-coded data, where a 0xFF is
// followed by 0x00 (a stuffed byte) or a restart marker (0xD0 to 0xD7); any other code is the
// next marker. Bytes between segments are skipped, as stb_image skips them. Returns whether the
// walk reached the end-of-image marker.
template <typename Visit>
bool walkJpegSegments(std::span<const std::uint8_t> bytes, Visit&& visit) {
    const auto restart = [](std::uint8_t code) { return code >= 0xd0 && code <= 0xd7; };
    std::size_t at = 2;  // past the start-of-image marker
    while (at + 1 < bytes.size()) {
        const std::uint8_t code = bytes[at + 1];
        if (bytes[at] != 0xff || code == 0xff) {  // padding, or fill bytes before a marker
            ++at;
            continue;
        }
        at += 2;
        if (code == 0xd9) return true;
        if (code == 0x01 || restart(code)) continue;  // TEM and RSTn stand alone
        if (at + 2 > bytes.size()) return false;
        const std::size_t next = at + (std::size_t(bytes[at]) << 8 | bytes[at + 1]);
        const std::size_t from = std::min(at + 2, bytes.size()), to = std::min(next, bytes.size());
        if (!visit(code, bytes.subspan(from, to > from ? to - from : 0))) return false;
        at = next;
        if (code == 0xda)
            while (at + 1 < bytes.size() &&
                   !(bytes[at] == 0xff && bytes[at + 1] != 0x00 && !restart(bytes[at + 1])))
                ++at;
    }
    return false;
}

// Whether a JPEG's segments reach the end-of-image marker: a file cut short lacks it, and what
// follows it (a motion photo's video, a second picture) is not the image's.
bool jpegIsComplete(std::span<const std::uint8_t> bytes) {
    return walkJpegSegments(bytes, [](std::uint8_t, std::span<const std::uint8_t>) { return true; });
}

// Where `bytes`, a `format` image whose header (as stb_image reads it) gives `width` x `height`,
// hold less than that image needs: the reason, else empty. stb_image reads zeros past the end of
// a BMP, TGA or JPEG and returns a silently wrong image (a JPEG's with a large header after
// seconds), so decodeLdrImage asks this first: a BMP or TGA shorter than its rows or run-length
// packets, a JPEG with less than a bit for each 8 x 8 block or no end-of-image marker after its
// last scan. A PNG's chunks are pngChunkOverrun's to check, before the header is read.
std::string truncation(Format format, std::span<const std::uint8_t> bytes, int width, int height) {
    const std::size_t least = leastBytes(format, bytes, width, height);
    if (bytes.size() < least)
        return std::to_string(bytes.size()) + " bytes, a " + std::to_string(width) + "x" + std::to_string(height) +
               " image needs at least " + std::to_string(least);
    if (format == Format::Jpeg && !jpegIsComplete(bytes)) return "no end-of-image marker after the last scan";
    return "";
}

// stb_image's reason for its last failure, in parentheses, or nothing where it gave none (it
// returns null before its first failure in a thread, and some paths fail without one).
std::string stbReason(const std::string& lead = "") {
    const char* reason = stbi_failure_reason();
    return reason && *reason ? " (" + lead + reason + ")" : "";
}

void checkSize(int width, int height, std::size_t max_pixels, const std::string& name) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 1 || height < 1) throw Error(name, "", "the image is empty (" + size + ")");
    if (width > kMaxImageSide || height > kMaxImageSide)
        throw Error(name, "", "is " + size + ", larger than the limit of " + std::to_string(kMaxImageSide) +
                                  " pixels a side");
    if (std::size_t(width) * std::size_t(height) > max_pixels)
        throw Error(name, "", "is " + size + ", more than the limit of " + std::to_string(max_pixels >> 20) +
                                  " Mpixel for an image");
}

}  // namespace

std::optional<PngSize> pngHeaderSize(std::span<const std::uint8_t> bytes) {
    if (!hasPngSignature(bytes) || bytes.size() < 24 ||
        std::string_view(reinterpret_cast<const char*>(&bytes[12]), 4) != "IHDR")
        return std::nullopt;
    return PngSize{bigEndian32(bytes, 16), bigEndian32(bytes, 20)};
}

namespace {

// The width and height stb_image's header reader gives, but for a top-down BMP's height, which
// it gives negative (its loader flips the rows) and which comes back positive here. False where
// stb_image cannot read the header.
bool imageHeaderSize(std::span<const std::uint8_t> bytes, int& width, int& height) {
    if (bytes.size() > std::size_t(INT32_MAX)) return false;
    if (!stbi_info_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, nullptr)) return false;
    if (height < 0) height = height == INT32_MIN ? 0 : -height;
    return true;
}

// Where a JPEG's scan decodes with a Huffman table that no DHT segment before it defines (ITU
// T.81 §B.2.4.2: a table is specified before the scan that uses it): the reason, naming the
// scan and the table, else empty (also for any other format). stb_image 2.27 reads such a
// table from memory it never initialised, and asserts or decodes garbage.
std::string jpegUndefinedTable(std::span<const std::uint8_t> bytes) {
    if (sniff(bytes) != Format::Jpeg) return "";
    bool defined[2][4] = {};  // [DC, AC][table id]
    bool progressive = false;
    int scan = 0;
    std::string why;
    walkJpegSegments(bytes, [&](std::uint8_t code, std::span<const std::uint8_t> segment) {
        if (code == 0xc2) progressive = true;
        if (code == 0xc4) {
            // Tables: class and id in one byte, 16 code-length counts, then that many values.
            for (std::size_t t = 0; t + 17 <= segment.size();) {
                const int table_class = segment[t] >> 4, id = segment[t] & 15;
                if (table_class <= 1 && id <= 3) defined[table_class][id] = true;
                std::size_t values = 0;
                for (std::size_t i = 1; i <= 16; ++i) values += segment[t + i];
                t += 17 + values;
            }
        }
        if (code != 0xda || segment.empty()) return true;
        ++scan;
        // Components, each with its DC and AC table ids, then Ss, Se and Ah/Al (§B.2.3).
        const std::size_t components = segment[0];
        const std::size_t spectral = 1 + 2 * components;
        if (spectral + 3 > segment.size()) return false;  // stb_image refuses a short scan header itself
        const int ss = segment[spectral], ah = segment[spectral + 2] >> 4;
        // A progressive scan codes DC (its first pass only) or AC, a sequential one both.
        const bool uses_dc = !progressive || (ss == 0 && ah == 0);
        const bool uses_ac = !progressive || ss > 0;
        const auto undefined = [&](const char* kind, int id, int table_class) {
            if (id <= 3 && defined[table_class][id]) return false;
            why = "scan " + std::to_string(scan) + " decodes with Huffman table " + kind + " " + std::to_string(id) +
                  ", which no DHT segment before it defines";
            return true;
        };
        for (std::size_t c = 0; c < components; ++c) {
            const int dc = segment[2 + 2 * c] >> 4, ac = segment[2 + 2 * c] & 15;
            if ((uses_dc && undefined("DC", dc, 0)) || (uses_ac && undefined("AC", ac, 1))) return false;
        }
        return true;
    });
    return why;
}

// Where a PNG's chunks (ISO/IEC 15948 §5.3: a 4-byte big-endian length, a 4-byte type, the
// data, a CRC) claim more data than `bytes` holds after them: the reason, naming the chunk,
// else empty. stb_image grows its buffer to an IDAT chunk's claimed length before reading the
// data, so a few bytes claiming 2^30 would cost it 1 to 2 GiB.
std::string pngChunkOverrun(std::span<const std::uint8_t> bytes) {
    // From the first chunk, past the 8-byte signature, to IEND. A file that ends between chunks
    // or inside a CRC is stb_image's to refuse: it allocates by the lengths alone.
    for (std::size_t at = 8; at + 8 <= bytes.size();) {
        const std::uint32_t length = bigEndian32(bytes, at);
        const std::string_view type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
        const std::size_t follow = bytes.size() - (at + 8);
        if (length > follow) {
            const bool letters = std::all_of(type.begin(), type.end(), [](char c) {
                return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
            });
            return (letters ? "its " + std::string(type) + " chunk" : std::string("a chunk")) + " at byte " +
                   std::to_string(at) + " claims " + std::to_string(length) + " bytes of data, but only " +
                   std::to_string(follow) + " follow";
        }
        if (type == "IEND") break;
        at += 12 + std::size_t(length);
    }
    return "";
}

}  // namespace

Image decodeLdrImage(std::span<const std::uint8_t> bytes, const std::string& name, const LdrImageRules& rules) {
    if (bytes.size() > std::size_t(INT32_MAX)) throw Error(name, "", "is too large to decode");
    const int size = static_cast<int>(bytes.size());
    const Format format = sniff(bytes);
    const char* const formats = rules.png_or_jpeg_only ? "PNG or JPEG" : "PNG, JPEG, BMP or TGA";
    const bool taken = format == Format::Png || format == Format::Jpeg ||
                       (!rules.png_or_jpeg_only && (format == Format::Bmp || format == Format::Tga));
    if (format == Format::Unknown)
        throw Error(name, "", bytes.empty() ? "is empty (not a " + std::string(formats) + " image)"
                                            : "is not a " + std::string(formats) + " image");
    if (!taken)
        throw Error(name, "", std::string("is a ") + nameOf(format) + " image; " + rules.what + " must be " + formats);
    const std::string corrupt = std::string("corrupt or truncated ") + nameOf(format) + " image";
    // stb_image's header reader refuses a PNG of more than 2^30 bytes as an "unknown image type".
    if (const std::optional<PngSize> png = pngHeaderSize(bytes)) {
        const std::uint32_t w = png->width, h = png->height;
        if (w > std::uint32_t(kMaxImageSide) || h > std::uint32_t(kMaxImageSide) || std::uint64_t(w) * h > rules.max_pixels)
            checkSize(int(std::min<std::uint32_t>(w, INT32_MAX)), int(std::min<std::uint32_t>(h, INT32_MAX)),
                      rules.max_pixels, name);
    }
    if (format == Format::Png)
        if (const std::string overrun = pngChunkOverrun(bytes); !overrun.empty())
            throw Error(name, "", "truncated PNG image: " + overrun);
    int width = 0, height = 0, channels = 0;
    if (!imageHeaderSize(bytes, width, height))
        throw Error(name, "", corrupt + stbReason("its header cannot be read: "));
    checkSize(width, height, rules.max_pixels, name);
    if (const std::string why = truncation(format, bytes, width, height); !why.empty())
        throw Error(name, "", "truncated " + std::string(nameOf(format)) + " image: " + why);
    if (const std::string why = jpegUndefinedTable(bytes); !why.empty()) throw Error(name, "", corrupt + ": " + why);
    if (rules.admit) rules.admit(width, height);

    stbi_uc* pixels = stbi_load_from_memory(bytes.data(), size, &width, &height, &channels, 4);
    if (!pixels) throw Error(name, "", corrupt + stbReason());
    Image image{width, height, std::vector<std::uint8_t>(pixels, pixels + std::size_t(width) * height * 4)};
    stbi_image_free(pixels);
    return image;
}

}  // namespace speculum
