// The reflection matrix: the closed form against the textbook construction, and its properties.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "math/reflection.hpp"

namespace speculum {
namespace {

void expectNear(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
}

// Planes in general position, plus the axis-aligned and near-degenerate cases of rotationOntoZ.
std::vector<Plane> testPlanes() {
    return {
        {{0, 0, 0}, {0, 1, 0}},
        {{0, 0, 0}, {0, 0, 1}},
        {{0, 0, 0}, {0, 0, -1}},
        {{1, 2, 3}, glm::normalize(glm::vec3(1, 1, 1))},
        {{-2.5f, 0.3f, 7}, glm::normalize(glm::vec3(0.2f, -0.9f, 0.4f))},
        {{0.1f, -4, 2}, glm::normalize(glm::vec3(-1, 0, 1e-4f))},
        {{3, 3, 3}, glm::normalize(glm::vec3(1e-6f, 1e-6f, -1))},
    };
}

TEST(Reflection, ClosedFormMatchesTextbookConstruction) {
    for (const Plane& p : testPlanes()) expectNear(reflectionMatrix(p), reflectionMatrixTextbook(p), 2e-5f);
}

TEST(Reflection, IsAnInvolution) {
    for (const Plane& p : testPlanes()) {
        const glm::mat4 r = reflectionMatrix(p);
        expectNear(r * r, glm::mat4(1.0f), 2e-5f);
    }
}

TEST(Reflection, DeterminantIsMinusOne) {
    for (const Plane& p : testPlanes()) EXPECT_NEAR(glm::determinant(reflectionMatrix(p)), -1.0f, 1e-5f);
}

TEST(Reflection, PointsOnThePlaneStayFixed) {
    for (const Plane& p : testPlanes()) {
        const glm::mat4 r = reflectionMatrix(p);
        // Two directions inside the plane.
        const glm::vec3 a = glm::normalize(glm::cross(p.normal, std::abs(p.normal.x) < 0.9f ? glm::vec3(1, 0, 0)
                                                                                          : glm::vec3(0, 1, 0)));
        const glm::vec3 b = glm::cross(p.normal, a);
        for (glm::vec3 q : {p.point, p.point + 2.0f * a, p.point - 3.0f * b + 0.5f * a}) {
            const glm::vec3 image = glm::vec3(r * glm::vec4(q, 1.0f));
            EXPECT_NEAR(glm::distance(image, q), 0.0f, 1e-4f);
        }
    }
}

TEST(Reflection, NormalMapsToMinusNormal) {
    for (const Plane& p : testPlanes()) {
        const glm::vec3 n = glm::mat3(reflectionMatrix(p)) * p.normal;
        EXPECT_NEAR(glm::distance(n, -p.normal), 0.0f, 1e-5f);
    }
}

TEST(Reflection, PointMovesToTheMirroredDistance) {
    // A point at distance d in front lands at distance d behind, on the same normal line: built
    // as foot + d·n with its foot off the plane's point, it must land on foot − d·n.
    const Plane p{{1, 2, 3}, glm::normalize(glm::vec3(1, -2, 0.5f))};
    const glm::vec3 offset{0.3f, 0.1f, 0.0f};
    const glm::vec3 foot = p.point + offset - glm::dot(offset, p.normal) * p.normal;  // on the plane
    ASSERT_NEAR(p.signedDistance(foot), 0.0f, 1e-6f);
    ASSERT_GT(glm::distance(foot, p.point), 0.1f);
    const float d = 1.75f;
    const glm::vec3 q = foot + d * p.normal;
    ASSERT_NEAR(p.signedDistance(q), d, 1e-5f);
    const glm::vec3 image = glm::vec3(reflectionMatrix(p) * glm::vec4(q, 1.0f));
    EXPECT_NEAR(p.signedDistance(image), -d, 1e-5f);
    EXPECT_NEAR(glm::distance(image, foot - d * p.normal), 0.0f, 1e-5f);
}

TEST(Reflection, FloorMirrorFlipsHeight) {
    // The floor y = 0.5: (x, y, z) ↦ (x, 1 − y, z), worked by hand.
    const glm::mat4 r = reflectionMatrix({{7, 0.5f, -3}, {0, 1, 0}});
    const glm::vec3 image = glm::vec3(r * glm::vec4(2, 3, 4, 1));
    EXPECT_NEAR(image.x, 2.0f, 1e-6f);
    EXPECT_NEAR(image.y, -2.0f, 1e-6f);
    EXPECT_NEAR(image.z, 4.0f, 1e-6f);
}

TEST(Reflection, RotationOntoZTakesNormalToZ) {
    for (const Plane& p : testPlanes()) {
        const glm::vec3 z = rotationOntoZ(p.normal) * p.normal;
        EXPECT_NEAR(glm::distance(z, glm::vec3(0, 0, 1)), 0.0f, 1e-5f);
    }
}

}  // namespace
}  // namespace speculum
