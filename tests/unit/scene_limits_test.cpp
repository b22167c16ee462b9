// Hostile input to the scene loader, the file reader and the image decoders: each is one
// speculum::Error naming the file (and the key), found before any large allocation, never a hang.
#include <algorithm>
#include <gtest/gtest.h>

#include "test_dir.hpp"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "image/image_decode.hpp"
#include "image/radiance_hdr.hpp"
#include "scene/files.hpp"
#include "scene/shapes.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"
#include "speculum/scene_loader.hpp"

namespace speculum {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

const std::string kAssets = SPECULUM_ASSET_DIR;
const std::string kVenice = kAssets + "/environments/venice_sunset_1k.hdr";

// Runs `f`, which must throw a speculum::Error for `file` whose reason holds every word.
template <typename F>
testing::AssertionResult throwsError(F&& f, const std::string& file, std::initializer_list<const char*> words,
                                     const std::string& key = "") {
    try {
        f();
    } catch (const Error& e) {
        if (e.file() != file) return testing::AssertionFailure() << "file is '" << e.file() << "' in: " << e.what();
        if (e.key() != key) return testing::AssertionFailure() << "key is '" << e.key() << "' in: " << e.what();
        for (const char* word : words)
            if (e.reason().find(word) == std::string::npos)
                return testing::AssertionFailure() << "reason lacks '" << word << "': " << e.what();
        return testing::AssertionSuccess() << e.what();
    } catch (const std::exception& e) {
        return testing::AssertionFailure() << "threw a non-speculum exception: " << e.what();
    }
    return testing::AssertionFailure() << "no error";
}

testing::AssertionResult sceneFails(const std::string& text, const std::string& key,
                                    std::initializer_list<const char*> words,
                                    const std::vector<std::string>& overrides = {},
                                    const std::string& file = "limits.json") {
    return throwsError([&] { parseScene(text, "limits.json", ".", overrides); }, file, words, key);
}

std::string withObject(const std::string& object) { return R"({"objects": [)" + object + "]}"; }

Bytes readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

Bytes bytesOf(const std::string& text) { return {text.begin(), text.end()}; }

class SceneLimits : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = speculum::test::freshTestDir("speculum_limits_");
    }
    std::string write(const std::string& name, const Bytes& bytes) const {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                    static_cast<std::streamsize>(bytes.size()));
        return path;
    }
    std::string write(const std::string& name, const std::string& text) const { return write(name, bytesOf(text)); }
    fs::path dir_;
};

// ---- Radiance HDR ------------------------------------------------------------------------------

const std::string kHdrHeader = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n";

std::string hdrHeader(int width, int height) {
    return kHdrHeader + "-Y " + std::to_string(height) + " +X " + std::to_string(width) + "\n";
}

// RGBE to linear, as the format defines it: mantissa * 2^(exponent - 136), computed here apart
// from the decoder.
float rgbeValue(int mantissa, int exponent) { return exponent == 0 ? 0.0f : float(mantissa) * std::pow(2.0f, float(exponent - 136)); }

TEST(HdrLimits, DecodesTheRepositoryPanoramaExactlyAsStbDoes) {
    const Bytes bytes = readAll(kVenice);
    ASSERT_GT(bytes.size(), 1000u);
    const HdrImage ours = decodeRadianceHdr(bytes, kVenice);
    int w = 0, h = 0, n = 0;
    float* theirs = stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 3);
    ASSERT_NE(theirs, nullptr);
    EXPECT_EQ(ours.width, w);
    EXPECT_EQ(ours.height, h);
    ASSERT_EQ(ours.rgb.size(), std::size_t(w) * h * 3);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < ours.rgb.size(); ++i) differing += ours.rgb[i] != theirs[i];
    stbi_image_free(theirs);
    EXPECT_EQ(differing, 0u);
}

TEST_F(SceneLimits, TruncatedHdrIsAnErrorAtEveryCut) {
    // Each cut used to spin forever in stb's run-length loop; now each is one error, no hang.
    const Bytes whole = readAll(kVenice);
    for (double fraction : {0.001, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8,
                            0.85, 0.9, 0.95, 0.98, 0.99}) {
        const auto cut = static_cast<std::size_t>(fraction * double(whole.size()));
        const std::string path = write("cut.hdr", Bytes(whole.begin(), whole.begin() + long(cut)));
        const auto start = std::chrono::steady_clock::now();
        EXPECT_TRUE(throwsError([&] { readHdrImage(path); }, path, {"truncated"})) << "cut at " << cut;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5)) << "cut at " << cut;
    }
}

TEST_F(SceneLimits, TruncatedHdrNamesTheScanlineThatEndsEarly) {
    // Four flat scanlines of 8 pixels (32 bytes each), the data cut inside the third; long enough
    // for the shortest run-length encoding of all four (12 bytes each), so the decoder finds it.
    const std::string path = write("flat.hdr", hdrHeader(8, 4) + std::string(32 * 2 + 5, '\x80'));
    EXPECT_TRUE(throwsError([&] { readHdrImage(path); }, path, {"truncated", "scanline 3 of 4", "ends early"}));
}

TEST_F(SceneLimits, HdrClaimingAHugeSizeOverFourBytesIsRefusedAtOnce) {
    // 8192 x 16384 is beyond the pixel bound; 16384 x 4096 is within it but the data cannot hold it.
    const std::string huge = write("huge.hdr", hdrHeader(8192, 16384) + "abcd");
    EXPECT_TRUE(throwsError([&] { readHdrImage(huge); }, huge, {"8192x16384", "limit"}));
    const std::string wide = write("wide.hdr", hdrHeader(16384, 4096) + "abcd");
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(throwsError([&] { readHdrImage(wide); }, wide, {"truncated", "4 bytes"}));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1)) << "nothing may be decoded";
    const std::string side = write("side.hdr", hdrHeader(kMaxHdrSide + 1, 1) + "abcd");
    EXPECT_TRUE(throwsError([&] { readHdrImage(side); }, side, {"pixels a side"}));
    const std::string empty = write("empty.hdr", hdrHeader(0, 4));
    EXPECT_TRUE(throwsError([&] { readHdrImage(empty); }, empty, {"empty"}));
}

TEST_F(SceneLimits, HdrFlatPixelsDecodeToTheirRgbeValues) {
    // Width 2 is below the run-length minimum of 8: flat pixels.
    const unsigned char pixels[] = {128, 64, 32, 129, 0, 255, 1, 140, 9, 9, 9, 0, 200, 100, 50, 120};
    const std::string path = write("flat.hdr", hdrHeader(2, 2) + std::string(reinterpret_cast<const char*>(pixels), 16));
    const HdrImage image = readHdrImage(path);
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    for (int p = 0; p < 4; ++p)
        for (int c = 0; c < 3; ++c)
            EXPECT_FLOAT_EQ(image.rgb[std::size_t(p) * 3 + c], rgbeValue(pixels[p * 4 + c], pixels[p * 4 + 3]));
}

// One run-length scanline of width 8: each component one run of `value[k]`.
std::string runLengthScanline(const unsigned char value[4]) {
    std::string s = {2, 2, 0, 8};
    for (int k = 0; k < 4; ++k) s += {char(128 + 8), char(value[k])};
    return s;
}

TEST_F(SceneLimits, HdrRunLengthAndFlatScanlinesMixAsTheFormatAllows) {
    const unsigned char a[4] = {100, 50, 25, 130}, b[4] = {7, 8, 9, 135};
    std::string flat;
    for (int x = 0; x < 8; ++x) flat += std::string(reinterpret_cast<const char*>(b), 4);
    const std::string path = write("mixed.hdr", hdrHeader(8, 2) + runLengthScanline(a) + flat);
    const HdrImage image = readHdrImage(path);
    ASSERT_EQ(image.rgb.size(), 8u * 2 * 3);
    for (int x = 0; x < 8; ++x)
        for (int c = 0; c < 3; ++c) {
            EXPECT_FLOAT_EQ(image.rgb[std::size_t(x) * 3 + c], rgbeValue(a[c], a[3]));
            EXPECT_FLOAT_EQ(image.rgb[std::size_t(8 + x) * 3 + c], rgbeValue(b[c], b[3]));
        }
}

TEST_F(SceneLimits, HdrRunsPastTheScanlineOrOfTheWrongLengthAreCorrupt) {
    std::string overrun = {2, 2, 0, 8, char(128 + 9), 1};  // a run of 9 in a scanline of 8
    const std::string p1 = write("overrun.hdr", hdrHeader(8, 1) + overrun + std::string(64, '\1'));
    EXPECT_TRUE(throwsError([&] { readHdrImage(p1); }, p1, {"corrupt", "scanline 1 of 1", "past the end"}));
    std::string dump = {2, 2, 0, 8, 9};  // a dump of 9
    const std::string p2 = write("dump.hdr", hdrHeader(8, 1) + dump + std::string(64, '\1'));
    EXPECT_TRUE(throwsError([&] { readHdrImage(p2); }, p2, {"corrupt", "past the end"}));
    std::string length = {2, 2, 0, 9};  // the scanline says 9 pixels, the image 8
    const std::string p3 = write("length.hdr", hdrHeader(8, 1) + length + std::string(64, '\1'));
    EXPECT_TRUE(throwsError([&] { readHdrImage(p3); }, p3, {"corrupt", "9 pixels", "8 wide"}));
}

TEST_F(SceneLimits, HdrZeroLengthDumpsCannotSpin) {
    // A count of 0 (a dump of nothing) makes no progress; stb's decoder reads 0 for every byte
    // past the end of its data and so spins on it forever. Here each count consumes its byte,
    // and the data ends. (128 is a dump of 128, so there is no run of 0.)
    const std::string zeros = write("zeros.hdr", hdrHeader(8, 4) + std::string{2, 2, 0, 8} + std::string(4000, '\0'));
    EXPECT_TRUE(throwsError([&] { readHdrImage(zeros); }, zeros, {"truncated", "scanline 1 of 4"}));
}

TEST_F(SceneLimits, HdrHeadersOtherThanTheStandardOneAreRefusedByName) {
    struct Case {
        std::string text;
        const char* words;
    } cases[] = {
        {"#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\nabcd", "32-bit_rle_xyze"},
        {"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 1 +X 1\nabcd", "orientation"},
        {"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y one +X 1\nabcd", "resolution"},
        {"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", "header does not end"},
        {"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n", "resolution line"},
        {"P6 not radiance", "not a Radiance HDR"},
        {"", "not a Radiance HDR"},
    };
    for (const Case& c : cases) {
        const std::string path = write("bad.hdr", c.text);
        EXPECT_TRUE(throwsError([&] { readHdrImage(path); }, path, {c.words})) << c.text;
    }
    // Without a FORMAT line, the format is RGBE (the Radiance default).
    const unsigned char pixel[] = {128, 128, 128, 129};
    const std::string plain = write("plain.hdr", "#?RGBE\n\n-Y 1 +X 1\n" + std::string(reinterpret_cast<const char*>(pixel), 4));
    EXPECT_FLOAT_EQ(readHdrImage(plain).rgb[0], rgbeValue(128, 129));
}

// ---- 8-bit images ------------------------------------------------------------------------------

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<Bytes*>(context);
    out->insert(out->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
}

// A 16 x 16 gradient, encoded by stb_image_write (independent of the decoder under test).
Bytes encoded(const char* format) {
    std::vector<std::uint8_t> rgba(16 * 16 * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(i * 7);
    Bytes out;
    const std::string f = format;
    if (f == "png") stbi_write_png_to_func(appendBytes, &out, 16, 16, 4, rgba.data(), 16 * 4);
    if (f == "jpg") stbi_write_jpg_to_func(appendBytes, &out, 16, 16, 4, rgba.data(), 90);
    if (f == "bmp") stbi_write_bmp_to_func(appendBytes, &out, 16, 16, 4, rgba.data());
    if (f == "tgarle") stbi_write_tga_to_func(appendBytes, &out, 16, 16, 4, rgba.data());  // run-length
    if (f == "tga") {
        stbi_write_tga_with_rle = 0;
        stbi_write_tga_to_func(appendBytes, &out, 16, 16, 4, rgba.data());
        stbi_write_tga_with_rle = 1;
    }
    return out;
}

TEST_F(SceneLimits, TruncatedImagesAreErrorsNotSilentlyBlackPixels) {
    for (const char* format : {"png", "jpg", "bmp", "tga", "tgarle"}) {
        const Bytes whole = encoded(format);
        ASSERT_GT(whole.size(), 100u) << format;
        const Image image = readImage(write(std::string("whole.") + format, whole));
        EXPECT_EQ(image.width, 16);
        EXPECT_EQ(image.height, 16);
        // Cut past the header (the first 60 bytes), where stb used to decode zeros for BMP, TGA
        // and JPEG data.
        // (A PNG cut inside its closing IEND chunk still holds every pixel, so the last cut there
        // is before the IEND chunk's 12 bytes.)
        for (std::size_t cut : {whole.size() / 2, whole.size() * 3 / 4, whole.size() - 13}) {
            const std::string path = write(std::string("cut.") + format, Bytes(whole.begin(), whole.begin() + long(cut)));
            EXPECT_TRUE(throwsError([&] { readImage(path); }, path, {"truncated"})) << format << " cut at " << cut;
        }
    }
}

// Whole images that the truncation checks must let through, as stb_image decodes them: data
// after a JPEG's end (a motion photo's video, here bytes that look like a start of scan), a TGA
// whose colour-map fields are set with no colour map, a run-length TGA whose last packet claims
// more pixels than the image has left, a BMP without its last row's padding, a top-down BMP.
TEST_F(SceneLimits, WholeImagesWithTheirQuirksAreNotTakenForTruncated) {
    const auto same = [&](const std::string& name, const Bytes& bytes, const Image& expected) -> testing::AssertionResult {
        try {
            const Image image = readImage(write(name, bytes));
            if (image.width == expected.width && image.height == expected.height && image.rgba == expected.rgba)
                return testing::AssertionSuccess();
            return testing::AssertionFailure() << name << " decodes to other pixels";
        } catch (const std::exception& e) {
            return testing::AssertionFailure() << e.what();
        }
    };
    const Bytes jpg = encoded("jpg");
    const Image jpg_image = readImage(write("plain.jpg", jpg));
    Bytes trailer = jpg;
    trailer.insert(trailer.end(), {0xff, 0xda, 0x00, 0x08, 0x01, 0x01, 0x00, 0x00, 0x3f, 0x00, 0x12, 0x34});
    EXPECT_TRUE(same("trailer.jpg", trailer, jpg_image));
    // A thumbnail inside an APP1 segment, start and end markers included: the walk skips the
    // segment by its length, so the thumbnail's end marker neither ends a cut file's walk
    // early nor makes the whole file look cut.
    Bytes thumbnail = jpg;
    thumbnail.insert(thumbnail.begin() + 2, {0xff, 0xe1, 0x00, 0x06, 0xff, 0xd8, 0xff, 0xd9});
    EXPECT_TRUE(same("thumbnail.jpg", thumbnail, jpg_image));
    const std::string cut = write("thumbnail_cut.jpg", Bytes(thumbnail.begin(), thumbnail.end() - 20));
    EXPECT_TRUE(throwsError([&] { readImage(cut); }, cut, {"truncated JPEG image", "no end-of-image marker"}));
    // A scan whose first component decodes with AC table 3, which no DHT defines (a fuzzer's
    // find: stb_image reads such a table from memory it never initialised, and may assert).
    Bytes undefined = jpg;
    std::size_t sos = 2;
    while (sos + 7 < undefined.size() && !(undefined[sos] == 0xff && undefined[sos + 1] == 0xda)) ++sos;
    ASSERT_LT(sos + 7, undefined.size()) << "no start of scan in stb_image_write's JPEG";
    undefined[sos + 6] = std::uint8_t((undefined[sos + 6] & 0xf0) | 3);  // FF DA, length, Ns, Cs1, then Td1/Ta1
    const std::string table = write("undefined_table.jpg", undefined);
    EXPECT_TRUE(throwsError([&] { readImage(table); }, table,
                            {"corrupt or truncated JPEG image", "scan 1 decodes with Huffman table AC 3",
                             "no DHT segment before it defines"}));

    const Bytes tga = encoded("tga");
    const Image tga_image = readImage(write("plain.tga", tga));
    Bytes no_map = tga;
    no_map[6] = 1;  // colour-map length 256 (bytes 5-6, little-endian), with colour-map type 0
    no_map[7] = 24;
    EXPECT_TRUE(same("no_map.tga", no_map, tga_image));

    // 2 x 2 pixels of one colour, run-length (type 10): one literal packet claiming 8 pixels,
    // holding the 4 the image needs.
    Bytes rle(18, 0);
    rle[2] = 10, rle[12] = 2, rle[14] = 2, rle[16] = 24;
    rle.push_back(0x07);
    for (int i = 0; i < 4; ++i) rle.insert(rle.end(), {30, 20, 10});  // B, G, R
    Image one_colour{2, 2, {}};
    for (int i = 0; i < 4; ++i) one_colour.rgba.insert(one_colour.rgba.end(), {10, 20, 30, 255});
    EXPECT_TRUE(same("rle.tga", rle, one_colour));

    // 3 x 3 pixels of 3 bytes: rows of 9 bytes padded to 12, after 54 bytes of headers.
    Bytes rgb(27);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t(i * 9);
    Bytes bmp;
    stbi_write_bmp_to_func(appendBytes, &bmp, 3, 3, 3, rgb.data());
    ASSERT_EQ(bmp.size(), 54u + 3u * 12u);
    const Image bmp_image = readImage(write("plain.bmp", bmp));
    EXPECT_TRUE(same("unpadded.bmp", Bytes(bmp.begin(), bmp.end() - 3), bmp_image));
    // Top-down: the height negative (bytes 22-25, little-endian) and the rows in the other order.
    Bytes top_down(bmp.begin(), bmp.begin() + 54);
    const std::int32_t height = -3;
    std::memcpy(&top_down[22], &height, 4);
    for (int row = 2; row >= 0; --row)
        top_down.insert(top_down.end(), bmp.begin() + 54 + row * 12, bmp.begin() + 54 + (row + 1) * 12);
    EXPECT_TRUE(same("top_down.bmp", top_down, bmp_image));
}

TEST_F(SceneLimits, ImagesThatAreNoneOfTheFormatsSayWhatTheyAre) {
    const std::string text = write("face.png", "{\"not\": \"an image\"}");
    EXPECT_TRUE(throwsError([&] { readImage(text); }, text, {"not a PNG, JPEG, BMP or TGA image"}));
    const std::string empty = write("empty.png", "");
    EXPECT_TRUE(throwsError([&] { readImage(empty); }, empty, {"is empty"}));
    const std::string gif = write("face.gif", "GIF89a\x10\0\x10\0\0\0\0;");
    EXPECT_TRUE(throwsError([&] { readImage(gif); }, gif, {"is a GIF image"}));
    const std::string hdr = write("face.hdr", hdrHeader(1, 1) + "abcd");
    EXPECT_TRUE(throwsError([&] { readImage(hdr); }, hdr, {"is a Radiance HDR image"}));
    Bytes png = encoded("png");
    png.resize(40);  // signature and IHDR, then garbage
    png[33] ^= 0xff;
    const std::string bad = write("bad.png", png);
    EXPECT_TRUE(throwsError([&] { readImage(bad); }, bad, {"PNG"}));
}

TEST_F(SceneLimits, PngChunksClaimingMoreThanTheFileHoldsAreRefusedBeforeDecoding) {
    const Bytes png = encoded("png");
    // PNG §5.3: each chunk is a 4-byte big-endian length, its type, the data and a CRC.
    const auto idat = std::search(png.begin(), png.end(), std::begin("IDAT"), std::end("IDAT") - 1);
    ASSERT_NE(idat, png.end());
    const auto chunk = std::size_t(idat - png.begin()) - 4;
    Bytes claims = png;
    for (std::size_t i = 0; i < 4; ++i) claims[chunk + i] = i == 0 ? 0x3f : 0xff;  // 2^30 - 1
    const std::string path = write("claims.png", claims);
    EXPECT_TRUE(throwsError([&] { readImage(path); }, path,
                            {("truncated PNG image: its IDAT chunk at byte " + std::to_string(chunk) +
                              " claims 1073741823 bytes of data, but only " + std::to_string(png.size() - chunk - 8) +
                              " follow")
                                 .c_str()}));
    // A chunk type that is not four letters is not quoted.
    Bytes odd = claims;
    odd[chunk + 4] = 0x01;
    const std::string odd_path = write("odd.png", odd);
    EXPECT_TRUE(throwsError([&] { readImage(odd_path); }, odd_path, {"truncated PNG image: a chunk at byte"}));
    // The file as written decodes.
    const std::string whole = write("whole.png", png);
    EXPECT_EQ(readImage(whole).width, 16);
}

TEST_F(SceneLimits, PngHeaderSizeIsTheSizeTheEncoderWasGiven) {
    // stb_image_write's PNG of the 16x16 test image, and one of 5x3 pixels: the IHDR reader gives
    // the sizes the encoder was given, and nothing where the bytes are not a PNG with its IHDR.
    const Bytes square = encoded("png");
    const std::optional<PngSize> s = pngHeaderSize(square);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->width, 16u);
    EXPECT_EQ(s->height, 16u);
    const std::vector<std::uint8_t> rgb(5 * 3 * 3, 128);
    Bytes wide;
    stbi_write_png_to_func(appendBytes, &wide, 5, 3, 3, rgb.data(), 5 * 3);
    const std::optional<PngSize> w = pngHeaderSize(wide);
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(w->width, 5u);
    EXPECT_EQ(w->height, 3u);
    EXPECT_FALSE(pngHeaderSize(Bytes(square.begin(), square.begin() + 23)).has_value());  // IHDR cut short
    Bytes renamed = square;
    renamed[12] = 'X';  // the first chunk is not IHDR
    EXPECT_FALSE(pngHeaderSize(renamed).has_value());
    Bytes unsigned_png = square;
    unsigned_png[1] = 'Q';  // not the PNG signature
    EXPECT_FALSE(pngHeaderSize(unsigned_png).has_value());
    EXPECT_FALSE(pngHeaderSize(encoded("jpg")).has_value());
}

TEST_F(SceneLimits, ImageHeadersClaimingHugeSizesAreRefusedBeforeDecoding) {
    Bytes png = encoded("png");
    // IHDR: width at bytes 16-19, height at 20-23, big-endian.
    for (int i = 0; i < 4; ++i) png[std::size_t(16 + i)] = std::uint8_t((100000u >> (24 - 8 * i)) & 0xff);
    const std::string path = write("huge.png", png);
    EXPECT_TRUE(throwsError([&] { readImage(path); }, path, {"100000x16", "pixels a side"}));
    for (int i = 0; i < 4; ++i) {
        png[std::size_t(16 + i)] = std::uint8_t((9000u >> (24 - 8 * i)) & 0xff);
        png[std::size_t(20 + i)] = std::uint8_t((8000u >> (24 - 8 * i)) & 0xff);
    }
    // 72 Mpixel, each side within its bound.
    const std::string many = write("many.png", png);
    EXPECT_TRUE(throwsError([&] { readImage(many); }, many, {"9000x8000", "64 Mpixel"}));

    // A JPEG whose frame header claims 8192 x 8192 (within the bounds) over a few hundred bytes:
    // each of its 2^20 blocks needs at least a bit, so it needs 128 KiB at least.
    Bytes jpg = encoded("jpg");
    std::size_t frame = 0;
    while (frame + 9 < jpg.size() && !(jpg[frame] == 0xff && jpg[frame + 1] == 0xc0)) ++frame;
    ASSERT_LT(frame + 9, jpg.size()) << "no baseline frame header";
    for (std::size_t at : {frame + 5, frame + 7}) jpg[at] = 0x20, jpg[at + 1] = 0x00;  // 8192, big-endian
    const std::string big_jpeg = write("big.jpg", jpg);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(throwsError([&] { readImage(big_jpeg); }, big_jpeg,
                            {"truncated JPEG", "8192x8192", std::to_string(8192 * 8192 / 512).c_str()}));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

// ---- Reading files -----------------------------------------------------------------------------

TEST_F(SceneLimits, DevicesPipesAndDirectoriesAreRefusedWithoutReading) {
    EXPECT_TRUE(throwsError([] { readFileBytes("/dev/zero"); }, "/dev/zero", {"is a device"}));
    EXPECT_TRUE(throwsError([] { loadScene("/dev/zero"); }, "/dev/zero", {"is a device"}));
    const std::string fifo = (dir_ / "pipe.json").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Opening a FIFO without a writer would block: the test finishing at all is the check.
    EXPECT_TRUE(throwsError([&] { loadScene(fifo); }, fifo, {"pipe"}));
    EXPECT_TRUE(throwsError([&] { loadScene(dir_.string()); }, dir_.string(), {"directory"}));
}

TEST_F(SceneLimits, FilesLargerThanTheirLimitAreRefused) {
    const std::string exact = write("exact.bin", std::string(100, 'x'));
    EXPECT_EQ(readFileBytes(exact, 100).size(), 100u);
    const std::string over = write("over.bin", std::string(101, 'x'));
    EXPECT_TRUE(throwsError([&] { readFileBytes(over, 100); }, over, {"larger than the 100 bytes limit"}));
    // A sparse scene one byte over 8 MiB: refused by its size, nothing read.
    const std::string big = (dir_ / "big.json").string();
    std::ofstream(big).put(' ');
    fs::resize_file(big, kMaxSceneFileBytes + 1);
    EXPECT_TRUE(throwsError([&] { loadScene(big); }, big, {"8 MiB"}));
    // Files whose size the system does not know (procfs says 0) are read to their end.
    EXPECT_FALSE(readFileText("/proc/self/status").empty());
}

// ---- Scene JSON ------------------------------------------------------------------------------

TEST_F(SceneLimits, DeepNestingIsRefusedBeforeParsingWithItsPosition) {
    // 100,000 "[" in 200 KB: quadratic in the depth before; now one pass.
    const std::string prefix = "{\n  \"objects\": ";
    const std::string text = prefix + std::string(100000, '[') + std::string(100000, ']') + "\n}\n";
    const std::string path = write("deep.json", text);
    // The first "{" is level 1, so the 256th "[" is the one too deep; columns count from 1.
    const std::size_t column = prefix.size() - prefix.find('\n') - 1 + 256;
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(throwsError([&] { loadScene(path); }, path,
                            {"nested deeper than 256", ("line 2, column " + std::to_string(column)).c_str()}));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    // Exactly 256 levels parse (and fail later, as a scene, for what they are).
    const std::string ok = R"({"objects": [], "camera": )" + std::string(255, '[') + std::string(255, ']') + "}";
    EXPECT_TRUE(sceneFails(ok, "camera", {"expected an object"}));
    // Brackets inside strings are text.
    EXPECT_TRUE(sceneFails(R"({"objects": [], "x": ")" + std::string(1000, '[') + "\"}", "x", {"unknown key"}));
}

TEST_F(SceneLimits, ALongArrayOfObjectsParsesInLinearTime) {
    // nlohmann's callback parser rescans the enclosing array at each object's end: 100,000 "{}"
    // (300 KB) took a minute. The strict parser is linear; the scene is then refused for its size.
    std::string text = R"({"objects": [)";
    for (int i = 0; i < 100000; ++i) text += i ? ",{}" : "{}";
    text += "]}";
    const std::string path = write("many.json", text);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(throwsError([&] { loadScene(path); }, path, {"100000 objects", "4096"}, "objects"));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    // Duplicate keys are still found, at their key path.
    EXPECT_TRUE(sceneFails(R"({"objects": [], "camera": {"fov_y": 40, "fov_y": 50}})", "camera.fov_y", {"duplicate key"}));
}

TEST(SceneLimitsJson, ParseErrorsLeakNoLibraryInternals) {
    for (const std::string text : {"", "{", "{\"objects\": [1,]}", "\xff\xfe", "{\"objects\": [], \"a\": \"\xc3\"}"}) {
        try {
            parseScene(text, "bad.json", ".");
            ADD_FAILURE() << "parsed: " << text;
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), "bad.json");
            EXPECT_NE(e.reason().find("invalid JSON at line"), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
        }
    }
}

TEST(SceneLimitsJson, OverrideTextThatLooksLikeJsonMustBeJson) {
    const std::string scene = R"({"objects": []})";
    EXPECT_TRUE(sceneFails(scene, "camera.position", {"\"[0,1\" is not valid JSON"}, {"camera.position=[0,1"}, "--set"));
    EXPECT_TRUE(sceneFails(scene, "camera.fov_y", {"not valid JSON"}, {"camera.fov_y=4O"}, "--set"));
    EXPECT_TRUE(sceneFails(scene, "render.stencil", {"lower case"}, {"render.stencil=True"}, "--set"));
    EXPECT_TRUE(sceneFails(scene, "render.stencil", {"lower case"}, {"render.stencil=fals"}, "--set"));
    EXPECT_TRUE(sceneFails(scene, "camera.position", {"nested deeper than 256"},
                           {"camera.position=" + std::string(1000, '[')}, "--set"));
    // Plain words still become strings.
    EXPECT_EQ(parseScene(scene, "limits.json", ".", {"render.clip_mode=oblique"}).render.clip_mode, ClipMode::Oblique);
    EXPECT_EQ(parseScene(scene, "limits.json", ".", {"render.debug_view=none"}).render.debug_view, DebugView::None);
}

// ---- Numbers where float precision ends ---------------------------------------------------------

TEST(SceneLimitsNumbers, LightsBrighterThanTheToneMapAreRefused) {
    const auto light = [](const std::string& intensity) {
        return R"({"objects": [], "lights": [{"type": "point", "position": [0, 1, 0], "intensity": )" + intensity + "}]}";
    };
    EXPECT_TRUE(sceneFails(light("3e38"), "lights[0].intensity", {"at most 1000000"}));
    EXPECT_TRUE(sceneFails(light("1.5e6"), "lights[0].intensity", {"at most"}));
    EXPECT_FLOAT_EQ(parseScene(light("1e6"), "l.json", ".").lights[0].intensity, 1e6f);
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "e", "shape": "box", "material": {"emissive": [1e38, 0, 0]}})"),
                           "objects[0].material.emissive", {"at most 10000"}));
    EXPECT_NO_THROW(parseScene(withObject(R"({"name": "e", "shape": "box", "material": {"emissive": [1e4, 0, 0]}})"),
                               "l.json", "."));
    EXPECT_TRUE(sceneFails(R"({"objects": [], "environment": {"color": [0, 2e4, 0]}})", "environment.color",
                           {"at most 10000"}));
    std::string nine;
    for (int i = 0; i < 9; ++i) nine += std::string(i ? "," : "") + R"({"type": "directional", "direction": [0, -1, 0]})";
    EXPECT_TRUE(sceneFails(R"({"objects": [], "lights": [)" + nine + "]}", "lights", {"at most 8"}));
}

TEST(SceneLimitsNumbers, DepthRangesBeyondTheDepthBufferAreRefused) {
    const auto camera = [](const std::string& near_far) {
        return R"({"objects": [], "camera": {"position": [0, 1, 4], "target": [0, 0, 0], )" + near_far + "}}";
    };
    EXPECT_TRUE(sceneFails(camera(R"("near": 1e-30)"), "camera.near", {"at least 1e-06"}));
    EXPECT_TRUE(sceneFails(camera(R"("near": 1e-5, "far": 1000)"), "camera.far", {"10000000 times near"}));
    EXPECT_TRUE(sceneFails(camera(R"("near": 10, "far": 2e7)"), "camera.far", {"at most 10000000"}));
    // The bounds themselves load (0.5 and 5e6 are exact in float, so the ratio is exactly 1e7).
    const Scene ok = parseScene(camera(R"("near": 0.5, "far": 5e6)"), "c.json", ".");
    EXPECT_FLOAT_EQ(ok.camera.far / ok.camera.near, 1e7f);
    EXPECT_NO_THROW(parseScene(camera(R"("near": 1e-6, "far": 1)"), "c.json", "."));
    const std::string probe = withObject(R"({"name": "p", "shape": "sphere", "probe": {"near": 1e-30}})");
    EXPECT_TRUE(sceneFails(probe, "objects[0].probe.near", {"at least"}));
    const std::string probe_far = withObject(R"({"name": "p", "shape": "sphere", "probe": {"near": 1e-6, "far": 100}})");
    EXPECT_TRUE(sceneFails(probe_far, "objects[0].probe.far", {"times near"}));
}

TEST(SceneLimitsNumbers, CoordinatesAndSizesBeyondFloatPrecisionAreRefused) {
    EXPECT_TRUE(sceneFails(R"({"objects": [], "camera": {"position": [1e38, 0, 0]}})", "camera.position",
                           {"element 0", "1000000"}));
    EXPECT_TRUE(sceneFails(R"({"objects": [], "lights": [{"type": "directional", "direction": [0, -1e38, 0]}]})",
                           "lights[0].direction", {"element 1"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "b", "shape": "box", "transform": {"translate": [0, 0, 2e6]}})"),
                           "objects[0].transform.translate", {"element 2"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "b", "shape": "box", "transform": {"scale": 1e-30}})"),
                           "objects[0].transform.scale", {"from 1e-06 to 1000000"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "b", "shape": "box", "transform": {"scale": [1, -1e7, 1]}})"),
                           "objects[0].transform.scale", {"element 1"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "b", "shape": "box", "size": [1, 1e7, 1]})"), "objects[0].size",
                           {"element 1"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "s", "shape": "sphere", "radius": 1e-30})"), "objects[0].radius",
                           {"from 1e-06"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "s", "shape": "sphere", "radius": 2e6})"), "objects[0].radius",
                           {"to 1000000"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "s", "shape": "sphere", "animate": {"orbit": {"deg_per_s": 1e38}}})"),
                           "objects[0].animate.orbit.deg_per_s", {"1000000"}));
    // The boundaries themselves load, and a negative scale (a mirror image) stays allowed.
    EXPECT_NO_THROW(parseScene(withObject(R"({"name": "b", "shape": "box", "size": [1e-6, 1e6, 1],
                                            "transform": {"translate": [-1e6, 1e6, 0], "scale": [-1e6, 1e-6, 1]}})"),
                               "b.json", "."));
}

TEST(SceneLimitsNumbers, ADegenerateMirrorQuadIsASizeErrorNotANonPlanarOne) {
    const std::string text =
        withObject(R"({"name": "m", "shape": "quad", "size": [1e-30, 1e-30], "mirror": {}})");
    EXPECT_TRUE(sceneFails(text, "objects[0].size", {"from 1e-06"}));
}

TEST(SceneLimitsNumbers, PlaneFitSaysWhetherGeometryHasNoAreaOrIsNotFlat) {
    Scene scene;
    Mesh line;  // three collinear points: a triangle of zero area
    for (float x : {0.0f, 1.0f, 2.0f}) line.vertices.push_back({{x, 0, 0}, {0, 0, 1}, {0, 0}});
    line.indices = {0, 1, 2};
    scene.meshes.push_back(line);
    scene.meshes.push_back(makeBox({1, 1, 1}));
    Object object;
    object.parts.push_back({});
    object.parts[0].mesh = 0;
    PlaneFitFailure why = PlaneFitFailure::NotPlanar;
    EXPECT_FALSE(fitPlane(scene, object, &why));
    EXPECT_EQ(why, PlaneFitFailure::NoArea);
    object.parts[0].mesh = 1;
    why = PlaneFitFailure::NoArea;
    EXPECT_FALSE(fitPlane(scene, object, &why));
    EXPECT_EQ(why, PlaneFitFailure::NotPlanar);
}

TEST(SceneLimitsNumbers, TooManyObjectsAreRefusedBeforeAnyIsBuilt) {
    std::string objects;
    for (int i = 0; i <= 4096; ++i)
        objects += std::string(i ? "," : "") + R"({"name": "o)" + std::to_string(i) + R"(", "shape": "sphere"})";
    EXPECT_TRUE(sceneFails(R"({"objects": [)" + objects + "]}", "objects", {"4097 objects", "4096"}));
}

TEST(SceneLimitsNumbers, EmptyFileNamesNameTheirKey) {
    EXPECT_TRUE(sceneFails(R"({"objects": [], "environment": {"equirect": ""}})", "environment.equirect",
                           {"must not be empty"}));
    EXPECT_TRUE(sceneFails(R"({"objects": [], "environment": {"cubemap": ["", "", "", "", "", ""]}})",
                           "environment.cubemap[0]", {"must not be empty"}));
    EXPECT_TRUE(sceneFails(withObject(R"({"name": "m", "shape": "mesh", "model": ""})"), "objects[0].model",
                           {"must not be empty"}));
}

// ---- The fuzzers' regression inputs ---------------------------------------------------------------

// Every regress-* input checked in for the HDR, image and scene fuzz targets is one
// speculum::Error, quickly (scripts/fuzz.sh replays them too, under the sanitizers).
std::vector<fs::path> regressionInputs(const std::string& target) {
    std::vector<fs::path> inputs;
    for (const auto& entry : fs::directory_iterator(fs::path(kAssets) / ".." / "tests" / "fuzz" / "corpus" / target))
        if (entry.path().filename().string().rfind("regress-", 0) == 0) inputs.push_back(entry.path());
    return inputs;
}

template <typename F>
void expectRefusedQuickly(const fs::path& input, F&& load) {
    const auto start = std::chrono::steady_clock::now();
    try {
        load();
        ADD_FAILURE() << input << " loaded without error";
    } catch (const Error& e) {
        EXPECT_FALSE(e.reason().empty()) << input;
    } catch (const std::exception& e) {
        ADD_FAILURE() << input << " threw a non-speculum exception: " << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5)) << input;
}

TEST(FuzzRegressions, HdrInputsAreRefused) {
    const auto inputs = regressionInputs("hdr");
    EXPECT_GE(inputs.size(), 5u);
    for (const fs::path& input : inputs) expectRefusedQuickly(input, [&] { readHdrImage(input.string()); });
}

TEST(FuzzRegressions, ImageInputsAreRefused) {
    const auto inputs = regressionInputs("image");
    EXPECT_GE(inputs.size(), 5u);
    for (const fs::path& input : inputs) expectRefusedQuickly(input, [&] { readImage(input.string()); });
}

TEST(FuzzRegressions, SceneInputsAreRefused) {
    // As the scene target reads its input: the JSON, then NUL-separated `--set` strings.
    const auto inputs = regressionInputs("scene");
    EXPECT_GE(inputs.size(), 5u);
    for (const fs::path& input : inputs) {
        const Bytes bytes = readAll(input.string());
        std::vector<std::string> parts(1);
        for (std::uint8_t b : bytes) {
            if (b == 0)
                parts.emplace_back();
            else
                parts.back().push_back(char(b));
        }
        const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
        expectRefusedQuickly(input, [&] { parseScene(parts[0], "fuzz.json", testing::TempDir(), overrides); });
    }
}

}  // namespace
}  // namespace speculum
