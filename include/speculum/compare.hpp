// Scoring an image against a reference: PSNR, SSIM and CIEDE2000 colour differences, over the
// whole image or a mask, and the pictures `speculum compare` writes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "speculum/image.hpp"

namespace speculum {

// A just noticeable difference in CIEDE2000 (Sharma 2003).
inline constexpr double kJustNoticeableDeltaE = 2.3;

struct ImageMetrics {
    long long pixels = 0;       // pixels scored (the mask's, or all)
    double psnr = 0.0;          // dB over RGB in [0, 255]; +infinity for identical images
    double ssim = 0.0;          // mean SSIM (Wang et al. 2004) of luma, 8x8... see metrics.cpp
    double delta_e_mean = 0.0;  // CIEDE2000 of the sRGB values read as CIELAB (D65)
    double delta_e_p99 = 0.0;
    double over_jnd = 0.0;      // fraction of pixels with ΔE above kJustNoticeableDeltaE
};

// sRGB (display values 0 to 1) to CIELAB under D65.
glm::dvec3 srgbToLab(glm::dvec3 srgb);

// CIEDE2000 colour difference of two CIELAB colours (Sharma, Wu and Dalal 2005).
double ciede2000(glm::dvec3 lab1, glm::dvec3 lab2);

// Per-pixel CIEDE2000 between two images of one size.
std::vector<float> deltaEMap(const Image& reference, const Image& test);

// Scores `test` against `reference` (same size), over the pixels where mask is non-zero, or all
// of them when `mask` is empty. Throws speculum::Error when the sizes differ.
ImageMetrics compareImages(const Image& reference, const Image& test, const std::vector<std::uint8_t>& mask = {});

}  // namespace speculum
