// Radiance RGBE (.hdr) decoding with bounds checks.
//
// The format (Greg Ward, "Real Pixels", Graphics Gems II, 1991, and the Radiance file format
// documentation, "Picture file format"): a text header of lines that starts with "#?RADIANCE"
// and ends with an empty line, a resolution line, then one record per scanline. Each pixel is
// 4 bytes, R, G, B mantissas sharing the exponent E: value = mantissa * 2^(E - 136) (E = 0: black).
// A scanline from 8 to 32767 pixels wide may be run-length encoded: the bytes 2, 2, then the width
// as two bytes (high, low), then the four components one after another, each as runs (a count
// above 128: count - 128 copies of the next byte) and dumps (a count up to 128: that many bytes).
// Any other scanline is flat, 4 bytes a pixel. The older run-length scheme (pixels 1, 1, 1, n
// repeating the previous one) is not read specially, as stb_image does not either.
#include "image/radiance_hdr.hpp"

#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>
#include <vector>

#include "speculum/error.hpp"

namespace speculum {
namespace {

constexpr std::string_view kSignatures[] = {"#?RADIANCE", "#?RGBE"};
constexpr int kMinRunLengthWidth = 8;      // narrower scanlines are always flat
constexpr int kMaxRunLengthWidth = 32767;  // the width must fit 15 bits
constexpr int kLongestRun = 127;

// Reads the header line by line; each line ends with '\n'.
class HeaderReader {
  public:
    explicit HeaderReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

    std::optional<std::string_view> nextLine() {
        const auto* begin = bytes_.data() + offset_;
        const auto* end = static_cast<const std::uint8_t*>(
            std::memchr(begin, '\n', bytes_.size() - offset_));
        if (!end) return std::nullopt;
        offset_ += static_cast<std::size_t>(end - begin) + 1;
        return std::string_view(reinterpret_cast<const char*>(begin), static_cast<std::size_t>(end - begin));
    }
    std::size_t offset() const { return offset_; }

  private:
    std::span<const std::uint8_t> bytes_;
    std::size_t offset_ = 0;
};

// Splits at runs of spaces or tabs.
std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// A side length: decimal digits only, 1 to kMaxHdrSide.
std::optional<int> parseSide(std::string_view text) {
    if (text.empty() || text.size() > 6) return std::nullopt;
    int value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        value = value * 10 + (c - '0');
    }
    return value;
}

void parseResolution(std::string_view line, RadianceHeader& header, const std::string& name) {
    const std::vector<std::string_view> w = words(line);
    const std::string shown(line.substr(0, 40));
    if (w.size() != 4 || (w[0] != "-Y" && w[0] != "+Y" && w[0] != "-X" && w[0] != "+X"))
        throw Error(name, "", "bad resolution line \"" + shown + "\" (expected \"-Y height +X width\")");
    if (w[0] != "-Y" || w[2] != "+X")
        throw Error(name, "", "orientation \"" + shown +
                                  "\" is not supported; only the standard \"-Y height +X width\" (rows top to "
                                  "bottom, pixels left to right)");
    const std::optional<int> height = parseSide(w[1]);
    const std::optional<int> width = parseSide(w[3]);
    if (!height || !width)
        throw Error(name, "", "bad resolution line \"" + shown + "\" (the sizes must be whole numbers)");
    if (*width < 1 || *height < 1) throw Error(name, "", "the image is empty (" + shown + ")");
    if (*width > kMaxHdrSide || *height > kMaxHdrSide)
        throw Error(name, "", "is " + std::to_string(*width) + "x" + std::to_string(*height) +
                                  ", larger than the limit of " + std::to_string(kMaxHdrSide) + " pixels a side");
    if (std::size_t(*width) * std::size_t(*height) > kMaxHdrPixels)
        throw Error(name, "", "is " + std::to_string(*width) + "x" + std::to_string(*height) +
                                  ", more than the limit of " + std::to_string(kMaxHdrPixels >> 20) +
                                  " Mpixel for a panorama");
    header.width = *width;
    header.height = *height;
}

bool mayBeRunLength(int width) { return width >= kMinRunLengthWidth && width <= kMaxRunLengthWidth; }

// The fewest bytes a scanline can take: flat, or run-length with the longest runs.
std::size_t minimumScanlineBytes(int width) {
    const std::size_t flat = std::size_t(4) * std::size_t(width);
    if (!mayBeRunLength(width)) return flat;
    const std::size_t runs = (std::size_t(width) + kLongestRun - 1) / kLongestRun;
    return std::min(flat, 4 + 4 * 2 * runs);
}

// Reads scanlines into RGBE bytes, every read checked against the end of the data.
class ScanlineReader {
  public:
    ScanlineReader(std::span<const std::uint8_t> data, const RadianceHeader& header, const std::string& name)
        : data_(data), width_(header.width), height_(header.height), name_(name) {}

    // Scanline `y` (from 0) into rgbe, 4 bytes a pixel.
    void read(int y, std::vector<std::uint8_t>& rgbe) {
        y_ = y;
        if (mayBeRunLength(width_) && remaining() >= 4 && data_[pos_] == 2 && data_[pos_ + 1] == 2 &&
            (data_[pos_ + 2] & 0x80) == 0)
            readRunLength(rgbe);
        else
            readFlat(rgbe);
    }

  private:
    std::size_t remaining() const { return data_.size() - pos_; }

    std::string scanline() const {
        return "scanline " + std::to_string(y_ + 1) + " of " + std::to_string(height_);
    }
    [[noreturn]] void corrupt(const std::string& why) const {
        throw Error(name_, "", "corrupt: " + scanline() + ": " + why);
    }
    void need(std::size_t n) const {
        if (remaining() < n) throw Error(name_, "", "truncated: " + scanline() + " ends early");
    }

    void readFlat(std::vector<std::uint8_t>& rgbe) {
        const std::size_t n = std::size_t(4) * std::size_t(width_);
        need(n);
        std::memcpy(rgbe.data(), data_.data() + pos_, n);
        pos_ += n;
    }

    void readRunLength(std::vector<std::uint8_t>& rgbe) {
        const int length = (data_[pos_ + 2] << 8) | data_[pos_ + 3];
        if (length != width_)
            corrupt("a run-length scanline of " + std::to_string(length) + " pixels in an image " +
                    std::to_string(width_) + " wide");
        pos_ += 4;
        for (int component = 0; component < 4; ++component) {
            int x = 0;
            while (x < width_) {
                need(1);
                const int code = data_[pos_++];
                const bool run = code > 128;
                const int count = run ? code - 128 : code;
                if (count > width_ - x) corrupt("a run goes past the end of the scanline");
                need(run ? 1 : std::size_t(count));
                for (int i = 0; i < count; ++i) rgbe[std::size_t(x + i) * 4 + component] = data_[run ? pos_ : pos_ + i];
                pos_ += run ? 1 : std::size_t(count);
                x += count;  // a count of 0 makes no progress but has consumed a byte, so this ends
            }
        }
    }

    std::span<const std::uint8_t> data_;
    std::size_t pos_ = 0;
    int width_, height_;
    int y_ = 0;
    const std::string& name_;
};

// value = mantissa * 2^(E - 128 - 8), as stb_image and Radiance's colr_color (without its
// half-step offset, so that images decode exactly as they did through stb).
void toFloat(const std::uint8_t* rgbe, float* rgb) {
    if (rgbe[3] == 0) {
        rgb[0] = rgb[1] = rgb[2] = 0.0f;
        return;
    }
    const float scale = std::ldexp(1.0f, int(rgbe[3]) - (128 + 8));
    for (int c = 0; c < 3; ++c) rgb[c] = float(rgbe[c]) * scale;
}

}  // namespace

bool hasRadianceSignature(std::span<const std::uint8_t> bytes) {
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    for (std::string_view signature : kSignatures)
        if (text.substr(0, signature.size() + 1) == std::string(signature) + "\n") return true;
    return false;
}

RadianceHeader parseRadianceHeader(std::span<const std::uint8_t> bytes, const std::string& name) {
    if (!hasRadianceSignature(bytes))
        throw Error(name, "", "is not a Radiance HDR (.hdr) image (it does not start with \"#?RADIANCE\")");
    HeaderReader reader(bytes);
    reader.nextLine();  // the signature
    for (;;) {
        const std::optional<std::string_view> line = reader.nextLine();
        if (!line) throw Error(name, "", "truncated: the header does not end (no empty line)");
        if (line->empty() || *line == "\r") break;
        constexpr std::string_view kFormat = "FORMAT=";
        if (line->substr(0, kFormat.size()) == kFormat) {
            const std::vector<std::string_view> format = words(line->substr(kFormat.size()));
            if (format.size() != 1 || format[0] != "32-bit_rle_rgbe")
                throw Error(name, "", "has pixel format \"" + std::string(line->substr(kFormat.size(), 40)) +
                                          "\"; only 32-bit_rle_rgbe is supported");
        }
    }
    const std::optional<std::string_view> resolution = reader.nextLine();
    if (!resolution) throw Error(name, "", "truncated: the header ends before the resolution line");
    RadianceHeader header;
    parseResolution(*resolution, header, name);
    header.pixel_offset = reader.offset();
    return header;
}

HdrImage decodeRadianceHdr(std::span<const std::uint8_t> bytes, const std::string& name) {
    const RadianceHeader header = parseRadianceHeader(bytes, name);
    const std::span<const std::uint8_t> data = bytes.subspan(header.pixel_offset);
    // Refuse before allocating: a header may claim any size over a few bytes of data.
    const std::size_t least = minimumScanlineBytes(header.width) * std::size_t(header.height);
    if (data.size() < least)
        throw Error(name, "", "truncated: " + std::to_string(data.size()) + " bytes of pixels, a " +
                                  std::to_string(header.width) + "x" + std::to_string(header.height) +
                                  " image needs at least " + std::to_string(least));

    HdrImage image{header.width, header.height, std::vector<float>(std::size_t(header.width) * header.height * 3)};
    std::vector<std::uint8_t> rgbe(std::size_t(header.width) * 4);
    ScanlineReader scanlines(data, header, name);
    for (int y = 0; y < header.height; ++y) {
        scanlines.read(y, rgbe);
        float* row = image.rgb.data() + std::size_t(y) * header.width * 3;
        for (int x = 0; x < header.width; ++x) toFloat(&rgbe[std::size_t(x) * 4], row + std::size_t(x) * 3);
    }
    return image;
}

}  // namespace speculum
