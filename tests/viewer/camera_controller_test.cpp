// The viewer's GL-free half: camera math, picking, settings, scripts. No window, no GL.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"
#include "viewer/camera_controller.hpp"
#include "viewer/controls.hpp"
#include "viewer/script.hpp"
#include "viewer/settings.hpp"

namespace speculum::viewer {
namespace {

Camera cameraAt(glm::vec3 position, glm::vec3 target) {
    Camera c;
    c.position = position;
    c.target = target;
    return c;
}

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(CameraController, UntouchedCameraIsReturnedExactly) {
    Camera c = cameraAt({0.3f, 2.4f, 6.8f}, {0.1f, 0.7f, 0.0f});
    c.up = {0.0f, 1.0f, 0.1f};
    c.fov_y_deg = 33.0f;
    const CameraController controller(c);
    const Camera out = controller.camera();
    EXPECT_EQ(out.position, c.position);
    EXPECT_EQ(out.target, c.target);
    EXPECT_EQ(out.up, c.up);
    EXPECT_EQ(out.fov_y_deg, 33.0f);
}

TEST(CameraController, OrbitKeepsTargetAndDistance) {
    CameraController controller(cameraAt({0, 1, 5}, {0, 1, 0}));
    controller.orbit(123.0f, -45.0f);
    const Camera c = controller.camera();
    expectNear(c.target, {0, 1, 0});
    EXPECT_NEAR(glm::length(c.position - c.target), 5.0f, 1e-4f);
}

TEST(CameraController, OrbitHalfTurnGoesBehindTheTarget) {
    const CameraTuning tuning;
    CameraController controller(cameraAt({0, 1, 5}, {0, 1, 0}), tuning);
    // yaw changes by dx · rate: a half turn is π / rate pixels.
    controller.orbit(float(M_PI) / tuning.orbit_rad_per_px, 0.0f);
    expectNear(controller.camera().position, {0, 1, -5}, 1e-3f);
}

TEST(CameraController, OrbitPitchIsClampedShortOfTheZenith) {
    CameraController controller(cameraAt({0, 0, 5}, {0, 0, 0}));
    controller.orbit(0.0f, 1e6f);
    EXPECT_LE(controller.pitch(), controller.tuning().max_pitch_rad + 1e-6f);
    const Camera c = controller.camera();
    // Still a valid lookAt: the view direction is not parallel to up.
    EXPECT_GT(glm::length(glm::cross(glm::normalize(c.target - c.position), c.up)), 1e-3f);
}

TEST(CameraController, ZoomScalesDistanceTowardsTarget) {
    CameraController controller(cameraAt({0, 0, 10}, {0, 0, 0}));
    controller.zoom(2.0f);
    const float expected = 10.0f * std::pow(controller.tuning().zoom_per_notch, 2.0f);
    EXPECT_NEAR(controller.distance(), expected, 1e-4f);
    expectNear(controller.camera().position, {0, 0, expected});
    controller.zoom(1e4f);
    EXPECT_GE(controller.distance(), controller.tuning().min_distance);
}

TEST(CameraController, PanMovesEyeAndTargetTogetherInTheViewPlane) {
    Camera start = cameraAt({0, 0, 10}, {0, 0, 0});
    start.fov_y_deg = 90.0f;
    CameraController controller(start);
    // At 10 m with a 90° field of view the view is 20 m tall: 100 px of a 1000 px view are 2 m.
    controller.pan(100.0f, 0.0f, 1000.0f);
    const Camera c = controller.camera();
    expectNear(c.target, {-2, 0, 0});
    expectNear(c.position, {-2, 0, 10});
    controller.pan(0.0f, 100.0f, 1000.0f);
    expectNear(controller.camera().target, {-2, 2, 0});
}

TEST(CameraController, LookTurnsAboutTheEye) {
    CameraController controller(cameraAt({1, 2, 3}, {1, 2, 0}));
    controller.look(300.0f, 80.0f);
    const Camera c = controller.camera();
    expectNear(c.position, {1, 2, 3});
    EXPECT_NEAR(glm::length(c.target - c.position), 3.0f, 1e-4f);
}

TEST(CameraController, FlyMovesAlongTheView) {
    CameraController controller(cameraAt({0, 0, 5}, {0, 0, 0}));
    FlyInput in;
    in.forward = 1;
    controller.fly(in, 2.0f);
    const float metres = 2.0f * controller.tuning().fly_speed;
    expectNear(controller.camera().position, {0, 0, 5 - metres});
    in = {};
    in.right = 1;
    in.up = 1;
    controller.fly(in, 1.0f);
    const float s = controller.tuning().fly_speed;
    expectNear(controller.camera().position, {s, s, 5 - metres});
}

TEST(CameraController, ResetReturnsToHome) {
    const Camera home = cameraAt({0, 1, 5}, {0, 1, 0});
    CameraController controller(home);
    controller.orbit(50, 20);
    controller.zoom(3);
    controller.reset();
    EXPECT_EQ(controller.camera().position, home.position);
    EXPECT_EQ(controller.camera().target, home.target);
}

TEST(CameraController, FrameFitsTheBoxInTheFieldOfView) {
    Camera start = cameraAt({0, 0, 20}, {5, 5, 5});
    start.fov_y_deg = 60.0f;
    CameraController controller(start);
    Aabb box;
    box.extend({-1, -1, -1});
    box.extend({1, 1, 1});
    const glm::vec3 before = controller.forward();
    controller.frame(box);
    const Camera c = controller.camera();
    expectNear(c.target, {0, 0, 0});
    expectNear(controller.forward(), before);  // the same direction of view
    // The bounding sphere (radius √3) subtends at most the field of view.
    const float half_angle = std::asin(std::sqrt(3.0f) / glm::length(c.position));
    EXPECT_LE(half_angle, glm::radians(30.0f));
    EXPECT_GT(half_angle, glm::radians(25.0f));
}

TEST(Picking, RayThroughTheCentreHitsTheTarget) {
    const Camera c = cameraAt({0, 0, 5}, {0, 0, 0});
    const Ray r = rayThroughPixel(c, 640, 360, {320, 180});
    expectNear(r.direction, {0, 0, -1});
    Aabb unit;
    unit.extend({-0.5f, -0.5f, -0.5f});
    unit.extend({0.5f, 0.5f, 0.5f});
    const auto t = intersect(r, unit, glm::mat4(1.0f));
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 4.5f, 1e-4f);
    // Moved out of the way, it is missed; a flat quad facing the ray is hit.
    EXPECT_FALSE(intersect(r, unit, glm::translate(glm::mat4(1.0f), {3, 0, 0})));
    Aabb quad;
    quad.extend({-1, -1, 0});
    quad.extend({1, 1, 0});
    EXPECT_TRUE(intersect(r, quad, glm::mat4(1.0f)));
}

TEST(Picking, PixelsAboveTheCentreAimUp) {
    const Camera c = cameraAt({0, 0, 5}, {0, 0, 0});
    const Ray r = rayThroughPixel(c, 640, 360, {320, 0});
    // The top edge of a 50° vertical field of view.
    EXPECT_NEAR(std::atan2(r.direction.y, -r.direction.z), glm::radians(25.0f), 1e-3f);
}

class ControlsProbe : public ControlActions {
public:
    void frameSelected() override { ++framed; }
    void pick(glm::vec2 p) override { picked = p; ++picks; }
    void toggleUi() override {}
    void screenshot() override {}
    void reload() override {}
    void togglePlay() override { ++toggles; }
    void quit() override {}
    int framed = 0, picks = 0, toggles = 0;
    glm::vec2 picked{0};
};

TEST(Controls, LeftDragOrbitsRightDragPansClickPicks) {
    CameraController camera(cameraAt({0, 0, 5}, {0, 0, 0}));
    ControlsProbe probe;
    Controls controls(camera, probe);
    controls.mouseButton(MouseButton::Left, true, {100, 100});
    controls.cursorMoved({150, 100}, 720);
    controls.mouseButton(MouseButton::Left, false, {150, 100});
    EXPECT_NEAR(camera.yaw(), -50.0f * camera.tuning().orbit_rad_per_px, 1e-6f);
    EXPECT_EQ(probe.picks, 0);  // a drag is not a click
    controls.mouseButton(MouseButton::Right, true, {0, 0});
    controls.cursorMoved({10, 0}, 720);
    controls.mouseButton(MouseButton::Right, false, {10, 0});
    EXPECT_GT(glm::length(camera.target()), 0.0f);
    controls.mouseButton(MouseButton::Left, true, {40, 50});
    controls.mouseButton(MouseButton::Left, false, {40, 50});
    EXPECT_EQ(probe.picks, 1);
    EXPECT_EQ(probe.picked, glm::vec2(40, 50));
    controls.key(Key::F, true);
    EXPECT_EQ(probe.framed, 1);
    controls.key(keyFromName("space"), true);
    controls.key(Key::Space, false);
    EXPECT_EQ(probe.toggles, 1) << "Space plays and pauses scene time, on the press only";
}

TEST(Controls, FlyModeKeysMoveTheEye) {
    CameraController camera(cameraAt({0, 0, 5}, {0, 0, 0}));
    ControlsProbe probe;
    Controls controls(camera, probe);
    controls.key(Key::W, true);
    controls.update(1.0f);
    EXPECT_EQ(camera.camera().position, glm::vec3(0, 0, 5));  // orbit mode: W does nothing
    controls.key(Key::Tab, true);
    EXPECT_TRUE(camera.flyMode());
    controls.update(1.0f);
    expectNear(camera.camera().position, {0, 0, 5 - camera.tuning().fly_speed});
    controls.key(Key::W, false);
    controls.update(1.0f);
    expectNear(camera.camera().position, {0, 0, 5 - camera.tuning().fly_speed});
    controls.key(Key::R, true);
    EXPECT_EQ(camera.camera().position, glm::vec3(0, 0, 5));
}

TEST(Settings, SetChangesTheSceneThroughDottedKeys) {
    Scene scene = loadDefaultScene();
    setSetting(scene, "render.stencil", false);
    EXPECT_FALSE(scene.render.stencil);
    setSetting(scene, "render.clip_mode", "oblique");
    EXPECT_EQ(scene.render.clip_mode, ClipMode::Oblique);
    setSetting(scene, "render.max_depth", 3);
    EXPECT_EQ(scene.render.max_depth, 3);
    setSetting(scene, "objects.wall_mirror.mirror.two_sided", true);
    EXPECT_TRUE(scene.find("wall_mirror")->mirror->two_sided);
    setSetting(scene, "objects.wall_mirror.transform.rotate", nlohmann::json::array({0, 45, 0}));
    EXPECT_EQ(scene.find("wall_mirror")->transform.rotate_deg, glm::vec3(0, 45, 0));
    // The mirror plane follows the transform: the renderer reads it at every frame.
    const glm::vec3 n = scene.find("wall_mirror")->worldMirrorPlane().normal;
    EXPECT_NEAR(n.x, std::sin(glm::radians(45.0f)), 1e-4f);
    setSetting(scene, "objects.suzanne.transform.scale", 2.0);
    EXPECT_EQ(scene.find("suzanne")->transform.scale, glm::vec3(2.0f));
}

TEST(Settings, BadKeysAndValuesAreErrorsNamingTheKey) {
    Scene scene = loadDefaultScene();
    EXPECT_THROW(setSetting(scene, "render.nope", true), Error);
    EXPECT_THROW(setSetting(scene, "render.stencil", 3), Error);
    EXPECT_THROW(setSetting(scene, "render.msaa", 3), Error);
    EXPECT_THROW(setSetting(scene, "render.max_depth", 99), Error);
    EXPECT_THROW(setSetting(scene, "objects.suzanne.mirror.reflectivity", 0.5), Error);  // not a mirror
    EXPECT_THROW(setSetting(scene, "objects.nobody.transform.translate", nlohmann::json::array({0, 0, 0})), Error);
    try {
        setSetting(scene, "objects.wall_mirror.mirror.reflectivity", 2.0);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "objects.wall_mirror.mirror.reflectivity");
    }
}

TEST(Settings, EveryRenderOptionHasASetting) {
    RenderOptions options;
    const auto settings = renderSettings(options);
    // RenderOptions has 23 fields (options.hpp); a new one needs a widget and a key here.
    EXPECT_EQ(settings.size(), 23u);
    for (const Setting& s : settings) EXPECT_TRUE(s.key.starts_with("render."));
}

TEST(Settings, CameraJsonParsesBackAsTheSameCamera) {
    Camera c = cameraAt({1.5f, 2.25f, -3.0f}, {0.0f, 0.5f, 0.125f});
    c.fov_y_deg = 42.0f;
    const std::string text = "{" + cameraJson(c) + ", \"objects\": []}";
    const Scene scene = parseScene(text, "snippet", ".");
    EXPECT_EQ(scene.camera.position, c.position);
    EXPECT_EQ(scene.camera.target, c.target);
    EXPECT_EQ(scene.camera.fov_y_deg, 42.0f);
}

TEST(Script, ParsesCommandsAndRejectsBadLines) {
    const auto commands = parseScript("# comment\n\nframes 3\norbit 10 -5\nset render.stencil false\necho hello world\n",
                                      "test.txt");
    ASSERT_EQ(commands.size(), 4u);
    EXPECT_EQ(commands[1].name, "orbit");
    EXPECT_EQ(commands[1].args, (std::vector<std::string>{"10", "-5"}));
    EXPECT_EQ(commands[1].line, 4);
    EXPECT_EQ(commands[2].args, (std::vector<std::string>{"render.stencil false"}));
    EXPECT_EQ(commands[3].args, (std::vector<std::string>{"hello world"}));
    EXPECT_EQ(scriptFloat(commands[1], 1, "test.txt"), -5.0f);
    try {
        parseScript("frames 1\nfly away\n", "bad.txt");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "line 2");
    }
    EXPECT_THROW(parseScript("orbit 1\n", "bad.txt"), Error);
    EXPECT_THROW(scriptInt(parseScript("frames x\n", "bad.txt")[0], 0, "bad.txt"), Error);
}

}  // namespace
}  // namespace speculum::viewer
