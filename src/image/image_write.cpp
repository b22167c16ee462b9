// Image output: PNG or JPEG by the file name's extension, encoded in memory by stb_image_write
// and then written in one piece (image/output_file.hpp), so that a failure writes nothing.
#include <stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "image/output_file.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"

namespace speculum {

namespace {

constexpr int kJpegQuality = 95;

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

void appendBytes(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* begin = static_cast<const std::uint8_t*>(data);
    bytes->insert(bytes->end(), begin, begin + size);
}

void checkImage(const Image& image, const std::string& path) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != std::size_t(image.width) * image.height * 4)
        throw Error(path, "", "refusing to write an empty or inconsistent image");
}

std::vector<std::uint8_t> encode(const Image& image, ImageFormat format, const std::string& path) {
    checkImage(image, path);
    std::vector<std::uint8_t> bytes;
    const int ok = format == ImageFormat::Png
                       ? stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 4,
                                                image.rgba.data(), image.width * 4)
                       // JPEG has no alpha: stb writes the colour channels only.
                       : stbi_write_jpg_to_func(appendBytes, &bytes, image.width, image.height, 4,
                                                image.rgba.data(), kJpegQuality);
    if (!ok || bytes.empty()) throw Error(path, "", "the image could not be encoded");
    return bytes;
}

}  // namespace

ImageFormat imageFormatFor(const std::string& path) {
    if (path.empty()) throw Error("", "", "the output file name is empty");
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    // Devices, FIFOs and /dev/stdout have no extension: what goes there is a PNG.
    if (ext.empty() && resolveOutputPath(path).kind == OutputPath::Kind::Stream) return ImageFormat::Png;
    throw Error(path, "", (ext.empty() ? std::string("the file name has no extension")
                                       : "unsupported image format '" + ext + "'") +
                              ": use .png or .jpg (.jpeg)");
}

void checkImageOutput(const std::string& path) {
    imageFormatFor(path);
    resolveOutputPath(path);
}

void writeImage(const Image& image, const std::string& path) {
    writeOutputFile(path, encode(image, imageFormatFor(path), path));
}

void writePng(const Image& image, const std::string& path) {
    writeOutputFile(path, encode(image, ImageFormat::Png, path));
}

}  // namespace speculum
