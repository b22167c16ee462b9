// Linear OpenEXR output (and input, for tests and tools) through tinyexr, in memory, so that the
// file itself is written by writeOutputFile: atomically, and never over a device it would destroy.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include <tinyexr.h>

#include "image/output_file.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"

namespace speculum {

namespace {

std::string lowerExtension(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// tinyexr reports errors as strings it allocates: take the text, free the string.
std::string takeMessage(const char* err) {
    std::string message = err ? err : "unknown tinyexr error";
    if (err) FreeEXRErrorMessage(err);
    return message;
}

}  // namespace

void checkExrOutput(const std::string& path) {
    if (path.empty()) throw Error(path, "", "the output file name is empty");
    if (lowerExtension(path) != ".exr") throw Error(path, "", "an OpenEXR output needs the extension .exr");
    resolveOutputPath(path);
}

void writeExr(const HdrImage& image, const std::string& path, bool half) {
    const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
    if (image.width <= 0 || image.height <= 0 || image.rgb.size() != pixels * 3)
        throw Error(path, "", "no image to write");

    // OpenEXR stores channels planar and, by convention, in alphabetical order: B, G, R.
    std::vector<float> planes[3];
    for (auto& p : planes) p.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i)
        for (int c = 0; c < 3; ++c) planes[2 - c][i] = image.rgb[i * 3 + std::size_t(c)];
    unsigned char* channel_ptrs[3] = {reinterpret_cast<unsigned char*>(planes[0].data()),
                                      reinterpret_cast<unsigned char*>(planes[1].data()),
                                      reinterpret_cast<unsigned char*>(planes[2].data())};

    EXRImage exr_image;
    InitEXRImage(&exr_image);
    exr_image.num_channels = 3;
    exr_image.images = channel_ptrs;
    exr_image.width = image.width;
    exr_image.height = image.height;

    EXRHeader header;
    InitEXRHeader(&header);
    EXRChannelInfo channels[3] = {};
    const char* names[3] = {"B", "G", "R"};
    int pixel_types[3], requested_types[3];
    for (int c = 0; c < 3; ++c) {
        std::snprintf(channels[c].name, sizeof channels[c].name, "%s", names[c]);
        pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;  // what we hand over
        requested_types[c] = half ? TINYEXR_PIXELTYPE_HALF : TINYEXR_PIXELTYPE_FLOAT;  // what is stored
    }
    header.num_channels = 3;
    header.channels = channels;
    header.pixel_types = pixel_types;
    header.requested_pixel_types = requested_types;
    header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;

    unsigned char* memory = nullptr;
    const char* err = nullptr;
    const std::size_t size = SaveEXRImageToMemory(&exr_image, &header, &memory, &err);
    if (size == 0 || !memory) throw Error(path, "", "could not encode OpenEXR: " + takeMessage(err));
    std::unique_ptr<unsigned char, decltype(&std::free)> owned(memory, &std::free);
    writeOutputFile(path, std::span<const std::uint8_t>(memory, size));
}

HdrImage readExr(const std::string& path) {
    float* rgba = nullptr;
    int width = 0, height = 0;
    const char* err = nullptr;
    if (LoadEXR(&rgba, &width, &height, path.c_str(), &err) != TINYEXR_SUCCESS)
        throw Error(path, "", "could not read OpenEXR: " + takeMessage(err));
    std::unique_ptr<float, decltype(&std::free)> owned(rgba, &std::free);
    HdrImage image;
    image.width = width;
    image.height = height;
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    image.rgb.resize(pixels * 3);
    for (std::size_t i = 0; i < pixels; ++i)
        for (int c = 0; c < 3; ++c) image.rgb[i * 3 + std::size_t(c)] = rgba[i * 4 + std::size_t(c)];
    return image;
}

}  // namespace speculum
