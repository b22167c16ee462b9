// render.debug_view = "stencil_levels": each reflection level's false colour blended over the
// image where the stencil holds that level, level 0 untouched. Expected colours come from the
// blend (weight · colour + (1 − weight) · the image without the debug view).
#include <nlohmann/json.hpp>

#include "render/debug_pass.hpp"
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
                            {"transform", {{"translate", {0.5, 0, 0}}}}, {"material", unlit({1, 0, 0})}});
    return s;
}

glm::vec3 blended(glm::vec3 color, glm::u8vec4 under) {
    return kDebugOverlayWeight * 255.0f * color + (1.0f - kDebugOverlayWeight) * glm::vec3(under);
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

TEST(DebugView, StencilLevelsDoNotChangeProbesOrLaterFrames) {
    // The surface pass keeps the level only while the debug view is on: the next frame without
    // it is the plain image again.
    const std::string text = facingMirrors().dump();
    const Image before = render(text, kW, kH);
    render(text, kW, kH, {"render.debug_view=\"stencil_levels\""});
    const Image after = render(text, kW, kH);
    EXPECT_EQ(before.rgba, after.rgba);
}

TEST(DebugView, WithoutTheStencilNothingIsColoured) {
    const std::string text = facingMirrors().dump();
    const Image plain = render(text, kW, kH, {"render.stencil=false"});
    const Image debug = render(text, kW, kH, {"render.stencil=false", "render.debug_view=\"stencil_levels\""});
    EXPECT_EQ(plain.rgba, debug.rgba);
}

}  // namespace
}  // namespace speculum::test
