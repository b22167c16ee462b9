// The shadow casters' projections against geometry: what must be in each map is in it.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "render/shadow_maps.hpp"

namespace speculum {
namespace {

Aabb box(glm::vec3 lo, glm::vec3 hi) {
    Aabb b;
    b.extend(lo);
    b.extend(hi);
    return b;
}

glm::vec3 clipOf(const glm::mat4& m, glm::vec3 p) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
}

// A directional light's map holds the whole box, and only just: each axis of the map's clip
// space is reached by some corner (the fit is tight to within its margin).
TEST(ShadowCaster, DirectionalMapFitsTheBoxTightly) {
    const Aabb b = box({-3, 0, -2}, {4, 2.5f, 5});
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::normalize(glm::vec3(0.4f, -1.0f, -0.3f));
    const std::optional<ShadowCaster> c = shadowCaster(light, b, 1024);
    ASSERT_TRUE(c.has_value());
    ASSERT_EQ(c->views.size(), 1u);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 p{k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z};
        const glm::vec3 q = clipOf(c->shadow_from_world, p);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GE(lo[axis], -1.0f);
        EXPECT_LE(hi[axis], 1.0f);
        EXPECT_LT(lo[axis], -0.99f);
        EXPECT_GT(hi[axis], 0.99f);
    }
    // Depth grows along the light's direction.
    const glm::vec3 centre = 0.5f * (b.min + b.max);
    EXPECT_LT(clipOf(c->shadow_from_world, centre).z, clipOf(c->shadow_from_world, centre + 0.5f * light.direction).z);
}

// A spot light's map covers its cone: a point on the outer cone's edge lands inside the map.
TEST(ShadowCaster, SpotMapCoversTheOuterCone) {
    Light light;
    light.type = LightType::Spot;
    light.position = {0, 3, 0};
    light.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
    light.outer_cone_deg = 35.0f;
    const std::optional<ShadowCaster> c = shadowCaster(light, box({-5, 0, -5}, {5, 1, 5}), 1024);
    ASSERT_TRUE(c.has_value());
    ASSERT_FALSE(c->cube);
    const glm::vec3 side = glm::normalize(glm::cross(light.direction, glm::vec3(1, 0, 0)));
    for (int k = 0; k < 16; ++k) {
        const float a = glm::radians(22.5f * float(k));
        const glm::vec3 across = std::cos(a) * side + std::sin(a) * glm::cross(light.direction, side);
        const float t = glm::radians(light.outer_cone_deg);
        const glm::vec3 edge = light.position + 2.0f * (std::cos(t) * light.direction + std::sin(t) * across);
        const glm::vec3 q = clipOf(c->shadow_from_world, edge);
        EXPECT_LE(std::abs(q.x), 1.0f);
        EXPECT_LE(std::abs(q.y), 1.0f);
    }
}

// Point lights and spots wider than a map can hold get six cube faces reaching the far corner.
TEST(ShadowCaster, PointLightsAndWideSpotsGetCubesReachingTheFarthestCorner) {
    const Aabb b = box({-2, 0, -2}, {2, 2, 2});
    Light point;
    point.position = {1, 1.5f, 0};
    const std::optional<ShadowCaster> c = shadowCaster(point, b, 1024);
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(c->cube);
    EXPECT_EQ(c->views.size(), 6u);
    EXPECT_GE(c->far, glm::length(glm::vec3(-2, 0, -2) - point.position));
    EXPECT_EQ(c->views[0].width, 512);

    Light spot = point;
    spot.type = LightType::Spot;
    spot.outer_cone_deg = kWidestSpotMapDeg + 5.0f;
    EXPECT_TRUE(shadowCaster(spot, b, 1024)->cube);
    spot.range = 1.0f;  // the range ends the light before the box's far corner
    EXPECT_NEAR(shadowCaster(spot, b, 1024)->far, 1.01f, 1e-4f);
    EXPECT_FALSE(shadowCaster(point, Aabb{}, 1024).has_value());
}

}  // namespace
}  // namespace speculum
