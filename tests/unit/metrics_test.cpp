// The image metrics against independent figures: CIEDE2000 against Sharma, Wu and Dalal's
// published test pairs, sRGB to CIELAB against the standard's white and primaries, PSNR and
// SSIM of pairs whose values follow by hand from the definitions.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>
#include <tuple>

#include "speculum/compare.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

// G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula: implementation notes,
// supplementary test data, and mathematical observations", Color Research and Application 30(1),
// 21-30, 2005, Table 1: L1 a1 b1, L2 a2 b2, ΔE00 (kL = kC = kH = 1), to four decimals.
struct SharmaPair {
    double L1, a1, b1, L2, a2, b2, delta_e;
};
constexpr SharmaPair kSharmaTable1[] = {
    {50.0000, 2.6772, -79.7751, 50.0000, 0.0000, -82.7485, 2.0425},
    {50.0000, 3.1571, -77.2803, 50.0000, 0.0000, -82.7485, 2.8615},
    {50.0000, 2.8361, -74.0200, 50.0000, 0.0000, -82.7485, 3.4412},
    {50.0000, -1.3802, -84.2814, 50.0000, 0.0000, -82.7485, 1.0000},
    {50.0000, -1.1848, -84.8006, 50.0000, 0.0000, -82.7485, 1.0000},
    {50.0000, -0.9009, -85.5211, 50.0000, 0.0000, -82.7485, 1.0000},
    {50.0000, 0.0000, 0.0000, 50.0000, -1.0000, 2.0000, 2.3669},
    {50.0000, -1.0000, 2.0000, 50.0000, 0.0000, 0.0000, 2.3669},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0009, 7.1792},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0010, 7.1792},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0011, 7.2195},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0012, 7.2195},
    {50.0000, -0.0010, 2.4900, 50.0000, 0.0009, -2.4900, 4.8045},
    {50.0000, -0.0010, 2.4900, 50.0000, 0.0010, -2.4900, 4.8045},
    {50.0000, -0.0010, 2.4900, 50.0000, 0.0011, -2.4900, 4.7461},
    {50.0000, 2.5000, 0.0000, 50.0000, 0.0000, -2.5000, 4.3065},
    {50.0000, 2.5000, 0.0000, 73.0000, 25.0000, -18.0000, 27.1492},
    {50.0000, 2.5000, 0.0000, 61.0000, -5.0000, 29.0000, 22.8977},
    {50.0000, 2.5000, 0.0000, 56.0000, -27.0000, -3.0000, 31.9030},
    {50.0000, 2.5000, 0.0000, 58.0000, 24.0000, 15.0000, 19.4535},
    {50.0000, 2.5000, 0.0000, 50.0000, 3.1736, 0.5854, 1.0000},
    {50.0000, 2.5000, 0.0000, 50.0000, 3.2972, 0.0000, 1.0000},
    {50.0000, 2.5000, 0.0000, 50.0000, 1.8634, 0.5757, 1.0000},
    {50.0000, 2.5000, 0.0000, 50.0000, 3.2592, 0.3350, 1.0000},
    {60.2574, -34.0099, 36.2677, 60.4626, -34.1751, 39.4387, 1.2644},
    {63.0109, -31.0961, -5.8663, 62.8187, -29.7946, -4.0864, 1.2630},
    {61.2901, 3.7196, -5.3901, 61.4292, 2.2480, -4.9620, 1.8731},
    {35.0831, -44.1164, 3.7933, 35.0232, -40.0716, 1.5901, 1.8645},
    {22.7233, 20.0904, -46.6940, 23.0331, 14.9730, -42.5619, 2.0373},
    {36.4612, 47.8580, 18.3852, 36.2715, 50.5065, 21.2231, 1.4146},
    {90.8027, -2.0831, 1.4410, 91.1528, -1.6435, 0.0447, 1.4441},
    {90.9257, -0.5406, -0.9208, 88.6381, -0.8985, -0.7239, 1.5381},
    {6.7747, -0.2908, -2.4247, 5.8714, -0.0985, -2.2286, 0.6377},
    {2.0776, 0.0795, -1.1350, 0.9033, -0.0636, -0.5514, 0.9082},
};

TEST(Ciede2000, MatchesSharmaWuDalalTable1BothWays) {
    static_assert(std::size(kSharmaTable1) == 34);
    int pair = 1;
    for (const SharmaPair& p : kSharmaTable1) {
        const glm::dvec3 lab1(p.L1, p.a1, p.b1), lab2(p.L2, p.a2, p.b2);
        // The table rounds to four decimals: within half a unit of the last place.
        EXPECT_NEAR(ciede2000(lab1, lab2), p.delta_e, 0.5e-4) << "pair " << pair;
        EXPECT_NEAR(ciede2000(lab2, lab1), p.delta_e, 0.5e-4) << "pair " << pair << " swapped";
        ++pair;
    }
}

TEST(Ciede2000, IsZeroForOneColour) {
    EXPECT_EQ(ciede2000({50, 10, -20}, {50, 10, -20}), 0.0);
    EXPECT_EQ(ciede2000({0, 0, 0}, {0, 0, 0}), 0.0);
}

// sRGB white is the D65 white point: L* = 100, a* = b* = 0; black is L* = 0. The primaries'
// CIELAB values are those of the sRGB standard's matrix under D65 (Lindbloom's calculator gives
// red 53.2408, 80.0925, 67.2032; green 87.7347, -86.1827, 83.1793; blue 32.2970, 79.1875, -107.8602).
TEST(SrgbToLab, WhiteBlackAndPrimaries) {
    const glm::dvec3 white = srgbToLab({1, 1, 1});
    EXPECT_NEAR(white.x, 100.0, 1e-3);
    EXPECT_NEAR(white.y, 0.0, 1e-3);
    EXPECT_NEAR(white.z, 0.0, 1e-3);
    const glm::dvec3 black = srgbToLab({0, 0, 0});
    EXPECT_NEAR(black.x, 0.0, 1e-9);
    EXPECT_NEAR(black.y, 0.0, 1e-9);
    EXPECT_NEAR(black.z, 0.0, 1e-9);
    const glm::dvec3 red = srgbToLab({1, 0, 0});
    EXPECT_NEAR(red.x, 53.2408, 0.01);
    EXPECT_NEAR(red.y, 80.0925, 0.01);
    EXPECT_NEAR(red.z, 67.2032, 0.01);
    const glm::dvec3 green = srgbToLab({0, 1, 0});
    EXPECT_NEAR(green.x, 87.7347, 0.01);
    EXPECT_NEAR(green.y, -86.1827, 0.01);
    EXPECT_NEAR(green.z, 83.1793, 0.01);
    const glm::dvec3 blue = srgbToLab({0, 0, 1});
    EXPECT_NEAR(blue.x, 32.2970, 0.01);
    EXPECT_NEAR(blue.y, 79.1875, 0.01);
    EXPECT_NEAR(blue.z, -107.8602, 0.01);
}

// A mid grey: sRGB 0.5 decodes to ((0.5 + 0.055) / 1.055)^2.4 = 0.214041 = Y, and
// L* = 116 · Y^(1/3) − 16 = 53.389 (a grey has a* = b* = 0).
TEST(SrgbToLab, GreyFollowsTheTransferFunction) {
    const glm::dvec3 grey = srgbToLab({0.5, 0.5, 0.5});
    EXPECT_NEAR(grey.x, 116.0 * std::cbrt(0.214041) - 16.0, 1e-3);
    EXPECT_NEAR(grey.x, 53.389, 1e-3);
    EXPECT_NEAR(grey.y, 0.0, 1e-3);
    EXPECT_NEAR(grey.z, 0.0, 1e-3);
}

Image solid(int width, int height, glm::u8vec3 c) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, 255)};
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        image.rgba[i] = c.r;
        image.rgba[i + 1] = c.g;
        image.rgba[i + 2] = c.b;
    }
    return image;
}

// A smooth pattern with structure in both directions, for the SSIM cases.
Image pattern(int width, int height) {
    Image image = solid(width, height, {0, 0, 0});
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = &image.rgba[(std::size_t(y) * width + x) * 4];
            p[0] = std::uint8_t(40 + 3 * x);
            p[1] = std::uint8_t(60 + 2 * y);
            p[2] = std::uint8_t((x / 8 + y / 8) % 2 ? 200 : 50);
        }
    return image;
}

Image withNoise(const Image& image, double sigma, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    Image out = image;
    for (std::size_t i = 0; i < out.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        out.rgba[i] = std::uint8_t(std::clamp(std::lround(out.rgba[i] + noise(random)), 0L, 255L));
    }
    return out;
}

TEST(Psnr, IdenticalImagesAreInfiniteAndScoreNoError) {
    const Image a = pattern(32, 24);
    const ImageMetrics m = compareImages(a, a);
    EXPECT_EQ(m.pixels, 32 * 24);
    EXPECT_TRUE(std::isinf(m.psnr) && m.psnr > 0);
    EXPECT_DOUBLE_EQ(m.ssim, 1.0);
    EXPECT_EQ(m.delta_e_mean, 0.0);
    EXPECT_EQ(m.delta_e_p99, 0.0);
    EXPECT_EQ(m.over_jnd, 0.0);
}

// Every channel one level off: MSE = 1, PSNR = 10 log10(255²) = 20 log10(255) = 48.1308 dB.
TEST(Psnr, OneLevelEverywhereIs48Point13Decibels) {
    const ImageMetrics m = compareImages(solid(16, 16, {100, 150, 200}), solid(16, 16, {101, 149, 201}));
    EXPECT_NEAR(m.psnr, 48.1308, 1e-4);
}

// 16 levels in one channel of three: MSE = 16² / 3 = 85.333, PSNR = 10 log10(65025 / 85.333)
// = 10 log10(762.012) = 28.8196 dB.
TEST(Psnr, SixteenLevelsInOneChannelOfThree) {
    const ImageMetrics m = compareImages(solid(16, 16, {100, 150, 200}), solid(16, 16, {100, 166, 200}));
    EXPECT_NEAR(m.psnr, 28.8196, 1e-4);
}

// Half the pixels 10 levels off in every channel: MSE = 100 / 2 = 50, PSNR = 10 log10(65025 / 50)
// = 31.1411 dB.
TEST(Psnr, HalfThePixelsOff) {
    const Image a = solid(16, 16, {100, 100, 100});
    Image b = a;
    for (std::size_t i = 0; i < b.rgba.size() / 2; ++i)
        if (i % 4 != 3) b.rgba[i] = 110;
    EXPECT_NEAR(compareImages(a, b).psnr, 31.1411, 1e-4);
}

// A constant offset between constant images leaves σx = σy = σxy = 0: the contrast-structure
// term is C2 / C2 = 1 and SSIM is the luminance term alone, (2 μx μy + C1) / (μx² + μy² + C1)
// with C1 = (0.01 · 255)² = 6.5025. Luma 100 against 110: 22006.5025 / 22106.5025 = 0.9954764.
TEST(Ssim, ConstantOffsetIsTheLuminanceTermAlone) {
    const ImageMetrics m = compareImages(solid(20, 20, {100, 100, 100}), solid(20, 20, {110, 110, 110}));
    EXPECT_NEAR(m.ssim, 22006.5025 / 22106.5025, 1e-9);
    EXPECT_NEAR(m.ssim, 0.9954764, 1e-7);
}

TEST(Ssim, MoreNoiseScoresLower) {
    const Image clean = pattern(64, 48);
    const double light = compareImages(clean, withNoise(clean, 2.0, 1)).ssim;
    const double heavy = compareImages(clean, withNoise(clean, 20.0, 1)).ssim;
    EXPECT_LT(light, 1.0);
    EXPECT_GT(light, 0.9);
    EXPECT_LT(heavy, light - 0.1);
    EXPECT_GT(heavy, 0.0);
}

// One pixel raised by d in a constant grey image c, scored at that pixel alone: its window has
// μx = c, σx = σxy = 0, μy = c + w d and σy² = w d² − (w d)² = w (1 − w) d², where w is the
// window's weight at its centre, 1 / S² for the separable Gaussian with S = Σ exp(−i² / (2 · 1.5²))
// over the taps i = −5..5. At a corner the window keeps its in-image taps, i = 0..5 in each
// direction, renormalised. Both follow equation 13 of Wang et al. 2004 by hand.
TEST(Ssim, ImpulseFollowsTheGaussianWindow) {
    const double c = 100.0, d = 60.0, C1 = 6.5025, C2 = 58.5225;
    auto expected = [&](double w) {
        const double mu_y = c + w * d, var_y = w * (1.0 - w) * d * d;
        return ((2.0 * c * mu_y + C1) * C2) / ((c * c + mu_y * mu_y + C1) * (var_y + C2));
    };
    double full = 0.0, half = 0.0;
    for (int i = -5; i <= 5; ++i) full += std::exp(-i * i / (2.0 * 1.5 * 1.5));
    for (int i = 0; i <= 5; ++i) half += std::exp(-i * i / (2.0 * 1.5 * 1.5));

    const int w = 21, h = 21;
    const Image grey = solid(w, h, {100, 100, 100});
    for (const auto [x, y, taps] : {std::tuple{10, 10, full}, std::tuple{0, 0, half}}) {
        Image raised = grey;
        for (int ch = 0; ch < 3; ++ch) raised.rgba[(std::size_t(y) * w + x) * 4 + ch] = 160;
        std::vector<std::uint8_t> only(std::size_t(w) * h, 0);
        only[std::size_t(y) * w + x] = 1;
        const double ssim = compareImages(grey, raised, only).ssim;
        EXPECT_NEAR(ssim, expected(1.0 / (taps * taps)), 1e-9) << "at (" << x << ", " << y << ")";
        EXPECT_LT(ssim, 0.9);
    }
}

// Luma weighs green most: the same offset in green moves SSIM more than in blue.
TEST(Ssim, IsComputedOnLuma) {
    const Image grey = solid(20, 20, {100, 100, 100});
    const double green = compareImages(grey, solid(20, 20, {100, 130, 100})).ssim;
    const double blue = compareImages(grey, solid(20, 20, {100, 100, 130})).ssim;
    // Luma offsets 0.587 · 30 and 0.114 · 30 through the luminance term.
    const double C1 = 6.5025;
    auto luminance = [&](double x, double y) { return (2 * x * y + C1) / (x * x + y * y + C1); };
    EXPECT_NEAR(green, luminance(100.0, 100.0 + 0.587 * 30), 1e-9);
    EXPECT_NEAR(blue, luminance(100.0, 100.0 + 0.114 * 30), 1e-9);
}

// The left half identical, the right half differing: a mask of the left half scores no error,
// one of the right half all of it.
TEST(Mask, RestrictsEveryMetricToItsPixels) {
    const int w = 32, h = 16;
    const Image a = solid(w, h, {120, 120, 120});
    Image b = a;
    std::vector<std::uint8_t> left(std::size_t(w) * h), right(std::size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            (x < w / 2 ? left : right)[i] = 1;
            if (x >= w / 2) b.rgba[i * 4 + 1] = 160;  // green 40 levels up
        }
    const ImageMetrics l = compareImages(a, b, left);
    EXPECT_EQ(l.pixels, w * h / 2);
    EXPECT_TRUE(std::isinf(l.psnr));
    EXPECT_EQ(l.delta_e_mean, 0.0);
    EXPECT_EQ(l.over_jnd, 0.0);

    const ImageMetrics r = compareImages(a, b, right);
    EXPECT_EQ(r.pixels, w * h / 2);
    EXPECT_NEAR(r.psnr, 10.0 * std::log10(65025.0 / (40.0 * 40.0 / 3.0)), 1e-9);  // 16.0 dB
    const double pixel_delta_e = ciede2000(srgbToLab({120 / 255.0, 120 / 255.0, 120 / 255.0}),
                                           srgbToLab({120 / 255.0, 160 / 255.0, 120 / 255.0}));
    EXPECT_GT(pixel_delta_e, kJustNoticeableDeltaE);
    EXPECT_NEAR(r.delta_e_mean, pixel_delta_e, 1e-5);
    EXPECT_NEAR(r.delta_e_p99, pixel_delta_e, 1e-5);
    EXPECT_EQ(r.over_jnd, 1.0);

    // Over the whole image: half the pixels, so half the mean and half over the JND.
    const ImageMetrics all = compareImages(a, b);
    EXPECT_NEAR(all.delta_e_mean, pixel_delta_e / 2, 1e-5);
    EXPECT_EQ(all.over_jnd, 0.5);
}

// p99 of 100 pixels, 99 of them exact and one off by e: sorted, the order statistics 98 and 99
// (counting from 0) are 0 and e, and position 0.99 · 99 = 98.01 lies 0.01 of the way between.
// With two pixels off both are e, and so is p99.
TEST(Mask, P99IsTheInterpolatedQuantile) {
    const Image a = solid(10, 10, {120, 120, 120});
    Image b = a;
    b.rgba[1] = 160;
    const double e = deltaEMap(a, b)[0];
    EXPECT_GT(e, 1.0);
    EXPECT_NEAR(compareImages(a, b).delta_e_p99, 0.01 * e, 1e-6);
    b.rgba[5] = 160;
    EXPECT_NEAR(compareImages(a, b).delta_e_p99, e, 1e-6);
}

TEST(Mask, EmptyMaskScoresNothing) {
    const Image a = solid(8, 8, {10, 20, 30});
    const ImageMetrics m = compareImages(a, a, std::vector<std::uint8_t>(64, 0));
    EXPECT_EQ(m.pixels, 0);
    EXPECT_TRUE(std::isnan(m.psnr));
    EXPECT_TRUE(std::isnan(m.ssim));
    EXPECT_TRUE(std::isnan(m.delta_e_mean));
}

TEST(Compare, SizesMustAgree) {
    EXPECT_THROW(compareImages(solid(8, 8, {}), solid(8, 9, {})), Error);
    EXPECT_THROW(deltaEMap(solid(8, 8, {}), solid(9, 8, {})), Error);
    EXPECT_THROW(compareImages(solid(8, 8, {}), solid(8, 8, {}), std::vector<std::uint8_t>(63, 1)), Error);
}

TEST(DeltaEMap, IsCiede2000OfEachPixel) {
    const Image a = solid(4, 2, {200, 30, 30});
    const Image b = solid(4, 2, {180, 40, 30});
    const std::vector<float> map = deltaEMap(a, b);
    ASSERT_EQ(map.size(), 8u);
    const double expected = ciede2000(srgbToLab(glm::dvec3(200, 30, 30) / 255.0), srgbToLab(glm::dvec3(180, 40, 30) / 255.0));
    for (float v : map) EXPECT_NEAR(v, expected, 1e-5);
}

// The colour ramp: black at 0, inferno's pale yellow from the top of the range on, brighter
// (in luma) as the error grows.
TEST(ErrorMap, RampIsMonotonicAndClamped) {
    EXPECT_EQ(errorColor(0.0), glm::u8vec3(0, 0, 4));
    EXPECT_EQ(errorColor(kErrorMapMaxDeltaE), glm::u8vec3(252, 255, 164));
    EXPECT_EQ(errorColor(50.0), errorColor(kErrorMapMaxDeltaE));
    EXPECT_EQ(errorColor(-1.0), errorColor(0.0));
    double last = -1.0;
    for (double e = 0.0; e <= kErrorMapMaxDeltaE; e += 0.25) {
        const glm::u8vec3 c = errorColor(e);
        const double y = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
        EXPECT_GT(y, last) << "at ΔE " << e;
        last = y;
    }
}

TEST(ErrorMap, KeepsTheImageAndAddsALegendBelow) {
    const int w = 200, h = 50;
    std::vector<float> map(std::size_t(w) * h, 0.0f);
    for (int x = 0; x < w; ++x) map[std::size_t(h - 1) * w + x] = 10.0f;  // the last row: the top of the ramp
    const Image image = errorMapImage(map, w, h);
    EXPECT_EQ(image.width, w);
    EXPECT_GT(image.height, h + 10);
    EXPECT_EQ(glm::u8vec3(image.at(5, 0)), errorColor(0.0));
    EXPECT_EQ(glm::u8vec3(image.at(5, h - 1)), errorColor(10.0));
    EXPECT_THROW(errorMapImage(map, w, h + 1), Error);
}

// Captions keep every stroke: "8" repeated eight times lights eight times the pixels of one "8"
// (a short glyph buffer once dropped the later glyphs' strokes).
TEST(CompareGrid, CaptionsDrawEveryGlyphWhole) {
    auto lit = [](const std::string& caption) {
        const Image grid = compareGrid({{{solid(200, 4, {0, 0, 0}), caption}}});
        long long count = 0;
        for (int y = 0; y < grid.height; ++y)
            for (int x = 0; x < grid.width; ++x) count += grid.at(x, y).r > 200;
        return count;
    };
    const long long one = lit("8");
    EXPECT_GT(one, 10);
    EXPECT_EQ(lit("88888888"), 8 * one);
}

TEST(CompareGrid, RowsAndColumnsFitTheirLargestImages) {
    const Image grid = compareGrid({{{solid(40, 20, {255, 0, 0}), "a"}, {solid(30, 50, {0, 255, 0}), "b"}},
                                    {{solid(60, 10, {0, 0, 255}), "c"}}});
    EXPECT_GE(grid.width, 60 + 30);
    EXPECT_GE(grid.height, 50 + 10);
    EXPECT_THROW(compareGrid({}), Error);
}

// report.json keeps the documented shape, and JSON stays valid where a figure is not finite:
// identical images' PSNR and an empty mask's figures are null.
TEST(Report, JsonShapeWithNullForFiguresThatAreNotFinite) {
    const Image a = solid(8, 8, {10, 20, 30});
    CompareReport report;
    report.reference = {16, 7, 2.5, 12345, 8, 8, 2};
    report.renderer = "test";
    report.variants.push_back({"scene", {}, 31.0, compareImages(a, a), compareImages(a, a, std::vector<std::uint8_t>(64, 0))});
    report.variants.push_back({"off", {"render.stencil=false", "camera.position=[0,1,2]"}, 12.5,
                               compareImages(a, solid(8, 8, {11, 20, 30})), compareImages(a, a)});
    const auto json = nlohmann::json::parse(reportJson(report));
    EXPECT_EQ(json["reference"]["spp"], 16);
    EXPECT_EQ(json["reference"]["seconds"], 2.5);
    EXPECT_EQ(json["reference"]["rays"], 12345);
    EXPECT_EQ(json["reference"]["width"], 8);
    ASSERT_EQ(json["variants"].size(), 2u);
    const auto& scene = json["variants"][0];
    EXPECT_EQ(scene["name"], "scene");
    EXPECT_TRUE(scene["sets"].is_array() && scene["sets"].empty());
    EXPECT_EQ(scene["frame_ms"], 31.0);
    EXPECT_EQ(scene["image"]["pixels"], 64);
    EXPECT_TRUE(scene["image"]["psnr"].is_null());  // identical: infinite
    EXPECT_EQ(scene["image"]["ssim"], 1.0);
    EXPECT_EQ(scene["image"]["over_jnd"], 0.0);
    EXPECT_EQ(scene["reflection"]["pixels"], 0);
    for (const char* key : {"psnr", "ssim", "delta_e_mean", "delta_e_p99", "over_jnd"})
        EXPECT_TRUE(scene["reflection"][key].is_null()) << key;
    const auto& off = json["variants"][1];
    EXPECT_EQ(off["sets"][1], "camera.position=[0,1,2]");
    EXPECT_NEAR(off["image"]["psnr"].get<double>(), 10.0 * std::log10(65025.0 * 3.0), 1e-9);  // MSE 1/3

    // The table: a header, a rule and one row per variant; "inf" and "-" where JSON has null.
    const std::string table = reportMarkdown(report);
    EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4);
    EXPECT_NE(table.find("| scene | - | 31.00 | inf | 1.0000 |"), std::string::npos) << table;
    EXPECT_NE(table.find("| 0 | - | - |"), std::string::npos) << table;
    EXPECT_NE(table.find("| off | `render.stencil=false`, `camera.position=[0,1,2]` | 12.50 | 52.90 |"), std::string::npos)
        << table;
}

}  // namespace
}  // namespace speculum
