// The sRGB transfer function (IEC 61966-2-1), per channel: the one the GL applies to sRGB
// textures and framebuffers, and src/shaders/common.glsl's srgbEncode and srgbDecode.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace speculum {

inline float srgbDecode(float c) { return c < 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
inline float srgbEncode(float c) { return c < 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }
inline glm::vec3 srgbDecode(glm::vec3 c) { return {srgbDecode(c.r), srgbDecode(c.g), srgbDecode(c.b)}; }
inline glm::vec3 srgbEncode(glm::vec3 c) { return {srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b)}; }

}  // namespace speculum
