// The viewer's settings path for texture mirrors (method, roughness, blur, distortion, resolution
// scale, guard band; the stencil-mirror rule the loader enforces) and the session's scene time.
// No GL: built into speculum_viewer_unit_tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"
#include "viewer/script.hpp"
#include "viewer/session.hpp"
#include "viewer/settings.hpp"

namespace speculum::viewer {
namespace {

using nlohmann::json;

constexpr const char* kFloor = "objects.floor_mirror.mirror.";

// The reason the loader gives for `key: value` in a stencil mirror's block.
std::string loaderReason(const std::string& key, const json& value) {
    const json doc = {{"objects", json::array({{{"name", "m"},
                                                {"shape", "quad"},
                                                {"mirror", {{"method", "stencil"}, {key, value}}}}})}};
    try {
        parseScene(doc.dump(), "m.json", ".");
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "objects[0].mirror." + key) << "the loader names the key";
        return e.reason();
    }
    ADD_FAILURE() << "the loader accepted " << key << " on a stencil mirror";
    return "";
}

TEST(TextureMirrorSettings, MethodAndTextureValuesChangeTheMirror) {
    Scene scene = loadDefaultScene();
    const Mirror& m = *scene.find("floor_mirror")->mirror;
    ASSERT_EQ(m.method, MirrorMethod::Stencil);
    setSetting(scene, std::string(kFloor) + "method", "texture");
    EXPECT_EQ(m.method, MirrorMethod::Texture);
    EXPECT_EQ(m.guard_band, 0.0f);
    setSetting(scene, std::string(kFloor) + "roughness", 0.3);
    EXPECT_FLOAT_EQ(m.roughness, 0.3f);
    EXPECT_FLOAT_EQ(m.guard_band, 0.1f) << "the first blur gets the loader's default margin";
    setSetting(scene, std::string(kFloor) + "blur", "uniform");
    EXPECT_EQ(m.blur, MirrorBlur::Uniform);
    setSetting(scene, std::string(kFloor) + "distortion", 2.5);
    EXPECT_FLOAT_EQ(m.distortion, 2.5f);
    setSetting(scene, std::string(kFloor) + "resolution_scale", 0.5);
    EXPECT_FLOAT_EQ(m.resolution_scale, 0.5f);
    setSetting(scene, std::string(kFloor) + "guard_band", 0.0);
    EXPECT_EQ(m.guard_band, 0.0f);
    setSetting(scene, std::string(kFloor) + "roughness", 0.6);
    EXPECT_EQ(m.guard_band, 0.0f) << "a margin turned off while blurred stays off";

    // The panel reads them back as the scene file writes them.
    Mirror copy = m;
    std::vector<std::string> keys;
    for (const Setting& s : mirrorSettings(copy, "objects.floor_mirror.mirror")) {
        keys.push_back(s.key.substr(std::string(kFloor).size()));
        if (s.key.ends_with(".method")) EXPECT_EQ(settingValue(s), "texture");
        if (s.key.ends_with(".blur")) EXPECT_EQ(choiceNames(s), (std::vector<std::string>{"distance", "uniform"}));
        const bool texture_only = s.key.ends_with("resolution_scale") || s.key.ends_with("roughness") ||
                                  s.key.ends_with("blur") || s.key.ends_with("distortion") ||
                                  s.key.ends_with("guard_band");
        EXPECT_EQ(needsTextureMethod(s), texture_only) << s.key;
    }
    EXPECT_EQ(keys, (std::vector<std::string>{"reflectivity", "tint", "two_sided", "fresnel", "method",
                                              "resolution_scale", "roughness", "blur", "distortion", "guard_band"}));
}

TEST(TextureMirrorSettings, OutOfRangeAndUnknownValuesAreRefused) {
    Scene scene = loadDefaultScene();
    setSetting(scene, std::string(kFloor) + "method", "texture");
    const Mirror before = *scene.find("floor_mirror")->mirror;
    const std::vector<std::pair<std::string, json>> bad = {
        {"method", "ssr"},         {"roughness", 1.5},     {"roughness", "rough"}, {"blur", "gaussian"},
        {"distortion", 4.5},       {"guard_band", -0.1},   {"resolution_scale", 0}, {"resolution_scale", 1.5},
        {"resolution_scale", -1}};
    for (const auto& [field, value] : bad) {
        try {
            setSetting(scene, kFloor + field, value);
            ADD_FAILURE() << field << " = " << value.dump() << " was accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.key(), kFloor + field);
        }
    }
    const Mirror& m = *scene.find("floor_mirror")->mirror;
    EXPECT_EQ(m.method, before.method);
    EXPECT_EQ(m.roughness, before.roughness);
    EXPECT_EQ(m.blur, before.blur);
    EXPECT_EQ(m.distortion, before.distortion);
    EXPECT_EQ(m.guard_band, before.guard_band);
    EXPECT_EQ(m.resolution_scale, before.resolution_scale);
}

TEST(TextureMirrorSettings, StencilMirrorsRefuseTextureKeysAsTheLoaderDoes) {
    Scene scene = loadDefaultScene();
    const Mirror& m = *scene.find("floor_mirror")->mirror;
    const std::vector<std::pair<std::string, json>> keys = {{"roughness", 0.3},   {"blur", "uniform"},
                                                            {"distortion", 1.0},  {"resolution_scale", 0.5},
                                                            {"guard_band", 0.2}};
    for (const auto& [field, value] : keys) {
        try {
            setSetting(scene, kFloor + field, value);
            ADD_FAILURE() << field << " was accepted on a stencil mirror";
        } catch (const Error& e) {
            EXPECT_EQ(e.key(), kFloor + field);
            EXPECT_EQ(e.reason(), loaderReason(field, value));
        }
    }
    EXPECT_EQ(m.roughness, 0.0f);

    // Back to stencil keeps the texture values (the renderer ignores them) and the rule again holds.
    setSetting(scene, std::string(kFloor) + "method", "texture");
    setSetting(scene, std::string(kFloor) + "roughness", 0.3);
    setSetting(scene, std::string(kFloor) + "method", "stencil");
    EXPECT_EQ(m.method, MirrorMethod::Stencil);
    EXPECT_FLOAT_EQ(m.roughness, 0.3f);
    EXPECT_THROW(setSetting(scene, std::string(kFloor) + "roughness", 0.5), Error);
    EXPECT_FLOAT_EQ(m.roughness, 0.3f);
    setSetting(scene, std::string(kFloor) + "reflectivity", 0.5);  // what both methods have
    EXPECT_FLOAT_EQ(m.reflectivity, 0.5f);
}

TEST(SceneTime, PlaysOnlyWhenSomethingIsAnimated) {
    Session still("", {});
    EXPECT_FALSE(still.animated());
    EXPECT_FALSE(still.playing());
    Session spinning("", {R"(objects.red_ball.animate={"rotate_deg_per_s": [0, 90, 0]})"});
    EXPECT_TRUE(spinning.animated());
    EXPECT_TRUE(spinning.playing());
    EXPECT_EQ(spinning.time(), 0.0);
}

TEST(SceneTime, TimePosesTheSceneAndSurvivesEditsAndReloads) {
    Session session("", {R"(objects.red_ball.animate={"rotate_deg_per_s": [0, 90, 0], "normal_scroll": [0.25, 0]})"});
    const auto ball = [&]() -> const Object& { return *session.scene().find("red_ball"); };
    session.advance(0.5);
    EXPECT_FLOAT_EQ(ball().transform.rotate_deg.y, 45.0f);
    EXPECT_FLOAT_EQ(ball().normal_offset.x, 0.125f);
    session.setPlaying(false);
    session.advance(0.5);
    EXPECT_EQ(session.time(), 0.5) << "paused: the frame's delta does not move time";
    session.setTime(2.0);
    EXPECT_FLOAT_EQ(ball().transform.rotate_deg.y, 180.0f);
    EXPECT_THROW(session.setTime(-1.0), Error);
    EXPECT_EQ(session.time(), 2.0);

    // An animated object's transform keys are its pose at time 0; the pose now follows.
    session.set("objects.red_ball.transform.rotate", json::array({0, 10, 0}));
    EXPECT_FLOAT_EQ(ball().rest_transform.rotate_deg.y, 10.0f);
    EXPECT_FLOAT_EQ(ball().transform.rotate_deg.y, 190.0f);
    // Any other object's transform is edited in place.
    session.set("objects.gold_ball.transform.translate", json::array({1, 2, 3}));
    EXPECT_EQ(session.scene().find("gold_ball")->transform.translate, glm::vec3(1, 2, 3));

    session.reload();  // the file's pose again, at the time the viewer is at
    ASSERT_TRUE(session.loadError().empty());
    EXPECT_EQ(session.time(), 2.0);
    EXPECT_FLOAT_EQ(ball().transform.rotate_deg.y, 180.0f);
}

TEST(SceneTime, ScriptTimeAndNewDebugViewsParse) {
    const auto script = parseScript("time 2.5\ndebug reflection_texture on\ndebug blur_radius off\n", "s.txt");
    ASSERT_EQ(script.size(), 3u);
    EXPECT_EQ(script[0].name, "time");
    EXPECT_EQ(scriptFloat(script[0], 0, "s.txt"), 2.5f);
    EXPECT_THROW(parseScript("time\n", "s.txt"), Error);
    EXPECT_THROW(parseScript("time 1 2\n", "s.txt"), Error);
}

}  // namespace
}  // namespace speculum::viewer
