// Oblique near-plane clipping, sub-rectangle frusta, screen bounds and culling.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "math/projection.hpp"

namespace speculum {
namespace {

glm::vec3 ndc(const glm::mat4& p, glm::vec3 view_point) {
    const glm::vec4 c = p * glm::vec4(view_point, 1.0f);
    return glm::vec3(c) / c.w;
}

TEST(ObliqueProjection, MirrorPlaneBecomesTheNearPlane) {
    const glm::mat4 p = glm::perspective(glm::radians(60.0f), 1.5f, 0.1f, 100.0f);
    // A tilted plane 3 units ahead, its kept side away from the camera (camera on the negative side).
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
    const glm::vec3 on_plane{0.2f, 0.1f, -3.0f};
    const glm::vec4 c{n, -glm::dot(n, on_plane)};
    ASSERT_LT(c.w, 0.0f);
    const glm::mat4 o = obliqueProjection(p, c);

    // Points on the plane land on NDC z = -1.
    const glm::vec3 u = glm::normalize(glm::cross(n, glm::vec3(0, 1, 0)));
    const glm::vec3 v = glm::cross(n, u);
    for (glm::vec3 q : {on_plane, on_plane + 0.5f * u, on_plane - 0.7f * v + 0.2f * u})
        EXPECT_NEAR(ndc(o, q).z, -1.0f, 1e-3f);
    // In front of the plane (beyond it): inside the depth range; behind it: clipped.
    EXPECT_GT(ndc(o, on_plane + 0.5f * n).z, -1.0f);
    EXPECT_LT(ndc(o, on_plane + 0.5f * n).z, 1.0f);
    EXPECT_LT(ndc(o, on_plane - 0.5f * n).z, -1.0f);
    // x and y are those of the ordinary projection.
    const glm::vec3 q = on_plane + 2.0f * n;
    EXPECT_NEAR(ndc(o, q).x, ndc(p, q).x, 1e-5f);
    EXPECT_NEAR(ndc(o, q).y, ndc(p, q).y, 1e-5f);
}

TEST(SubRectProjection, RectangleCornersMapToClipBounds) {
    const glm::mat4 p = glm::perspective(glm::radians(50.0f), 2.0f, 0.1f, 10.0f);
    const ScreenRect rect{100, 50, 300, 150};
    const glm::mat4 narrow = subRectProjection(rect, 400, 200) * p;
    // A view-space point that projects to pixel (100, 50) of the full view maps to (-1, -1).
    // Full-view NDC of pixel (100, 50) is (-0.5, -0.5); find a view point there at depth 5.
    const glm::vec4 target_ndc{-0.5f, -0.5f, 0.0f, 1.0f};
    glm::vec4 view = glm::inverse(p) * target_ndc;
    view /= view.w;
    const glm::vec4 c = narrow * view;
    EXPECT_NEAR(c.x / c.w, -1.0f, 1e-4f);
    EXPECT_NEAR(c.y / c.w, -1.0f, 1e-4f);
    // Pixel (300, 150) → full NDC (0.5, 0.5) → (1, 1).
    glm::vec4 view2 = glm::inverse(p) * glm::vec4(0.5f, 0.5f, 0.3f, 1.0f);
    view2 /= view2.w;
    const glm::vec4 c2 = narrow * view2;
    EXPECT_NEAR(c2.x / c2.w, 1.0f, 1e-4f);
    EXPECT_NEAR(c2.y / c2.w, 1.0f, 1e-4f);
}

TEST(ProjectedBounds, QuadInFrontOfTheCamera) {
    // A 2×2 quad at z = -2 with a 90° square frustum covers the middle half of the viewport.
    const glm::mat4 vp = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 10.0f);
    const glm::vec3 quad[] = {{-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2}};
    const ScreenRect r = projectedBounds(quad, 4, vp, 200, 200);
    EXPECT_EQ(r, (ScreenRect{50, 50, 150, 150}));
}

TEST(ProjectedBounds, PolygonCrossingTheEyePlaneIsClippedNotInverted) {
    // A floor quad reaching behind the camera: its visible part must still be found.
    const glm::mat4 vp = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 10.0f);
    const glm::vec3 floor[] = {{-1, -1, 1}, {1, -1, 1}, {1, -1, -3}, {-1, -1, -3}};
    const ScreenRect r = projectedBounds(floor, 4, vp, 200, 200);
    EXPECT_FALSE(r.empty());
    EXPECT_EQ(r.y0, 0);       // reaches the bottom edge (it passes under the camera)
    EXPECT_LT(r.y1, 100);     // stays below the horizon
    EXPECT_EQ(projectedBounds(floor, 0, vp, 200, 200), ScreenRect{});
    const glm::vec3 behind[] = {{-1, -1, 1}, {1, -1, 1}, {1, 1, 2}};
    EXPECT_TRUE(projectedBounds(behind, 3, vp, 200, 200).empty());
}

TEST(ScreenRect, UniteHoldsBothAndAnEmptyOneAddsNothing) {
    const ScreenRect a{2, 3, 10, 8}, b{5, 1, 12, 6};
    EXPECT_EQ(a.unite(b), (ScreenRect{2, 1, 12, 8}));
    EXPECT_EQ(b.unite(a), (ScreenRect{2, 1, 12, 8}));
    // Empty rectangles, wherever their corners lie, leave the other as it is.
    const ScreenRect none{}, inverted{50, 50, 40, 60};
    EXPECT_EQ(a.unite(none), a);
    EXPECT_EQ(none.unite(a), a);
    EXPECT_EQ(a.unite(inverted), a);
    EXPECT_EQ(inverted.unite(a), a);
    EXPECT_TRUE(none.unite(inverted).empty());
}

TEST(FrustumCulling, BoxesInsideAndOutside) {
    const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 50.0f) *
                         glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    const Frustum f = frustumPlanes(vp);
    const Aabb unit{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}};
    EXPECT_TRUE(boxMayBeVisible(unit, glm::mat4(1.0f), f.data(), 6));
    EXPECT_FALSE(boxMayBeVisible(unit, glm::translate(glm::mat4(1.0f), {20, 0, 0}), f.data(), 6));
    EXPECT_FALSE(boxMayBeVisible(unit, glm::translate(glm::mat4(1.0f), {0, 0, 10}), f.data(), 6));  // behind
    EXPECT_FALSE(boxMayBeVisible(unit, glm::translate(glm::mat4(1.0f), {0, 0, -60}), f.data(), 6));  // past far
    // Straddling the left plane: may be visible.
    EXPECT_TRUE(boxMayBeVisible(unit, glm::translate(glm::mat4(1.0f), {-2.9f, 0, 0}), f.data(), 6));
    EXPECT_FALSE(boxMayBeVisible(Aabb{}, glm::mat4(1.0f), f.data(), 6));
}

}  // namespace
}  // namespace speculum
