// The prefilter's samples, computed once per level on the CPU (render/cube_maps.hpp), against
// the GGX importance-sampling formulas worked out by hand for single samples.
#include <gtest/gtest.h>

#include <cmath>

#include "render/cube_maps.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

constexpr float kPi = 3.14159265358979f;

TEST(PrefilterSamples, FollowTheGgxHalfVectorSamplesAndTheirSolidAngles) {
    const float roughness = 0.5f;
    const int count = 16, size = 128;
    const PrefilterSamples s = prefilterSamples(roughness, count, size);
    ASSERT_FALSE(s.samples.empty());
    const float alpha = roughness * roughness, a2 = alpha * alpha;
    const float texel_solid_angle = 4.0f * kPi / (6.0f * size * size);
    // Sample 0 (ξ = (0, 0)): h = n, so l = n, where the pdf peaks at D(n)/4 = 1 / (4π α²).
    const glm::vec4 first = s.samples.front();
    EXPECT_NEAR(first.x, 0.0f, 1e-6f);
    EXPECT_NEAR(first.y, 0.0f, 1e-6f);
    EXPECT_NEAR(first.z, 1.0f, 1e-6f);
    const float peak_lod = 0.5f * std::log2(1.0f / (count * (1.0f / (4.0f * kPi * a2) + 1e-6f)) / texel_solid_angle) + 1.0f;
    EXPECT_NEAR(first.w, peak_lod, 1e-4f);
    EXPECT_NEAR(s.lowest_lod, peak_lod, 1e-4f) << "the peak of the pdf reads the lowest level";
    // Sample 1 (ξ = (1/16, 1/2)): cos²θ = 0.5 / (1 + (α² − 1) / 2) = 1 / (1 + α²), φ = π / 8;
    // l = 2 cos θ h − n.
    const float cos2 = 1.0f / (1.0f + a2), cos_theta = std::sqrt(cos2), sin_theta = std::sqrt(1.0f - cos2);
    const glm::vec3 h(sin_theta * std::cos(kPi / 8.0f), sin_theta * std::sin(kPi / 8.0f), cos_theta);
    const glm::vec3 l = 2.0f * cos_theta * h - glm::vec3(0.0f, 0.0f, 1.0f);
    const glm::vec4 second = s.samples.at(1);
    EXPECT_NEAR(second.x, l.x, 1e-5f);
    EXPECT_NEAR(second.y, l.y, 1e-5f);
    EXPECT_NEAR(second.z, l.z, 1e-5f);
    // Every kept sample is a unit direction above the surface, weighed by its n·l (= z).
    float weights = 0.0f;
    for (const glm::vec4& sample : s.samples) {
        EXPECT_NEAR(glm::length(glm::vec3(sample)), 1.0f, 1e-5f);
        EXPECT_GT(sample.z, 0.0f);
        EXPECT_GE(sample.w, s.lowest_lod);
        weights += sample.z;
    }
    EXPECT_NEAR(s.weight_sum, weights, 1e-5f);
    // Below the horizon (n·l ≤ 0) samples are dropped: at roughness 1 some are.
    EXPECT_LT(prefilterSamples(1.0f, count, size).samples.size(), static_cast<std::size_t>(count));
}

TEST(PrefilterSamples, RefuseMoreThanTheShaderHolds) {
    EXPECT_THROW(prefilterSamples(0.5f, 65, 64), Error);
    EXPECT_THROW(prefilterSamples(0.5f, 0, 64), Error);
}

}  // namespace
}  // namespace speculum
