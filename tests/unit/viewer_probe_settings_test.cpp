// The viewer's settings path (apps/speculum/viewer/settings.hpp) for probes, the probe and
// debug render switches, and enum choices. No GL: built into speculum_viewer_unit_tests.
#include <gtest/gtest.h>

#include <algorithm>

#include "speculum/error.hpp"
#include "speculum/schema.hpp"
#include "speculum/scene_loader.hpp"
#include "viewer/settings.hpp"

namespace speculum::viewer {
namespace {

using nlohmann::json;

Scene probeScene() {
    return parseScene(R"({"objects": [
        {"name": "floor", "shape": "quad", "size": [6, 6], "transform": {"rotate": [-90, 0, 0]}},
        {"name": "ball.chrome", "shape": "sphere", "radius": 0.5, "transform": {"translate": [0, 1, 0]},
         "probe": {"resolution": 128}},
        {"name": "ball", "shape": "sphere", "radius": 0.5, "transform": {"translate": [2, 1, 0]}}]})",
                      "probe.json", ".");
}

TEST(ProbeSettings, ResolutionAndUpdateModeChangeTheProbe) {
    Scene scene = probeScene();
    setSetting(scene, "objects.ball.chrome.probe.resolution", 64);  // a name holding a dot
    Probe& probe = *scene.find("ball.chrome")->probe;
    EXPECT_EQ(probe.resolution, 64);
    setSetting(scene, "objects.ball.chrome.probe.update", "round_robin");
    EXPECT_EQ(probe.update, ProbeUpdate::RoundRobin);
    setSetting(scene, "objects.ball.chrome.probe.update", "once");
    EXPECT_EQ(probe.update, ProbeUpdate::Once);
    setSetting(scene, "objects.ball.chrome.probe.far", 20.0);
    EXPECT_EQ(probe.far, 20.0f);
    EXPECT_THROW(setSetting(scene, "objects.ball.chrome.probe.resolution", 3), Error);
    EXPECT_THROW(setSetting(scene, "objects.ball.chrome.probe.resolution", 4096), Error);
    EXPECT_THROW(setSetting(scene, "objects.ball.chrome.probe.update", "sometimes"), Error);
    EXPECT_THROW(setSetting(scene, "objects.ball.chrome.probe.near", 30.0), Error);  // beyond far
    EXPECT_EQ(probe.near, Probe{}.near) << "a refused value leaves the probe as it was";
    EXPECT_EQ(probe.resolution, 64);
}

TEST(ProbeSettings, BoxProjectionTurnsOnWithABoxAroundTheProbe) {
    Scene scene = probeScene();
    const Probe& probe = *scene.find("ball.chrome")->probe;
    setSetting(scene, "objects.ball.chrome.probe.box_projection", true);
    ASSERT_TRUE(probe.box_projection);
    const glm::vec3 c = scene.worldCentre(*scene.find("ball.chrome"));
    EXPECT_TRUE(glm::all(glm::lessThan(probe.box.min, c)) && glm::all(glm::greaterThan(probe.box.max, c)));
    EXPECT_LE(probe.box.min.x, -2.99f) << "the scene's bounds (the floor)";
    setSetting(scene, "objects.ball.chrome.probe.box_projection.min", json::array({-3, 0, -3}));
    setSetting(scene, "objects.ball.chrome.probe.box_projection.max", json::array({3, 3, 3}));
    EXPECT_EQ(probe.box.min, glm::vec3(-3, 0, -3));
    EXPECT_EQ(probe.box.max, glm::vec3(3, 3, 3));
    try {
        setSetting(scene, "objects.ball.chrome.probe.box_projection.min", json::array({4, 0, -3}));
        FAIL() << "a min beyond max was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "objects.ball.chrome.probe.box_projection.min");
    }
    EXPECT_EQ(probe.box.min, glm::vec3(-3, 0, -3));
    setSetting(scene, "objects.ball.chrome.probe.box_projection", false);
    EXPECT_FALSE(probe.box_projection);
    setSetting(scene, "objects.ball.chrome.probe.box_projection", true);  // the box it had comes back
    EXPECT_EQ(probe.box.max, glm::vec3(3, 3, 3));
}

TEST(ProbeSettings, ObjectsWithoutAProbeAndUnknownFieldsAreErrors) {
    Scene scene = probeScene();
    EXPECT_THROW(setSetting(scene, "objects.ball.probe.resolution", 64), Error);
    EXPECT_THROW(setSetting(scene, "objects.ball.chrome.probe.colour", 1), Error);
    EXPECT_THROW(setSetting(scene, "objects.ball.chrome.light.x", 1), Error);
    EXPECT_THROW(setSetting(scene, "objects.nobody.probe.resolution", 64), Error);
    // Transform keys still find the shorter name.
    setSetting(scene, "objects.ball.transform.translate", json::array({1, 1, 1}));
    EXPECT_EQ(scene.find("ball")->transform.translate, glm::vec3(1));
}

TEST(ProbeSettings, PanelOffersEveryProbeField) {
    Probe probe;
    std::vector<std::string> keys;
    for (const Setting& s : probeSettings(probe, "objects.x.probe")) keys.push_back(s.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"objects.x.probe.resolution", "objects.x.probe.update",
                                              "objects.x.probe.near", "objects.x.probe.far",
                                              "objects.x.probe.box_projection", "objects.x.probe.box_projection.min",
                                              "objects.x.probe.box_projection.max"}));
}

TEST(RenderChoiceSettings, ProbeModeFresnelAndDebugViewAreSettings) {
    Scene scene = probeScene();
    setSetting(scene, "render.probe_mode", "layered");
    EXPECT_EQ(scene.render.probe_mode, ProbeMode::Layered);
    setSetting(scene, "render.probes", false);
    EXPECT_FALSE(scene.render.probes);
    setSetting(scene, "render.fresnel", false);
    EXPECT_FALSE(scene.render.fresnel);
    setSetting(scene, "render.debug_view", "stencil_levels");
    EXPECT_EQ(scene.render.debug_view, DebugView::StencilLevels);
    EXPECT_THROW(setSetting(scene, "render.debug_view", "wireframe"), Error);
    EXPECT_THROW(setSetting(scene, "render.probe_mode", 1), Error);
    EXPECT_EQ(scene.render.debug_view, DebugView::StencilLevels);
}

TEST(RenderChoiceSettings, ChoicesListTheSceneFileNames) {
    RenderOptions options;
    for (const Setting& s : renderSettings(options)) {
        if (s.key == "render.clip_mode") {
            EXPECT_EQ(choiceNames(s), (std::vector<std::string>{"clip_distance", "oblique"}));
            setChoiceIndex(s, 1);
            EXPECT_EQ(options.clip_mode, ClipMode::Oblique);
            EXPECT_EQ(settingValue(s), "oblique");
        }
        if (s.key == "render.debug_view") {
            EXPECT_EQ(choiceNames(s), (std::vector<std::string>{"none", "stencil_levels", "reflected_frusta",
                                                                 "reflection_texture", "blur_radius",
                                                                 "reflection_source"}));
            EXPECT_EQ(choiceIndex(s), 0);
            EXPECT_EQ(choiceLabels(s).size(), 6u);
        }
        if (s.key == "render.stencil") {
            EXPECT_TRUE(choiceNames(s).empty());
            EXPECT_EQ(choiceIndex(s), -1);
        }
    }
}

// The panel's render settings are the library's schema: the same keys in the same order, each
// enum with the schema's names, each range and value list as the loader enforces it.
TEST(RenderSettings, FollowTheSchema) {
    Scene scene = probeScene();
    const std::vector<Setting> settings = renderSettings(scene.render);
    const auto switches = schema::renderSwitches();
    ASSERT_EQ(settings.size(), switches.size());
    for (std::size_t i = 0; i < settings.size(); ++i) {
        const schema::RenderSwitch& sw = switches[i];
        EXPECT_EQ(settings[i].key, "render." + std::string(sw.key));
        EXPECT_EQ(renderSwitch(settings[i]), &sw);
        EXPECT_EQ(settings[i].widget == Widget::Check, sw.kind == schema::SwitchKind::Bool) << settings[i].key;
        if (sw.kind == schema::SwitchKind::IntRange) {
            EXPECT_EQ(settings[i].min, float(sw.min));
            EXPECT_EQ(settings[i].max, float(sw.max));
            setSetting(scene, settings[i].key, sw.max);
            EXPECT_THROW(setSetting(scene, settings[i].key, sw.max + 1), Error);
        }
        if (sw.kind == schema::SwitchKind::FloatRange) {
            EXPECT_EQ(settings[i].min, sw.fmin);
            EXPECT_EQ(settings[i].max, sw.fmax);
            setSetting(scene, settings[i].key, sw.fmax);
            EXPECT_THROW(setSetting(scene, settings[i].key, sw.fmax + 1.0f), Error);
            if (sw.min_exclusive) EXPECT_THROW(setSetting(scene, settings[i].key, sw.fmin), Error);
        }
        if (sw.kind == schema::SwitchKind::IntChoice) {
            ASSERT_EQ(intChoices(settings[i]).size(), sw.int_values.size());
            for (const schema::IntValue& v : sw.int_values) setSetting(scene, settings[i].key, v.value);
            // Every unlisted value inside the slider's range is refused too (msaa 3, 5, 6, 7).
            for (int x = sw.int_values.front().value; x <= sw.int_values.back().value; ++x)
                if (std::none_of(sw.int_values.begin(), sw.int_values.end(), [x](const auto& v) { return v.value == x; }))
                    EXPECT_THROW(setSetting(scene, settings[i].key, x), Error) << x;
        } else {
            EXPECT_TRUE(intChoices(settings[i]).empty()) << settings[i].key;
        }
    }
    EXPECT_THROW(setSetting(scene, "render.msaa", 3), Error);
    EXPECT_EQ(scene.render.msaa, schema::findRenderSwitch("msaa")->int_values.back().value);
    std::vector<std::string> updates;
    for (const auto& n : schema::enumSchema(ProbeUpdate{}).names) updates.emplace_back(n.name);
    for (const Setting& s : probeSettings(*scene.find("ball.chrome")->probe, "objects.ball.chrome.probe"))
        if (s.key.ends_with(".update")) EXPECT_EQ(choiceNames(s), updates);
}

}  // namespace
}  // namespace speculum::viewer
