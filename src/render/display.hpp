// The display transform of src/shaders/common.glsl on the CPU (clear colours, read-back).
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "math/srgb.hpp"

namespace speculum {

// Narkowicz's ACES fit: the tone curve, radiance to linear display values.
inline glm::vec3 acesFit(glm::vec3 x) {
    x = glm::max(x, glm::vec3(0.0f));
    return glm::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

// The tone curve, then sRGB encoding.
inline glm::vec3 toDisplay(glm::vec3 x) { return srgbEncode(acesFit(x)); }

// toDisplay as 8-bit values, rounded to nearest as GL stores a float in a normalised byte.
inline glm::u8vec3 toDisplayBytes(glm::vec3 radiance) {
    const glm::vec3 d = glm::clamp(toDisplay(radiance), 0.0f, 1.0f) * 255.0f;
    return {std::uint8_t(std::lround(d.r)), std::uint8_t(std::lround(d.g)), std::uint8_t(std::lround(d.b))};
}

// The exact inverse: the radiance that displays as `display`.
inline glm::vec3 fromDisplay(glm::vec3 display) {
    const glm::vec3 y = srgbDecode(glm::clamp(display, 0.0f, 1.0f));
    const glm::vec3 a = 2.43f * y - 2.51f, b = 0.59f * y - 0.03f, c = 0.14f * y;
    return (-b - glm::sqrt(glm::max(b * b - 4.0f * a * c, glm::vec3(0.0f)))) / (2.0f * a);
}

}  // namespace speculum
