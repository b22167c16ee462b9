// The renderer's contract with a caller: the one upload policy, probe images tied to the scene
// they belong to, and the displayed image the same whichever way the frame reaches it.
#include <epoxy/gl.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "render_fixture.hpp"
#include "scene/shapes.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

const char* kScene = R"({"camera": {"position": [0, 1, 4], "target": [0, 0, 0]},
  "objects": [{"name": "ball", "shape": "sphere", "probe": {"resolution": 8}},
              {"name": "box", "shape": "box", "transform": {"translate": [1.5, 0, 0]}}]})";

TEST(RendererApi, AFrameAfterMeshesChangedWithoutUploadFails) {
    Renderer& r = test::sharedRenderer();
    Scene scene = test::parse(kScene);
    r.upload(scene);
    r.render(scene, 32, 18);
    scene.meshes.push_back(makeBox(glm::vec3(1.0f)));  // a new mesh, not uploaded
    try {
        r.render(scene, 32, 18);
        FAIL() << "rendered a scene whose meshes changed since upload()";
    } catch (const Error& e) {
        EXPECT_NE(e.reason().find("call Renderer::upload(scene)"), std::string::npos) << e.what();
    }
    r.upload(scene);  // the policy's remedy
    EXPECT_NO_THROW(r.render(scene, 32, 18));
}

TEST(RendererApi, ProbeImagesAreNamedFromTheSceneGiven) {
    Renderer& r = test::sharedRenderer();
    const Scene scene = test::parse(kScene);
    r.upload(scene);
    r.render(scene, 32, 18);
    const std::vector<ProbeImages> probes = r.probeImages(scene);
    ASSERT_EQ(probes.size(), 1u);
    EXPECT_EQ(probes[0].object, "ball");
    EXPECT_EQ(probes[0].faces[0].width, 8);
    // A scene without that probe is not the one rendered.
    const Scene other = test::parse(R"({"objects": [{"name": "box", "shape": "box"}]})");
    EXPECT_THROW(r.probeImages(other), Error);
}


constexpr int kW = 96, kH = 64;

// Surfaces are compiled for the scene's lights (mesh.frag's LIGHT_COUNT and LIGHT_POSITIONAL): a
// light added or changed between frames must light the next one as it is. Light A shines from the
// left, B from the right; where the sphere faces away from one of them that light adds nothing
// (n·l ≤ 0), so each side of the sphere lit by both must match the scene lit by the one light
// that reaches it.
TEST(RendererApi, ALightAddedOrChangedBetweenFramesLightsTheNextFrameAsItIs) {
    const auto scene = [](const std::string& lights) {
        return test::parse(R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
          "environment": {"color": [0, 0, 0]}, "lights": [)" + lights + R"(],
          "objects": [{"name": "ball", "shape": "sphere", "material": {"color": [0.8, 0.8, 0.8], "roughness": 0.6}}],
          "render": {"msaa": 1}})");
    };
    const std::string a = R"({"type": "directional", "direction": [1, 0, 0], "intensity": 2, "color": [1, 0.5, 0.2]})";
    const std::string b = R"({"type": "directional", "direction": [-1, 0, 0], "intensity": 2, "color": [0.2, 0.5, 1]})";
    const Camera camera = scene(a).camera;
    // Points of the ball's equator 60° round from the view axis on either side, its radius read
    // from its bounds.
    const Scene one = scene(a);
    const Aabb bounds = one.objectBounds(one.objects[0]);
    const float radius = 0.5f * (bounds.max.x - bounds.min.x);
    const glm::vec2 left = test::project(camera, kW, kH, radius * glm::vec3(-std::sin(1.05f), 0, std::cos(1.05f)));
    const glm::vec2 right = test::project(camera, kW, kH, radius * glm::vec3(std::sin(1.05f), 0, std::cos(1.05f)));

    const Image lit_a = test::render(scene(a), kW, kH);
    const Image lit_both = test::render(scene(a + ", " + b), kW, kH);  // one more light, same renderer
    const Image lit_b = test::render(scene(b), kW, kH);
    // Both sides lit: the left by A alone, the right by B alone.
    EXPECT_GT(test::pixelAt(lit_a, left).r, 60);
    EXPECT_LT(test::pixelAt(lit_a, right).r, 10);
    EXPECT_GT(test::pixelAt(lit_b, right).b, 60);
    EXPECT_LE(test::maxChannelDifference(test::pixelAt(lit_both, left), glm::u8vec3(test::pixelAt(lit_a, left))), 1);
    EXPECT_LE(test::maxChannelDifference(test::pixelAt(lit_both, right), glm::u8vec3(test::pixelAt(lit_b, right))), 1);
    // B as a point light of the same colour, far off along its direction and brighter by the
    // distance squared (LIGHT_POSITIONAL changes, the count stays): across the unit ball its
    // irradiance varies by 1 % at most, so the ball looks as it does under B.
    const Image lit_point = test::render(
        scene(R"({"type": "point", "position": [100, 0, 0], "intensity": 20000, "color": [0.2, 0.5, 1]})"), kW, kH);
    EXPECT_LE(test::maxChannelDifference(test::pixelAt(lit_point, right), glm::u8vec3(test::pixelAt(lit_b, right))), 2);
    EXPECT_LT(test::pixelAt(lit_point, left).b, 10);
}

bool ranPass(const FrameStats& stats, const std::string& name) {
    return std::any_of(stats.pass_times.begin(), stats.pass_times.end(), [&](const PassTime& p) { return p.name == name; });
}

// Renders `scene` (JSON with VEIL where one more object may go) as it is, and with an invisible
// BLEND quad (alpha 0) in view, which sends the frame through the radiance target and the display
// pass. The first must run no resolve pass, the second one; both must show the same pixels, to
// the half-float store's one level. Returns the first image.
Image expectTheSamePixelsWithoutTheDisplayPass(const std::string& scene) {
    const auto with = [&](const std::string& veil) {
        std::string s = scene;
        s.replace(s.find("VEIL"), 4, veil);
        return test::parse(s);
    };
    const Scene direct = with("");
    const Scene through_radiance = with(R"(, {"name": "veil", "shape": "quad", "size": [1, 1],
        "transform": {"translate": [0, 0, 2]}, "material": {"alpha_mode": "blend", "alpha": 0}})");
    Renderer& r = test::sharedRenderer();
    r.setTimer(TimerKind::Wall);
    const auto [direct_stats, a] = test::renderFrame(direct, kW, kH);
    const auto [radiance_stats, b] = test::renderFrame(through_radiance, kW, kH);
    r.setTimer(TimerKind::None);
    EXPECT_FALSE(ranPass(direct_stats, "resolve"));
    EXPECT_TRUE(ranPass(radiance_stats, "resolve"));
    int differing = 0, worst = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const int d = test::maxChannelDifference(a.at(x, y), glm::u8vec3(b.at(x, y)));
            worst = std::max(worst, d);
            differing += d > 0;
        }
    EXPECT_LE(worst, 1);
    EXPECT_LT(differing, kW * kH / 10);
    return a;
}

const char* kLitObjects = R"({"name": "ball", "shape": "sphere", "material": {"color": [0.9, 0.3, 0.1], "roughness": 0.3}},
    {"name": "box", "shape": "box", "transform": {"translate": [1.4, 0, 0]},
     "material": {"color": [0.2, 0.8, 0.3], "metallic": 1, "roughness": 0.5}})";

TEST(RendererApi, ALoneCameraViewDrawsTheDisplayedImageItselfWithTheSamePixels) {
    // One sample, no reflection in view, nothing blended: the camera's view writes the displayed
    // image directly (tone mapped in its shaders, the clear colour too).
    const Image a = expectTheSamePixelsWithoutTheDisplayPass(std::string(R"({"camera": {"position": [0, 1, 4], "target": [0, 0, 0]},
      "environment": {"color": [0.2, 0.4, 0.8]},
      "lights": [{"type": "directional", "direction": [-0.4, -1, -0.6], "intensity": 3}],
      "objects": [)") + kLitObjects + R"(,
                  {"name": "floor", "shape": "quad", "size": [6, 6], "material": {"unlit": true, "color": [0.6, 0.6, 0.6]},
                   "transform": {"translate": [0, -1, 0], "rotate": [-90, 0, 0]}}
                  VEIL],
      "render": {"msaa": 1}})");
    // The background is the environment's colour as given, and the unlit floor its colour.
    EXPECT_EQ(test::maxChannelDifference(a.at(2, 2), glm::u8vec3(51, 102, 204)), 0);  // 0.2, 0.4, 0.8 × 255
    EXPECT_LE(test::maxChannelDifference(a.at(kW / 2, kH - 2), glm::u8vec3(153, 153, 153)), 1);
    // Different images to begin with: the lit objects are there.
    EXPECT_GT(test::meanDifference(a, test::render(test::parse(R"({"environment": {"color": [0.2, 0.4, 0.8]},
        "objects": [], "render": {"msaa": 1}})"), kW, kH)), 10.0);
}

TEST(RendererApi, TheCameraViewOverStencilMirrorsDrawsTheDisplayedImageWithTheSamePixels) {
    // A floor mirror and a wall mirror that see each other (two levels): the reflections are
    // drawn in radiance, and the camera's view and its mirrors' surfaces (blending over them in
    // the shader) write the displayed image.
    const std::string scene = std::string(R"({"camera": {"position": [0, 1, 4], "target": [0, 0, 0]},
      "environment": {"color": [0.2, 0.4, 0.8]},
      "lights": [{"type": "directional", "direction": [-0.4, -1, -0.6], "intensity": 3}],
      "objects": [)") + kLitObjects + R"(,
                  {"name": "floor", "shape": "quad", "size": [6, 6], "transform": {"translate": [0, -1, 0], "rotate": [-90, 0, 0]},
                   "material": {"color": [0.1, 0.1, 0.1], "roughness": 0.2}, "mirror": {"reflectivity": 0.7}},
                  {"name": "wall", "shape": "quad", "size": [6, 3], "transform": {"translate": [0, 0.5, -2]},
                   "material": {"color": [0.1, 0.1, 0.1], "roughness": 0.2}, "mirror": {"reflectivity": 0.7, "tint": [1, 0.8, 0.8]}}
                  VEIL],
      "render": {"msaa": 1, "max_depth": 2}})";
    const Image a = expectTheSamePixelsWithoutTheDisplayPass(scene);
    // The mirrors show something: without reflections the image differs.
    std::string flat = scene;
    flat.replace(flat.find("VEIL"), 4, "");
    EXPECT_GT(test::meanDifference(a, test::render(test::parse(flat, {"render.reflections=false"}), kW, kH)), 3.0);
}

// The display pass averages the multisampled radiance itself (display.frag's SAMPLES), so it must
// average as many samples as the driver made, which may be more than asked for (llvmpipe makes 2
// into 4). Along a long slanted edge of a white unlit quad over black, a pixel holds k of its S
// samples covered, k = 0 … S, each a grey of its own: S + 1 levels in the image, with S the
// smallest count the GL lists for RGBA16F that is at least the one asked for.
TEST(RendererApi, MultisampledEdgesAverageEverySampleTheDriverMade) {
    GLint count = 0;
    glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, GL_RGBA16F, GL_NUM_SAMPLE_COUNTS, 1, &count);
    ASSERT_GT(count, 0);
    std::vector<GLint> supported(static_cast<std::size_t>(count));
    glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, GL_RGBA16F, GL_SAMPLES, count, supported.data());
    for (int asked : {2, 4, 8}) {
        int made = 0;  // the smallest listed count ≥ asked, else the largest (the target clamps)
        for (GLint n : supported)
            if (n >= asked && (made == 0 || n < made)) made = n;
        if (made == 0) made = *std::max_element(supported.begin(), supported.end());
        const Scene scene = test::parse(R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
          "environment": {"color": [0, 0, 0]},
          "objects": [{"name": "card", "shape": "quad", "size": [3, 3], "transform": {"rotate": [0, 0, 7.3]},
                       "material": {"unlit": true, "color": [1, 1, 1]}}]})",
                                        {"render.msaa=" + std::to_string(asked)});
        const Image image = test::render(scene, 320, 240);
        std::set<int> levels;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) levels.insert(image.at(x, y).g);
        EXPECT_EQ(static_cast<int>(levels.size()), made + 1) << "render.msaa=" << asked << ", the driver's " << made;
    }
}

}  // namespace
}  // namespace speculum
