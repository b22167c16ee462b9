// Scoring an image against a reference: PSNR, SSIM and CIEDE2000 colour differences, over the
// whole image or a mask, and the pictures and report `speculum compare` writes.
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
    long long pixels = 0;       // pixels scored (the mask's, or all); 0: every figure below is NaN
    double psnr = 0.0;          // dB over R, G and B in [0, 255]; +infinity for identical images
    // Mean of the SSIM map (Wang, Bovik, Sheikh and Simoncelli 2004) of luma
    // Y' = 0.299 R' + 0.587 G' + 0.114 B' in [0, 255]: 11×11 Gaussian window, σ = 1.5, K1 = 0.01,
    // K2 = 0.03, L = 255; at the borders the window keeps its in-image weights, renormalised, so
    // that every pixel has a value. Over a mask: the map's mean over the masked pixels (their
    // windows still see the unmasked neighbours).
    double ssim = 0.0;
    double delta_e_mean = 0.0;  // CIEDE2000 of the sRGB values read as CIELAB (D65)
    double delta_e_p99 = 0.0;   // 99th percentile, linear between the order statistics
    double over_jnd = 0.0;      // fraction of pixels with ΔE above kJustNoticeableDeltaE
};

// sRGB (display values 0 to 1) to CIELAB under D65.
glm::dvec3 srgbToLab(glm::dvec3 srgb);

// CIEDE2000 colour difference of two CIELAB colours (Sharma, Wu and Dalal 2005).
double ciede2000(glm::dvec3 lab1, glm::dvec3 lab2);

// Per-pixel CIEDE2000 between two images of one size (alpha ignored), row 0 at the top.
// Throws speculum::Error when the sizes differ.
std::vector<float> deltaEMap(const Image& reference, const Image& test);

// Scores `test` against `reference` (same size), over the pixels where mask is non-zero, or all
// of them when `mask` is empty. Throws speculum::Error when the sizes differ (mask included).
ImageMetrics compareImages(const Image& reference, const Image& test, const std::vector<std::uint8_t>& mask = {});

// The same with a ΔE map already computed by deltaEMap (saves computing it twice).
ImageMetrics compareImages(const Image& reference, const Image& test, const std::vector<float>& delta_e,
                           const std::vector<std::uint8_t>& mask);

// ---- pictures -------------------------------------------------------------------------------

// The colour map's range: ΔE 0 (black) to kErrorMapMaxDeltaE (pale yellow), clamped above.
inline constexpr double kErrorMapMaxDeltaE = 10.0;

// The colour of one ΔE on the error map's ramp (inferno, Smith and van der Walt's matplotlib
// map, linear between its anchors).
glm::u8vec3 errorColor(double delta_e);

// Per-pixel ΔE (width × height, row 0 at the top) as the colour ramp, with a legend strip below
// it (the ramp from 0 to kErrorMapMaxDeltaE, ticks labelled, the JND marked): width ×
// (height + the strip's height).
Image errorMapImage(const std::vector<float>& delta_e, int width, int height);

// An image with its caption, for compareGrid.
struct CaptionedImage {
    Image image;
    std::string caption;
};

// A sheet of captioned images: one row per entry of `rows`, left to right; a row is as tall as
// its tallest image, a column as wide as its widest.
Image compareGrid(const std::vector<std::vector<CaptionedImage>>& rows);

// ---- report ---------------------------------------------------------------------------------

struct ReferenceInfo {
    int spp = 0;
    std::uint64_t seed = 0;
    double seconds = 0.0;
    long long rays = 0;
    int width = 0;
    int height = 0;
    int threads = 0;
};

struct VariantScore {
    std::string name;
    std::vector<std::string> sets;  // KEY=VALUE applied on top of the scene
    double frame_ms = 0.0;          // median raster frame time
    ImageMetrics image;             // over every pixel
    ImageMetrics reflection;        // over the reflection mask (pixels 0 when it is empty)
};

struct CompareReport {
    ReferenceInfo reference;
    double mask_threshold = 0.5;  // a pixel is in the reflection mask from this share of samples
    std::string renderer;         // the GL renderer that drew the variants
    std::vector<VariantScore> variants;
};

// report.json: {"reference": {...}, "mask_threshold", "renderer", "variants": [{"name", "sets",
// "frame_ms", "image": {...}, "reflection": {...}}]}. A figure that is not finite is written as null: the PSNR of identical
// images (infinite), and every figure of an empty mask.
std::string reportJson(const CompareReport& report);

// A Markdown table, one row per variant, the whole image and the reflection mask side by side.
std::string reportMarkdown(const CompareReport& report);

// Writes `text` to `path` completely or not at all (regular files replaced atomically).
// Throws speculum::Error naming the path.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace speculum
