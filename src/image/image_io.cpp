// PNG output (atomic) and image input, through stb.
#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "scene/files.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"

namespace speculum {

void writePng(const Image& image, const std::string& path) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != std::size_t(image.width) * image.height * 4)
        throw Error(path, "", "refusing to write an empty or inconsistent image");
    const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
    if (!stbi_write_png(tmp.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
        std::remove(tmp.c_str());
        const auto dir = std::filesystem::path(path).parent_path();
        std::error_code ec;
        if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
            throw Error(path, "", "cannot write: directory " + dir.string() + " does not exist");
        throw Error(path, "", "cannot write PNG (" + std::string(std::strerror(errno)) + ")");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        throw Error(path, "", "cannot move the finished PNG into place: " + why);
    }
}

Image readImage(const std::string& path) {
    const auto bytes = readFileBytes(path);
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels, 4);
    if (!pixels) throw Error(path, "", std::string("cannot decode image: ") + stbi_failure_reason());
    Image image{w, h, std::vector<std::uint8_t>(pixels, pixels + std::size_t(w) * h * 4)};
    stbi_image_free(pixels);
    return image;
}

}  // namespace speculum
