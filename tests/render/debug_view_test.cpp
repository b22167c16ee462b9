// render.debug_view = "stencil_levels": each reflection level's false colour blended over the
// image where the stencil holds that level, level 0 untouched. Expected colours come from the
// blend (weight · colour + (1 − weight) · the image without the debug view).
#include <nlohmann/json.hpp>

#include "render/debug_pass.hpp"
#include "render/display.hpp"
#include "render_fixture.hpp"

namespace speculum::test {
namespace {

using nlohmann::json;

constexpr int kW = 200, kH = 150;

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

json unlit(glm::vec3 c) { return {{"color", {c.r, c.g, c.b}}, {"unlit", true}}; }

// Two black mirrors facing each other across x (reflectivity 0.8), a red ball between them, the
// camera looking at the left one, a grey background (planar_mirror_test.cpp's nest, lit up).
json facingMirrors() {
    json s = {{"camera", {{"position", {1.8, 0.3, 2.5}}, {"target", {-2, 0, 0}}, {"fov_y", 50}, {"near", 0.1}, {"far", 100}}},
              {"environment", {{"color", {0.2, 0.2, 0.2}}}},
              {"lights", json::array()},
              {"objects", json::array()},
              {"render", {{"msaa", 1}}}};
    for (const auto& [name, x, turn] : {std::tuple{"left", -2.0f, 90.0f}, std::tuple{"right", 2.0f, -90.0f}})
        s["objects"].push_back({{"name", name}, {"shape", "quad"}, {"size", {6, 3}},
                                {"transform", {{"translate", vec({x, 0, 0})}, {"rotate", vec({0, turn, 0})}}},
                                {"material", unlit({0, 0, 0})},
                                {"mirror", {{"reflectivity", 0.8}}}});
    s["objects"].push_back({{"name", "ball"}, {"shape", "sphere"}, {"radius", 0.25},
                            {"transform", {{"translate", {0.5, 0, 0}}}}, {"material", unlit({0.5, 0, 0})}});
    return s;
}

// The overlay is blended in radiance, like everything before the display transform.
glm::vec3 blended(glm::vec3 color, glm::u8vec4 under) {
    const glm::vec3 radiance = kDebugOverlayWeight * fromDisplay(color) +
                               (1.0f - kDebugOverlayWeight) * fromDisplay(glm::vec3(under) / 255.0f);
    return 255.0f * toDisplay(radiance);
}

TEST(DebugView, StencilLevelsColourEachImageOfTheNestAtItsLevel) {
    // Image k of the ball (at x below) lies k reflections deep. With max_depth = k it is the
    // deepest level drawn there, so the stencil there holds k.
    const float image_x[] = {-4.5f, -7.5f, -12.5f};
    const std::string text = facingMirrors().dump();
    for (int depth = 1; depth <= 3; ++depth) {
        const std::string max_depth = "render.max_depth=" + std::to_string(depth);
        const Scene plain_scene = parse(text, {max_depth});
        const Image plain = render(plain_scene, kW, kH);
        const Image debug = render(text, kW, kH, {max_depth, "render.debug_view=\"stencil_levels\""});
        const glm::vec2 at = project(plain_scene.camera, kW, kH, {image_x[depth - 1], 0, 0});
        const glm::u8vec4 under = pixelAt(plain, at);
        ASSERT_GT(int(under.r), 40) << "image " << depth << " of the ball must be visible without the debug view";
        const glm::vec3 expected = blended(stencilLevelColor(depth), under);
        const glm::u8vec4 got = pixelAt(debug, at);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(float(got[c]), expected[c], 3.0f) << "max_depth " << depth << ", channel " << c;
        // The other levels' colours are not there.
        for (int other = 1; other <= 3; ++other) {
            if (other == depth) continue;
            const glm::vec3 wrong = blended(stencilLevelColor(other), under);
            EXPECT_GT(glm::length(glm::vec3(got) - wrong), 20.0f) << "level " << other << " at image " << depth;
        }

        // Above the left mirror, outside every mirror: level 0, untouched.
        const glm::vec2 outside = project(plain_scene.camera, kW, kH, {-2.0f, 1.9f, 0.0f});
        ASSERT_TRUE(outside.x >= 0 && outside.x < kW && outside.y >= 0 && outside.y < kH);
        EXPECT_EQ(pixelAt(debug, outside), pixelAt(plain, outside));
        EXPECT_EQ(pixelAt(debug, {2.0f, 2.0f}), pixelAt(plain, {2.0f, 2.0f}));
    }
}

TEST(DebugView, StencilLevelsLeaveAnObjectInFrontOfAMirrorAtLevelZero) {
    // A green ball between the camera and the left mirror's centre covers part of the mirror: it
    // shows no reflection there, so the overlay must leave it as it is, while the mirror around
    // it shows level 1. Marking the mirror before the ball was drawn coloured the ball too.
    json s = facingMirrors();
    const glm::vec3 eye{1.8f, 0.3f, 2.5f}, mirror_centre{-2.0f, 0.0f, 0.0f};
    const glm::vec3 blocker = eye + 0.3f * (mirror_centre - eye);
    s["objects"].push_back({{"name", "blocker"}, {"shape", "sphere"}, {"radius", 0.2},
                            {"transform", {{"translate", vec(blocker)}}}, {"material", unlit({0, 0.5f, 0})}});
    const std::string text = s.dump();
    const Scene plain_scene = parse(text, {"render.max_depth=1"});
    const Image plain = render(plain_scene, kW, kH);
    const Image debug = render(text, kW, kH, {"render.max_depth=1", "render.debug_view=\"stencil_levels\""});
    const glm::vec2 at = project(plain_scene.camera, kW, kH, blocker);
    const glm::u8vec4 ball = pixelAt(plain, at);
    ASSERT_GT(int(ball.g), 100) << "the ball must be seen there";
    ASSERT_LT(int(ball.r), 20);
    EXPECT_EQ(pixelAt(debug, at), ball);
    // Beside it on the mirror, 12° off the ball's centre as the eye sees it (the ball spans 8.4°).
    const glm::vec2 beside = project(plain_scene.camera, kW, kH, mirror_centre + glm::vec3(0, 0, 1));
    const glm::vec3 expected = blended(stencilLevelColor(1), pixelAt(plain, beside));
    const glm::u8vec4 got = pixelAt(debug, beside);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(float(got[c]), expected[c], 3.0f) << "channel " << c;
}

TEST(DebugView, StencilLevelsLeaveNothingForLaterFrames) {
    // The debug view leaves each mirror's level in the stencil at the end of its frame; the next
    // frame must start from a cleared stencil. Seen from elsewhere, leftover levels would hide
    // parts of the next image, so compare a moved view after a debug frame with the same moved
    // view after a plain one.
    json moved_scene = facingMirrors();
    moved_scene["camera"]["position"] = {0.6, -0.4, 2.8};
    const std::string text = facingMirrors().dump(), moved = moved_scene.dump();
    render(text, kW, kH, {"render.debug_view=\"stencil_levels\""});
    const Image after_debug = render(moved, kW, kH);
    render(text, kW, kH);
    const Image after_plain = render(moved, kW, kH);
    EXPECT_EQ(after_debug.rgba, after_plain.rgba);
}

TEST(DebugView, ReflectedFrustaRunThroughTheMirrorsCorners) {
    // A floor mirror seen from above: the reflected camera's frustum is the camera frustum
    // through the mirror's screen rectangle, reflected. An edge of it runs from the reflected
    // eye through the point where the camera's ray through a rectangle corner meets the floor,
    // and on into the room, where it is drawn in level 1's colour.
    json s = {{"camera", {{"position", {0.3, 1.6, 3.0}}, {"target", {0, 0, 0}}}},
              {"environment", {{"color", {0, 0, 0}}}},
              {"objects", {{{"name", "floor"}, {"shape", "quad"}, {"size", {2.0, 2.0}},
                            {"transform", {{"rotate", {-90, 0, 0}}}},
                            {"material", {{"color", {0, 0, 0}}, {"unlit", true}}}, {"mirror", json::object()}}}},
              {"render", {{"msaa", 1}, {"debug_view", "reflected_frusta"}}}};
    const Scene scene = parse(s.dump());
    const Image img = render(scene, kW, kH);
    // The mirror's screen rectangle, from its projected corners (pixel centres, y down).
    glm::vec2 lo{1e9f}, hi{-1e9f};
    for (glm::vec3 c : {glm::vec3(-1, 0, -1), glm::vec3(1, 0, -1), glm::vec3(1, 0, 1), glm::vec3(-1, 0, 1)}) {
        const glm::vec2 p = project(scene.camera, kW, kH, c);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 eye = scene.camera.position;
    const glm::vec3 reflected_eye{eye.x, -eye.y, eye.z};
    const glm::vec3 green = glm::vec3(stencilLevelColor(1)) * 255.0f;
    int found = 0, looked = 0;
    // The two upper corners of the rectangle (far side of the floor): their edges rise into view.
    for (glm::vec2 corner : {glm::vec2(std::floor(lo.x), std::floor(lo.y)), glm::vec2(std::ceil(hi.x), std::floor(lo.y))}) {
        const Ray ray = pixelRay(scene.camera, kW, kH, int(corner.x), int(corner.y));
        const float t = -ray.origin.y / ray.direction.y;
        const glm::vec3 hit = ray.origin + t * ray.direction;
        const glm::vec3 along = glm::normalize(hit - reflected_eye);
        for (float d : {0.3f, 0.6f, 0.9f}) {
            const glm::vec2 at = project(scene.camera, kW, kH, hit + d * along);
            if (at.x < 1 || at.y < 1 || at.x > kW - 2 || at.y > kH - 2) continue;
            ++looked;
            bool near_line = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const glm::u8vec4 px = pixelAt(img, at + glm::vec2(dx, dy));
                    if (glm::length(glm::vec3(px) - green) < 40.0f) near_line = true;
                }
            found += near_line ? 1 : 0;
        }
    }
    ASSERT_GE(looked, 3);
    EXPECT_EQ(found, looked);
    // Nothing is drawn when the view is off.
    const Image plain = render(s.dump(), kW, kH, {"render.debug_view=\"none\""});
    EXPECT_EQ(findColor(plain, glm::u8vec3(green), 40).count, 0);
}

TEST(DebugView, WithoutTheStencilNothingIsColoured) {
    const std::string text = facingMirrors().dump();
    const Image plain = render(text, kW, kH, {"render.stencil=false"});
    const Image debug = render(text, kW, kH, {"render.stencil=false", "render.debug_view=\"stencil_levels\""});
    EXPECT_EQ(plain.rgba, debug.rgba);
}

}  // namespace
}  // namespace speculum::test
