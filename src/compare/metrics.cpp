// Image metrics: sRGB to CIELAB, CIEDE2000, PSNR and SSIM, over a whole image or a mask.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "speculum/compare.hpp"
#include "speculum/error.hpp"

namespace speculum {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }
double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// The sRGB transfer function, decoded (IEC 61966-2-1).
double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// CIELAB's f(t) (CIE 15:2004), with δ = 6/29.
double labF(double t) {
    constexpr double delta = 6.0 / 29.0;
    return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
}

void checkSameSize(const Image& reference, const Image& test) {
    if (reference.width != test.width || reference.height != test.height)
        throw Error("", "", "cannot compare a " + std::to_string(test.width) + "x" + std::to_string(test.height) +
                                " image with a " + std::to_string(reference.width) + "x" +
                                std::to_string(reference.height) + " reference");
    const std::size_t bytes = std::size_t(reference.width) * std::size_t(reference.height) * 4;
    if (reference.rgba.size() != bytes || test.rgba.size() != bytes)
        throw Error("", "", "an image's pixels do not match its size");
}

// Lab of every 8-bit sRGB colour would be 16 M entries; the decoded channel is enough to cache.
const std::array<double, 256>& linearTable() {
    static const std::array<double, 256> table = [] {
        std::array<double, 256> t{};
        for (int i = 0; i < 256; ++i) t[std::size_t(i)] = srgbToLinear(i / 255.0);
        return t;
    }();
    return table;
}

glm::dvec3 linearToLab(glm::dvec3 rgb) {
    // Linear sRGB to XYZ (IEC 61966-2-1, D65 white; Lindbloom's matrix, rows summing to the white).
    const double x = 0.4124564 * rgb.r + 0.3575761 * rgb.g + 0.1804375 * rgb.b;
    const double y = 0.2126729 * rgb.r + 0.7151522 * rgb.g + 0.0721750 * rgb.b;
    const double z = 0.0193339 * rgb.r + 0.1191920 * rgb.g + 0.9503041 * rgb.b;
    constexpr double xn = 0.95047, yn = 1.0, zn = 1.08883;
    const double fx = labF(x / xn), fy = labF(y / yn), fz = labF(z / zn);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

glm::dvec3 pixelLab(const Image& image, std::size_t pixel) {
    const auto& lin = linearTable();
    const std::uint8_t* p = &image.rgba[pixel * 4];
    return linearToLab({lin[p[0]], lin[p[1]], lin[p[2]]});
}

double luma(const Image& image, std::size_t pixel) {
    const std::uint8_t* p = &image.rgba[pixel * 4];
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];  // Rec. 601 luma on the encoded values
}

// The normalised 11-tap Gaussian of σ = 1.5 (Wang et al. 2004, section III.C).
constexpr int kSsimRadius = 5;
std::array<double, 2 * kSsimRadius + 1> ssimKernel() {
    std::array<double, 2 * kSsimRadius + 1> k{};
    double sum = 0.0;
    for (int i = -kSsimRadius; i <= kSsimRadius; ++i) sum += k[std::size_t(i + kSsimRadius)] = std::exp(-i * i / (2.0 * 1.5 * 1.5));
    for (double& w : k) w /= sum;
    return k;
}

// Gaussian-weighted local mean of `v` (width × height): separable, and at the borders the
// in-image weights renormalised (a rectangle's clipped window is the product of clipped rows
// and columns, so renormalising each pass renormalises the 2-D window).
std::vector<double> gaussianBlur(const std::vector<double>& v, int width, int height) {
    static const auto kernel = ssimKernel();
    std::vector<double> rows(v.size()), out(v.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum = 0.0, weight = 0.0;
            for (int i = std::max(-kSsimRadius, -x); i <= std::min(kSsimRadius, width - 1 - x); ++i) {
                const double w = kernel[std::size_t(i + kSsimRadius)];
                sum += w * v[std::size_t(y) * width + x + i];
                weight += w;
            }
            rows[std::size_t(y) * width + x] = sum / weight;
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum = 0.0, weight = 0.0;
            for (int i = std::max(-kSsimRadius, -y); i <= std::min(kSsimRadius, height - 1 - y); ++i) {
                const double w = kernel[std::size_t(i + kSsimRadius)];
                sum += w * rows[std::size_t(y + i) * width + x];
                weight += w;
            }
            out[std::size_t(y) * width + x] = sum / weight;
        }
    return out;
}

// The SSIM map of the luma of two images (Wang et al. 2004, equation 13, with the Gaussian
// window's weighted statistics of equations 14 to 16).
std::vector<double> ssimMap(const Image& reference, const Image& test) {
    const int w = reference.width, h = reference.height;
    const std::size_t n = std::size_t(w) * h;
    std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = luma(reference, i);
        y[i] = luma(test, i);
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const auto mu_x = gaussianBlur(x, w, h), mu_y = gaussianBlur(y, w, h);
    const auto e_xx = gaussianBlur(xx, w, h), e_yy = gaussianBlur(yy, w, h), e_xy = gaussianBlur(xy, w, h);
    constexpr double L = 255.0, K1 = 0.01, K2 = 0.03;
    constexpr double C1 = (K1 * L) * (K1 * L), C2 = (K2 * L) * (K2 * L);
    std::vector<double> map(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double var_x = e_xx[i] - mu_x[i] * mu_x[i];
        const double var_y = e_yy[i] - mu_y[i] * mu_y[i];
        const double cov = e_xy[i] - mu_x[i] * mu_y[i];
        map[i] = ((2.0 * mu_x[i] * mu_y[i] + C1) * (2.0 * cov + C2)) /
                 ((mu_x[i] * mu_x[i] + mu_y[i] * mu_y[i] + C1) * (var_x + var_y + C2));
    }
    return map;
}

// The p-th quantile, linear between the order statistics at p · (n − 1).
double quantile(std::vector<float> values, double p) {
    const double pos = p * double(values.size() - 1);
    const auto lo = std::size_t(pos);
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(lo), values.end());
    const double a = values[lo];
    const double b = hi == lo ? a : *std::min_element(values.begin() + std::ptrdiff_t(lo) + 1, values.end());
    return a + (b - a) * (pos - double(lo));
}

}  // namespace

glm::dvec3 srgbToLab(glm::dvec3 srgb) {
    return linearToLab({srgbToLinear(srgb.r), srgbToLinear(srgb.g), srgbToLinear(srgb.b)});
}

// Sharma, Wu and Dalal 2005, equations 2 to 22, with kL = kC = kH = 1.
double ciede2000(glm::dvec3 lab1, glm::dvec3 lab2) {
    const double L1 = lab1.x, a1 = lab1.y, b1 = lab1.z;
    const double L2 = lab2.x, a2 = lab2.y, b2 = lab2.z;
    constexpr double pow25_7 = 6103515625.0;  // 25^7

    // (2)-(7): a' stretched by G, then C' and h' in degrees [0, 360).
    const double C1ab = std::hypot(a1, b1), C2ab = std::hypot(a2, b2);
    const double Cab_mean7 = std::pow((C1ab + C2ab) / 2.0, 7.0);
    const double G = 0.5 * (1.0 - std::sqrt(Cab_mean7 / (Cab_mean7 + pow25_7)));
    const double a1p = (1.0 + G) * a1, a2p = (1.0 + G) * a2;
    const double C1p = std::hypot(a1p, b1), C2p = std::hypot(a2p, b2);
    auto hue = [](double b, double ap) {
        if (b == 0.0 && ap == 0.0) return 0.0;
        const double h = degrees(std::atan2(b, ap));
        return h < 0.0 ? h + 360.0 : h;
    };
    const double h1p = hue(b1, a1p), h2p = hue(b2, a2p);

    // (8)-(10): ΔL', ΔC', Δh' (0 where a chroma is 0) and ΔH'.
    const double dLp = L2 - L1;
    const double dCp = C2p - C1p;
    double dhp = 0.0;
    if (C1p * C2p != 0.0) {
        dhp = h2p - h1p;
        if (dhp > 180.0) dhp -= 360.0;
        else if (dhp < -180.0) dhp += 360.0;
    }
    const double dHp = 2.0 * std::sqrt(C1p * C2p) * std::sin(radians(dhp / 2.0));

    // (12)-(22): means, weights and the rotation term.
    const double Lp_mean = (L1 + L2) / 2.0;
    const double Cp_mean = (C1p + C2p) / 2.0;
    double hp_mean = h1p + h2p;
    if (C1p * C2p != 0.0) {
        if (std::abs(h1p - h2p) <= 180.0) hp_mean = (h1p + h2p) / 2.0;
        else if (h1p + h2p < 360.0) hp_mean = (h1p + h2p + 360.0) / 2.0;
        else hp_mean = (h1p + h2p - 360.0) / 2.0;
    }
    const double T = 1.0 - 0.17 * std::cos(radians(hp_mean - 30.0)) + 0.24 * std::cos(radians(2.0 * hp_mean)) +
                     0.32 * std::cos(radians(3.0 * hp_mean + 6.0)) - 0.20 * std::cos(radians(4.0 * hp_mean - 63.0));
    const double d_theta = 30.0 * std::exp(-std::pow((hp_mean - 275.0) / 25.0, 2.0));
    const double Cp_mean7 = std::pow(Cp_mean, 7.0);
    const double RC = 2.0 * std::sqrt(Cp_mean7 / (Cp_mean7 + pow25_7));
    const double L50 = (Lp_mean - 50.0) * (Lp_mean - 50.0);
    const double SL = 1.0 + 0.015 * L50 / std::sqrt(20.0 + L50);
    const double SC = 1.0 + 0.045 * Cp_mean;
    const double SH = 1.0 + 0.015 * Cp_mean * T;
    const double RT = -std::sin(radians(2.0 * d_theta)) * RC;

    const double l = dLp / SL, c = dCp / SC, hh = dHp / SH;
    return std::sqrt(l * l + c * c + hh * hh + RT * c * hh);
}

std::vector<float> deltaEMap(const Image& reference, const Image& test) {
    checkSameSize(reference, test);
    const std::size_t n = std::size_t(reference.width) * reference.height;
    std::vector<float> map(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* r = &reference.rgba[i * 4];
        const std::uint8_t* t = &test.rgba[i * 4];
        map[i] = r[0] == t[0] && r[1] == t[1] && r[2] == t[2]
                     ? 0.0f
                     : static_cast<float>(ciede2000(pixelLab(reference, i), pixelLab(test, i)));
    }
    return map;
}

ImageMetrics compareImages(const Image& reference, const Image& test, const std::vector<std::uint8_t>& mask) {
    checkSameSize(reference, test);
    return compareImages(reference, test, deltaEMap(reference, test), mask);
}

ImageMetrics compareImages(const Image& reference, const Image& test, const std::vector<float>& delta_e,
                           const std::vector<std::uint8_t>& mask) {
    checkSameSize(reference, test);
    const std::size_t n = std::size_t(reference.width) * reference.height;
    if (delta_e.size() != n) throw Error("", "", "the ΔE map does not match the images' size");
    if (!mask.empty() && mask.size() != n) throw Error("", "", "the mask does not match the images' size");
    auto scored = [&](std::size_t i) { return mask.empty() || mask[i] != 0; };

    ImageMetrics m;
    double squared_error = 0.0, ssim_sum = 0.0, delta_e_sum = 0.0;
    long long over = 0;
    std::vector<float> scored_delta_e;
    scored_delta_e.reserve(mask.empty() ? n : std::size_t(std::count_if(mask.begin(), mask.end(), [](auto v) { return v != 0; })));
    const std::vector<double> ssim = ssimMap(reference, test);
    for (std::size_t i = 0; i < n; ++i) {
        if (!scored(i)) continue;
        ++m.pixels;
        for (int c = 0; c < 3; ++c) {
            const double d = double(reference.rgba[i * 4 + c]) - double(test.rgba[i * 4 + c]);
            squared_error += d * d;
        }
        ssim_sum += ssim[i];
        delta_e_sum += delta_e[i];
        if (delta_e[i] > kJustNoticeableDeltaE) ++over;
        scored_delta_e.push_back(delta_e[i]);
    }
    if (m.pixels == 0) {
        m.psnr = m.ssim = m.delta_e_mean = m.delta_e_p99 = m.over_jnd = kNaN;
        return m;
    }
    const double count = double(m.pixels);
    // PSNR = 10 log10(MAX² / MSE), the MSE over the three channels of every scored pixel.
    const double mse = squared_error / (3.0 * count);
    m.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    m.ssim = ssim_sum / count;
    m.delta_e_mean = delta_e_sum / count;
    m.delta_e_p99 = quantile(std::move(scored_delta_e), 0.99);
    m.over_jnd = double(over) / count;
    return m;
}

}  // namespace speculum
