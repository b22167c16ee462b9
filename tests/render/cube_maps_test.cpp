// The radiance cube's mip chain as the prefilter rebuilds it (render/cube_maps.hpp): from the
// lowest level its samples read, each texel the mean of the level-0 block under it, checked
// against those means computed here from the uploaded texels, and drawn again only for the
// faces that changed; and the faces a prefilter of some faces changes (round robin's), checked
// against a uniform environment, which prefilters to itself.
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

// Level 0 of every face: random k / 256 per channel, exact in half floats, so the chain's means
// are exact sums.
using FaceTexels = std::array<std::vector<float>, 6>;
void uploadRandomFace(RadianceCube& cube, FaceTexels& texels, int face, std::mt19937& rng) {
    std::uniform_int_distribution<int> byte(0, 255);
    texels[face].resize(std::size_t(cube.size) * cube.size * 4);
    for (float& v : texels[face]) v = static_cast<float>(byte(rng)) / 256.0f;
    cube.radiance.upload(face, cube.size, cube.size, GL_RGBA, GL_FLOAT, texels[face].data());
}

// The largest difference between `face`'s radiance `level` and the means of the level-0 blocks
// under its texels, computed here from the texels uploaded.
float chainError(const RadianceCube& cube, const FaceTexels& texels, int face, int level) {
    const int size = cube.size, n = size >> level, block = 1 << level;
    std::vector<float> got(std::size_t(n) * n * 4);
    cube.radiance.readFace(face, n, got.data(), got.size() * sizeof(float), level);
    float worst = 0.0f;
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
    return worst;
}

// One rounding to half floats (2⁻¹¹ relative below 1) per level of the 2×2 chain above.
constexpr float kChainTolerance = 1.5e-3f;

// A radiance cube whose faces hold random texels, and the passes that prefilter it.
class CubeMapChain : public ::testing::Test {
protected:
    static constexpr int kSize = 64;
    void SetUp() override {
        test::sharedRenderer();  // its context is current on this thread
        cube = makeRadianceCube(kSize);
        for (int face = 0; face < 6; ++face) uploadRandomFace(cube, texels, face, rng);
    }
    std::mt19937 rng{7};
    RadianceCube cube;
    FaceTexels texels;
    Programs programs;
    CubePasses passes;
};

TEST_F(CubeMapChain, TheMipChainFromTheLowestLevelReadIsTheMeanOfEachLevelZeroBlock) {
    const int size = kSize;
    ASSERT_GE(cube.levels, 3);
    // Only level 1 (roughness 1 / (levels − 1)), as a near-mirror's probe asks for: its
    // samples read no level below the peak of their pdf.
    const int samples = 16;
    passes.prefilter(cube, programs, samples, 0x3F, 0b11u);
    // The chain must reach down to the lowest level level 1's samples read (their pdf's peak).
    const float roughness = 1.0f / static_cast<float>(cube.levels - 1);
    const float lowest_lod = prefilterSamples(roughness, samples / 2, size).lowest_lod;
    const int lowest = cube.chain_from;
    ASSERT_LE(lowest, static_cast<int>(std::floor(lowest_lod))) << "lowest lod read " << lowest_lod;
    ASSERT_GE(lowest, 2) << "the chain is drawn directly from level 0 only from level 2 up";
    const int last = static_cast<int>(std::log2(size));
    for (int level = lowest; level <= last; ++level) {
        float worst = 0.0f;
        for (int face = 0; face < 6; ++face) worst = std::max(worst, chainError(cube, texels, face, level));
        EXPECT_LT(worst, kChainTolerance) << "level " << level << " (" << (size >> level) << "² texels a face)";
    }
    // The prefiltered level 0 is level 0 itself.
    std::vector<float> sharp(std::size_t(size) * size * 4);
    cube.prefiltered.readFace(2, size, sharp.data(), sharp.size() * sizeof(float));
    EXPECT_EQ(sharp, texels[2]);
}

// Round robin writes one face's level 0 a frame: only the faces written since the chain was
// last drawn are drawn again, since no tap of the chain crosses a face's edge, while the chain
// starts at the level it started at; asked to start lower, the chain is drawn whole.
TEST_F(CubeMapChain, OnlyTheFacesWrittenSinceTheChainAreDrawnAgainUnlessItStartsLower) {
    ASSERT_GE(cube.levels, 4);
    const int samples = 16, last = static_cast<int>(std::log2(kSize)), roughest = cube.levels - 1;
    const auto chain_follows = [&](const FaceTexels& expected, int face, int from) {
        for (int level = from; level <= last; ++level)
            EXPECT_LT(chainError(cube, expected, face, level), kChainTolerance) << "face " << face << ", level " << level;
    };

    // The roughest level alone first: its chain starts high.
    passes.prefilter(cube, programs, samples, 0x3F, 1u | 1u << roughest);
    const int rough_from = cube.chain_from;
    for (int face = 0; face < 6; ++face) chain_follows(texels, face, rough_from);

    // Face 2 changes and level 1 is asked for, whose chain starts lower: every face's is drawn
    // from there, face 4's too, though only face 2 changed.
    uploadRandomFace(cube, texels, 2, rng);
    passes.prefilter(cube, programs, samples, 1u << 2, 0b11u, /*changed=*/1u << 2);
    const int sharp_from = cube.chain_from;
    ASSERT_LT(sharp_from, rough_from) << "level 1 reads lower in the chain than the roughest level";
    ASSERT_GE(sharp_from, 2);
    for (int face = 0; face < 6; ++face) chain_follows(texels, face, sharp_from);

    // Face 2 changes again and the chain starts where it did: face 2's follows. Face 3 is
    // written too but not said to have changed, so its chain stays as it was, which shows that
    // only face 2's was drawn.
    uploadRandomFace(cube, texels, 2, rng);
    const FaceTexels said = texels;
    uploadRandomFace(cube, texels, 3, rng);
    passes.prefilter(cube, programs, samples, 1u << 2, 0b11u, /*changed=*/1u << 2);
    chain_follows(texels, 2, sharp_from);
    chain_follows(said, 3, sharp_from);
    for (int level = sharp_from; level < last; ++level)  // the 1×1 mean of random texels moves little
        EXPECT_GT(chainError(cube, texels, 3, level), kChainTolerance) << "face 3 was not drawn, level " << level;

    // Face 3 is written and said to be, by a prefilter of level 0 alone (a mirror's, which needs
    // no chain); a later prefilter that needs the chain, of other faces, draws face 3's.
    uploadRandomFace(cube, texels, 3, rng);
    passes.prefilter(cube, programs, samples, 1u << 3, 1u, /*changed=*/1u << 3);
    passes.prefilter(cube, programs, samples, 1u << 2, 0b11u, /*changed=*/0u);
    for (int face = 0; face < 6; ++face) chain_follows(texels, face, sharp_from);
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
