// The radiance cube's mip chain as the prefilter rebuilds it (render/cube_maps.hpp): from the
// lowest level its samples read, each texel the mean of the level-0 block under it, checked
// against those means computed here from the uploaded texels; and the faces a prefilter of some
// faces changes (round robin's), checked against a uniform environment, which prefilters to itself.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "render/cube_maps.hpp"
#include "render/programs.hpp"
#include "render_fixture.hpp"

namespace speculum {
namespace {

TEST(CubeMaps, TheMipChainFromTheLowestLevelReadIsTheMeanOfEachLevelZeroBlock) {
    test::sharedRenderer();  // its context is current on this thread
    const int size = 64;
    RadianceCube cube = makeRadianceCube(size);
    ASSERT_GE(cube.levels, 3);
    // Level 0: random k / 256 per channel, exact in half floats, so the means are exact sums.
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> byte(0, 255);
    std::array<std::vector<float>, 6> texels;
    for (int face = 0; face < 6; ++face) {
        texels[face].resize(std::size_t(size) * size * 4);
        for (float& v : texels[face]) v = static_cast<float>(byte(rng)) / 256.0f;
        cube.radiance.upload(face, size, size, GL_RGBA, GL_FLOAT, texels[face].data());
    }
    // Only level 1 (roughness 1 / (levels − 1)), as a near-mirror's probe asks for: its
    // samples read no level below the peak of their pdf.
    Programs programs;
    CubePasses passes;
    const int samples = 16;
    passes.prefilter(cube, programs, samples, 0x3F, 0b11u);
    const float roughness = 1.0f / static_cast<float>(cube.levels - 1);
    const int lowest = static_cast<int>(std::floor(prefilterSamples(roughness, samples / 2, size).lowest_lod));
    ASSERT_GE(lowest, 2) << "the chain is drawn directly from level 0 only from level 2 up";
    const int last = static_cast<int>(std::log2(size));
    for (int level = lowest; level <= last; ++level) {
        const int n = size >> level, block = 1 << level;
        std::vector<float> got(std::size_t(n) * n * 4);
        float worst = 0.0f;
        for (int face = 0; face < 6; ++face) {
            cube.radiance.readFace(face, n, got.data(), got.size() * sizeof(float), level);
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x)
                    for (int c = 0; c < 3; ++c) {
                        double sum = 0.0;
                        for (int by = 0; by < block; ++by)
                            for (int bx = 0; bx < block; ++bx)
                                sum += texels[face][(std::size_t(y * block + by) * size + std::size_t(x * block + bx)) * 4 + c];
                        const float mean = static_cast<float>(sum / (block * block));
                        worst = std::max(worst, std::abs(got[(std::size_t(y) * n + x) * 4 + c] - mean));
                    }
        }
        // One rounding to half floats (2⁻¹¹ relative below 1) per level of the 2×2 chain above.
        EXPECT_LT(worst, 1.5e-3f) << "level " << level << " (" << n << "² texels a face)";
    }
    // The prefiltered level 0 is level 0 itself.
    std::vector<float> sharp(std::size_t(size) * size * 4);
    cube.prefiltered.readFace(2, size, sharp.data(), sharp.size() * sizeof(float));
    EXPECT_EQ(sharp, texels[2]);
}

// Each prefiltered level of `cube`, face by face: levels[level][face] holds its RGBA texels.
std::vector<std::array<std::vector<float>, 6>> prefilteredLevels(const RadianceCube& cube) {
    std::vector<std::array<std::vector<float>, 6>> out(static_cast<std::size_t>(cube.levels));
    for (int level = 1; level < cube.levels; ++level) {
        const int n = std::max(1, cube.size >> level);
        for (int face = 0; face < 6; ++face) {
            std::vector<float>& texels = out[std::size_t(level)][std::size_t(face)];
            texels.resize(std::size_t(n) * n * 4);
            cube.prefiltered.readFace(face, n, texels.data(), texels.size() * sizeof(float), level);
        }
    }
    return out;
}

float largestRed(const std::vector<float>& rgba) {
    float m = 0.0f;
    for (std::size_t i = 0; i < rgba.size(); i += 4) m = std::max(m, rgba[i]);
    return m;
}

// Round robin re-renders one face a frame and prefilters that face alone: the other faces'
// levels stay as they were, though the changed face lies inside their lobes; the face that is
// prefiltered reads its neighbours as they are now.
TEST(CubeMaps, PrefilteringSomeFacesLeavesTheOthersAsTheyWere) {
    test::sharedRenderer();
    const int size = 32;
    RadianceCube cube = makeRadianceCube(size);
    ASSERT_GE(cube.levels, 3);
    const auto fill = [&](int face, float value) {
        const std::vector<float> texels(std::size_t(size) * size * 4, value);
        cube.radiance.upload(face, size, size, GL_RGBA, GL_FLOAT, texels.data());
    };
    const unsigned all_levels = (1u << cube.levels) - 1u;
    Programs programs;
    CubePasses passes;
    // A uniform environment prefilters to itself: the weights are normalised (Σ n·l).
    for (int face = 0; face < 6; ++face) fill(face, 0.25f);
    passes.prefilter(cube, programs, 16, 0x3F, all_levels);
    const auto before = prefilteredLevels(cube);
    for (int level = 1; level < cube.levels; ++level)
        for (int face = 0; face < 6; ++face) {
            const std::vector<float>& rgba = before[std::size_t(level)][std::size_t(face)];
            for (std::size_t i = 0; i < rgba.size(); ++i)
                if (i % 4 != 3) ASSERT_NEAR(rgba[i], 0.25f, 1e-3f) << "level " << level << ", face " << face;
        }

    // +X brightens and is prefiltered alone.
    fill(0, 1.0f);
    passes.prefilter(cube, programs, 16, 1u << 0, all_levels);
    const auto after_x = prefilteredLevels(cube);
    for (int level = 1; level < cube.levels; ++level) {
        EXPECT_GT(largestRed(after_x[std::size_t(level)][0]), 0.5f) << "+X follows its new texels, level " << level;
        for (int face = 1; face < 6; ++face)
            EXPECT_EQ(after_x[std::size_t(level)][std::size_t(face)], before[std::size_t(level)][std::size_t(face)])
                << "face " << face << " was not asked for, level " << level;
    }
    // +Y, next to +X, is prefiltered alone: its lobes reach into +X's new texels.
    passes.prefilter(cube, programs, 16, 1u << 2, all_levels);
    const auto after_y = prefilteredLevels(cube);
    for (int level = 1; level < cube.levels; ++level) {
        EXPECT_GT(largestRed(after_y[std::size_t(level)][2]), 0.26f) << "+Y reads +X as it is now, level " << level;
        for (int face : {0, 1, 3, 4, 5})
            EXPECT_EQ(after_y[std::size_t(level)][std::size_t(face)], after_x[std::size_t(level)][std::size_t(face)])
                << "face " << face << " was not asked for, level " << level;
    }
}

}  // namespace
}  // namespace speculum
