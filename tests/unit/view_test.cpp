// Views through mirrors: virtual eyes, one- and two-sided mirrors, chains and their clip planes.
#include <gtest/gtest.h>

#include "math/reflection.hpp"
#include "render/view.hpp"

namespace speculum {
namespace {

View camera(glm::vec3 eye, glm::vec3 target) {
    Camera c;
    c.position = eye;
    c.target = target;
    return cameraView(c, 320, 240);
}

const ScreenRect kFull{0, 0, 320, 240};

TEST(ReflectThrough, VirtualEyeIsTheMirroredEye) {
    const View v = camera({0, 2, 5}, {0, 0, 0});
    const Plane floor{{0, 0, 0}, {0, 1, 0}};
    auto r = reflectThrough(v, floor, false, 3, kFull, RenderOptions{});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->level, 1);
    EXPECT_EQ(r->hidden_object, 3);
    EXPECT_NEAR(glm::distance(r->virtual_eye, glm::vec3(0, -2, 5)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::determinant(r->reflection), -1.0f, 1e-5f);
    ASSERT_EQ(r->mirror_planes.size(), 1u);
    // The kept side is the eye's side.
    EXPECT_GT(glm::dot(r->mirror_planes[0], glm::vec4(0, 1, 0, 1)), 0.0f);
    EXPECT_LT(glm::dot(r->mirror_planes[0], glm::vec4(0, -1, 0, 1)), 0.0f);
}

TEST(ReflectThrough, OneSidedMirrorSeenFromBehindReflectsNothing) {
    const View below = camera({0, -2, 5}, {0, 0, 0});
    const Plane floor{{0, 0, 0}, {0, 1, 0}};
    EXPECT_FALSE(reflectThrough(below, floor, false, 0, kFull, RenderOptions{}));
}

TEST(ReflectThrough, TwoSidedMirrorFlipsItsClipPlaneToTheEyeSide) {
    const View below = camera({0, -2, 5}, {0, 0, 0});
    const Plane floor{{0, 0, 0}, {0, 1, 0}};
    auto r = reflectThrough(below, floor, true, 0, kFull, RenderOptions{});
    ASSERT_TRUE(r);
    EXPECT_NEAR(glm::distance(r->virtual_eye, glm::vec3(0, 2, 5)), 0.0f, 1e-5f);
    // Now what lies below the plane is kept and what lies above is clipped.
    EXPECT_GT(glm::dot(r->mirror_planes[0], glm::vec4(0, -1, 0, 1)), 0.0f);
    EXPECT_LT(glm::dot(r->mirror_planes[0], glm::vec4(0, 1, 0, 1)), 0.0f);
}

TEST(ReflectThrough, ClipPlaneSwitchRemovesThePlanes) {
    RenderOptions options;
    options.clip_plane = false;
    auto r = reflectThrough(camera({0, 2, 5}, {0, 0, 0}), {{0, 0, 0}, {0, 1, 0}}, false, 0, kFull, options);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->mirror_planes.empty());
    EXPECT_TRUE(r->clipDistancePlanes().empty());
}

TEST(ReflectThrough, ObliqueModeMovesTheInnermostPlaneIntoTheProjection) {
    RenderOptions options;
    options.clip_mode = ClipMode::Oblique;
    const View v = camera({0, 2, 5}, {0, 0, 0});
    auto r = reflectThrough(v, {{0, 0, 0}, {0, 1, 0}}, false, 0, kFull, options);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->oblique);
    EXPECT_TRUE(r->clipDistancePlanes().empty());
    // A point on the mirror plane is on the near plane of the reflected view.
    const glm::vec4 c = r->worldToClip() * glm::vec4(0.3f, 0.0f, -0.5f, 1.0f);
    EXPECT_NEAR(c.z / c.w, -1.0f, 1e-3f);
    // Below the floor (behind the mirror) it is clipped.
    const glm::vec4 below = r->worldToClip() * glm::vec4(0.3f, -0.5f, -0.5f, 1.0f);
    EXPECT_LT(below.z, -below.w);
}

TEST(ReflectThrough, FacingMirrorsChainTheirReflections) {
    // Two mirrors facing each other along x, at x = -2 (normal +x) and x = 2 (normal -x).
    const Plane left{{-2, 0, 0}, {1, 0, 0}};
    const Plane right{{2, 0, 0}, {-1, 0, 0}};
    const View v = camera({0.5f, 1, 0}, {-2, 1, 0});
    auto first = reflectThrough(v, left, false, 0, kFull, RenderOptions{});
    ASSERT_TRUE(first);
    EXPECT_NEAR(first->virtual_eye.x, -4.5f, 1e-5f);
    auto second = reflectThrough(*first, right, false, 1, kFull, RenderOptions{});
    ASSERT_TRUE(second);
    EXPECT_EQ(second->level, 2);
    // The eye reflected in the left mirror, then that image in the right one: 2·2 − (−4.5) = 8.5.
    EXPECT_NEAR(second->virtual_eye.x, 8.5f, 1e-4f);
    const glm::mat4 chain = reflectionMatrix(left) * reflectionMatrix(right);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(second->reflection[c][r], chain[c][r], 1e-5f);
    // Two clip planes: a world point x is seen at level 2 only if x is in front of the right
    // mirror and R_right·x is in front of the left one.
    ASSERT_EQ(second->mirror_planes.size(), 2u);
    auto kept = [&](glm::vec3 x) {
        for (const glm::vec4& p : second->mirror_planes)
            if (glm::dot(p, glm::vec4(x, 1.0f)) < 0.0f) return false;
        return true;
    };
    EXPECT_TRUE(kept({0, 1, 0}));     // between the mirrors
    EXPECT_FALSE(kept({3, 1, 0}));    // behind the right mirror
    // The outer plane, pulled back: its value at x is the left plane's value at R_right·x.
    const glm::mat4 r_right = reflectionMatrix(right);
    for (glm::vec3 x : {glm::vec3(0.3f, 2, -1), glm::vec3(-1.5f, 0, 4), glm::vec3(1.9f, -3, 0.5f)}) {
        const glm::vec4 image = r_right * glm::vec4(x, 1.0f);
        EXPECT_NEAR(glm::dot(second->mirror_planes[0], glm::vec4(x, 1.0f)),
                    glm::dot(left.equation(), image), 1e-4f);
    }
}

TEST(ReflectThrough, OuterMirrorPlaneIsPulledBackThroughTheInnerMirror) {
    // Mirror A: a wall at x = -2 tilted to face up a little; mirror B: a two-sided floor y = 0.
    // The eye sees B inside A from below the floor (A's virtual eye is below it), so B keeps
    // what lies below the floor, and a world point x shows at level 2 only if its image in B
    // (y mirrored) lies in front of A. Points chosen so that x itself and its image fall on
    // opposite sides of A: testing A's plane on x instead of its image gets every one wrong.
    const Plane a{{-2, 0, 0}, glm::normalize(glm::vec3(1, 0.3f, 0))};
    const Plane b{{0, 0, 0}, {0, 1, 0}};
    const View v = camera({1, 1.5f, 2}, {-2, 0.5f, 0});
    auto first = reflectThrough(v, a, false, 0, kFull, RenderOptions{});
    ASSERT_TRUE(first);
    ASSERT_LT(first->virtual_eye.y, 0.0f);
    auto second = reflectThrough(*first, b, /*two_sided=*/true, 1, kFull, RenderOptions{});
    ASSERT_TRUE(second);
    auto kept = [&](glm::vec3 x) {
        for (const glm::vec4& p : second->mirror_planes)
            if (glm::dot(p, glm::vec4(x, 1.0f)) < 0.0f) return false;
        return true;
    };
    auto in_front_of_a = [&](glm::vec3 x) { return a.signedDistance(x) > 0.0f; };
    for (glm::vec3 x : {glm::vec3(-2.1f, -1, 0), glm::vec3(-1.9f, -1, 0)}) {
        ASSERT_FALSE(in_front_of_a(x));
        ASSERT_TRUE(in_front_of_a({x.x, -x.y, x.z}));
        EXPECT_TRUE(kept(x)) << x.x << "," << x.y;
    }
    EXPECT_FALSE(kept({-2.1f, 1, 0}));   // above the floor: B shows the other side
    EXPECT_FALSE(kept({-2.5f, -0.5f, 0}));  // its image is behind A
}

TEST(CubeFaceView, FacesMatchTheOpenGLFaceSelectionTable) {
    // For each face and a few (sc, tc), the direction through that point of the rendered face
    // (pixel x along s, window y along t) must be the one the table maps to (face, s, t).
    for (int face = 0; face < 6; ++face) {
        const View v = cubeFaceView({1, 2, 3}, face, 64, 0.1f, 10.0f);
        const glm::mat4 inv = glm::inverse(v.projection * v.view);
        for (glm::vec2 c : {glm::vec2(0, 0), glm::vec2(0.5f, -0.25f), glm::vec2(-0.7f, 0.6f)}) {
            glm::vec4 far_point = inv * glm::vec4(c, 1.0f, 1.0f);
            const glm::vec3 d = glm::normalize(glm::vec3(far_point) / far_point.w - glm::vec3(1, 2, 3));
            // The table: major axis, then sc and tc of that face.
            const glm::vec3 a = glm::abs(d);
            const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
            const int expected_face = axis * 2 + (d[axis] < 0 ? 1 : 0);
            const float ma = a[axis];
            const glm::vec2 sc_tc[6] = {{-d.z, -d.y}, {d.z, -d.y}, {d.x, d.z}, {d.x, -d.z}, {d.x, -d.y}, {-d.x, -d.y}};
            EXPECT_EQ(expected_face, face);
            EXPECT_NEAR(sc_tc[face].x / ma, c.x, 1e-4f) << "face " << face;
            EXPECT_NEAR(sc_tc[face].y / ma, c.y, 1e-4f) << "face " << face;
        }
    }
}

TEST(MirrorScreenRect, CoversTheProjectedMirror) {
    const View v = camera({0, 0, 4}, {0, 0, 0});
    // A 2×2 quad at the origin, two triangles.
    const std::vector<glm::vec3> tris = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    const ScreenRect r = mirrorScreenRect(tris, v);
    // Half-height of the view at distance 4 with a 50° fov: 4·tan 25° = 1.865; quad covers 1/1.865.
    const float frac = 1.0f / (4.0f * std::tan(glm::radians(25.0f)));
    EXPECT_NEAR(r.y1 - r.y0, 240.0f * frac, 2.0f);
    EXPECT_NEAR((r.x0 + r.x1) / 2.0f, 160.0f, 1.0f);
}

}  // namespace
}  // namespace speculum
