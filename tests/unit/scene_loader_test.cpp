// Scene loading without GL: parsing, defaults, every class of validation error, `--set` overrides
// and model files (tiny OBJ files written to a temporary directory).
#include "speculum/scene_loader.hpp"

#include <gtest/gtest.h>

#include "test_dir.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <initializer_list>
#include <string>
#include <vector>

#include "resources/resources.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSource = "test.json";

Scene parse(const std::string& text, const std::vector<std::string>& overrides = {},
            const std::string& base_dir = ".") {
    return parseScene(text, kSource, base_dir, overrides);
}

// Parses `text`, which must fail with an Error whose file and key are as given and whose reason
// contains every word in `words`.
testing::AssertionResult failsWith(const std::string& text, const std::string& key,
                                   std::initializer_list<const char*> words,
                                   const std::vector<std::string>& overrides = {},
                                   const std::string& base_dir = ".",
                                   const std::string& file = kSource) {
    try {
        parse(text, overrides, base_dir);
    } catch (const Error& e) {
        if (e.file() != file)
            return testing::AssertionFailure()
                   << "file is '" << e.file() << "', expected '" << file << "' in: " << e.what();
        if (e.key() != key)
            return testing::AssertionFailure()
                   << "key is '" << e.key() << "', expected '" << key << "' in: " << e.what();
        for (const char* word : words)
            if (e.reason().find(word) == std::string::npos)
                return testing::AssertionFailure() << "reason lacks '" << word << "': " << e.what();
        // The message a user sees carries all three.
        const std::string what = e.what();
        if (what.find(file) == std::string::npos || what.find(key) == std::string::npos)
            return testing::AssertionFailure() << "message lacks file or key: " << what;
        return testing::AssertionSuccess();
    } catch (const std::exception& e) {
        return testing::AssertionFailure() << "threw a non-speculum exception: " << e.what();
    }
    return testing::AssertionFailure() << "parsed without error: " << text;
}

// One object in an otherwise empty scene.
std::string withObject(const std::string& object_json) {
    return R"({"objects": [)" + object_json + "]}";
}

std::string withSection(const std::string& key, const std::string& section_json) {
    return R"({"objects": [], ")" + key + R"(": )" + section_json + "}";
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// A scratch directory for model files, removed after each test.
class SceneLoaderFiles : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = speculum::test::freshTestDir("speculum_scene_loader_");
    }

    void write(const std::string& name, const std::string& text) const {
        fs::create_directories((dir_ / name).parent_path());
        std::ofstream(dir_ / name) << text;
    }
    std::string dir() const { return dir_.string(); }

    // A 2 x 2 square at y = 0.25, counter-clockwise seen from above: front face +Y.
    static constexpr const char* kPlanarQuadObj =
        "v -1 0.25 -1\nv 1 0.25 -1\nv 1 0.25 1\nv -1 0.25 1\n"
        "f 1 4 3\nf 1 3 2\n";
    static constexpr const char* kTetrahedronObj =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
        "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

    fs::path dir_;
};

// ---- Defaults ---------------------------------------------------------------------------------

TEST(SceneLoader, EmptySceneTakesEveryDefault) {
    const Scene scene = parse(R"({"objects": []})");
    const Camera camera;
    const RenderOptions render;
    EXPECT_EQ(scene.source, kSource);
    expectNear(scene.camera.position, camera.position);
    expectNear(scene.camera.target, camera.target);
    expectNear(scene.camera.up, camera.up);
    EXPECT_FLOAT_EQ(scene.camera.fov_y_deg, camera.fov_y_deg);
    EXPECT_FLOAT_EQ(scene.camera.near, camera.near);
    EXPECT_FLOAT_EQ(scene.camera.far, camera.far);
    expectNear(scene.environment.color, Environment{}.color);
    EXPECT_TRUE(scene.lights.empty());
    EXPECT_TRUE(scene.objects.empty());
    EXPECT_TRUE(scene.meshes.empty());
    EXPECT_EQ(scene.render.reflections, render.reflections);
    EXPECT_EQ(scene.render.stencil, render.stencil);
    EXPECT_EQ(scene.render.clip_mode, render.clip_mode);
    EXPECT_EQ(scene.render.max_depth, render.max_depth);
    EXPECT_EQ(scene.render.msaa, render.msaa);
}

TEST(SceneLoader, ObjectDefaultsForEachShape) {
    const Scene scene = parse(R"({"objects": [
        {"name": "q", "shape": "quad"},
        {"name": "b", "shape": "box"},
        {"name": "s", "shape": "sphere"}]})");
    ASSERT_EQ(scene.objects.size(), 3u);
    ASSERT_EQ(scene.meshes.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const Object& o = scene.objects[i];
        ASSERT_EQ(o.parts.size(), 1u) << o.name;
        EXPECT_EQ(o.parts[0].mesh, static_cast<int>(i)) << "each built shape appends its own mesh";
        EXPECT_EQ(o.parts[0].local, glm::mat4(1.0f));
        expectNear(o.parts[0].material.color, Material{}.color);
        EXPECT_FLOAT_EQ(o.parts[0].material.roughness, Material{}.roughness);
        expectNear(o.transform.scale, glm::vec3(1.0f));
        EXPECT_FALSE(o.mirror.has_value());
    }
    EXPECT_EQ(scene.objects[1].shape, "box");
    // Default sizes: a 1 x 1 quad in XY, a unit box, a sphere of radius 0.5.
    expectNear(scene.meshes[0].bounds.max - scene.meshes[0].bounds.min, {1.0f, 1.0f, 0.0f});
    expectNear(scene.meshes[1].bounds.max - scene.meshes[1].bounds.min, {1.0f, 1.0f, 1.0f});
    expectNear(scene.meshes[2].bounds.max, {0.5f, 0.5f, 0.5f}, 1e-3f);
}

// ---- Values read --------------------------------------------------------------------------------

TEST(SceneLoader, ReadsEverySection) {
    const Scene scene = parse(R"({
        "camera": {"position": [1, 2, 3], "target": [0, 1, 0], "up": [0, 0, 2],
                   "fov_y": 35, "near": 0.5, "far": 50},
        "environment": {"color": [0.1, 0.2, 0.3]},
        "lights": [
            {"type": "point", "position": [0, 4, 0], "color": [1, 0.5, 0.25], "intensity": 3},
            {"type": "directional", "direction": [0, -10, 0]}],
        "objects": [
            {"name": "floor", "shape": "quad", "size": [4, 6],
             "transform": {"translate": [0, -1, 0], "rotate": [-90, 0, 0], "scale": 2},
             "material": {"color": [0.2, 0.3, 0.4], "metallic": 1, "roughness": 0.25,
                          "emissive": [0, 0, 5], "unlit": true, "double_sided": true},
             "mirror": {"reflectivity": 0.5, "tint": [1, 0.9, 0.8], "two_sided": true, "fresnel": true}},
            {"name": "crate", "shape": "box", "size": [1, 2, 3], "transform": {"scale": [1, -1, 2]}},
            {"name": "ball", "shape": "sphere", "radius": 2}],
        "render": {"reflections": false, "stencil": false, "clip_plane": false, "flip_winding": false,
                   "blend": false, "reflect_lights": false, "cull": false, "scissor": false,
                   "clip_mode": "oblique", "max_depth": 5, "msaa": 8}
    })");
    expectNear(scene.camera.position, {1, 2, 3});
    expectNear(scene.camera.target, {0, 1, 0});
    expectNear(scene.camera.up, {0, 0, 2});
    EXPECT_FLOAT_EQ(scene.camera.fov_y_deg, 35.0f);
    EXPECT_FLOAT_EQ(scene.camera.near, 0.5f);
    EXPECT_FLOAT_EQ(scene.camera.far, 50.0f);
    expectNear(scene.environment.color, {0.1f, 0.2f, 0.3f});

    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].type, LightType::Point);
    expectNear(scene.lights[0].position, {0, 4, 0});
    expectNear(scene.lights[0].color, {1, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(scene.lights[0].intensity, 3.0f);
    EXPECT_EQ(scene.lights[1].type, LightType::Directional);
    expectNear(scene.lights[1].direction, {0, -1, 0});  // normalized
    expectNear(scene.lights[1].color, {1, 1, 1});       // defaults
    EXPECT_FLOAT_EQ(scene.lights[1].intensity, 1.0f);

    ASSERT_EQ(scene.objects.size(), 3u);
    const Object& floor = scene.objects[0];
    EXPECT_EQ(floor.name, "floor");
    EXPECT_EQ(floor.shape, "quad");
    expectNear(floor.transform.translate, {0, -1, 0});
    expectNear(floor.transform.rotate_deg, {-90, 0, 0});
    expectNear(floor.transform.scale, {2, 2, 2});  // one number scales uniformly
    const Material& m = floor.parts.at(0).material;
    expectNear(m.color, {0.2f, 0.3f, 0.4f});
    EXPECT_FLOAT_EQ(m.metallic, 1.0f);
    EXPECT_FLOAT_EQ(m.roughness, 0.25f);
    expectNear(m.emissive, {0, 0, 5});
    EXPECT_TRUE(m.unlit);
    EXPECT_TRUE(m.double_sided);
    ASSERT_TRUE(floor.mirror.has_value());
    EXPECT_FLOAT_EQ(floor.mirror->reflectivity, 0.5f);
    expectNear(floor.mirror->tint, {1, 0.9f, 0.8f});
    EXPECT_TRUE(floor.mirror->two_sided);
    EXPECT_TRUE(floor.mirror->fresnel);
    const Mesh& floor_mesh = scene.meshes.at(floor.parts[0].mesh);
    expectNear(floor_mesh.bounds.max - floor_mesh.bounds.min, {4, 6, 0});

    const Object& crate = scene.objects[1];
    expectNear(crate.transform.scale, {1, -1, 2});  // negative scales are allowed
    const Mesh& crate_mesh = scene.meshes.at(crate.parts.at(0).mesh);
    expectNear(crate_mesh.bounds.max - crate_mesh.bounds.min, {1, 2, 3});
    const Mesh& ball_mesh = scene.meshes.at(scene.objects[2].parts.at(0).mesh);
    EXPECT_NEAR(ball_mesh.bounds.max.y, 2.0f, 1e-4f);

    EXPECT_FALSE(scene.render.reflections);
    EXPECT_FALSE(scene.render.stencil);
    EXPECT_FALSE(scene.render.clip_plane);
    EXPECT_FALSE(scene.render.flip_winding);
    EXPECT_FALSE(scene.render.blend);
    EXPECT_FALSE(scene.render.reflect_lights);
    EXPECT_FALSE(scene.render.cull);
    EXPECT_FALSE(scene.render.scissor);
    EXPECT_EQ(scene.render.clip_mode, ClipMode::Oblique);
    EXPECT_EQ(scene.render.max_depth, 5);
    EXPECT_EQ(scene.render.msaa, 8);
}

TEST(SceneLoader, MirrorDefaultsAndQuadPlane) {
    const Scene scene = parse(withObject(R"({"name": "m", "shape": "quad", "mirror": {}})"));
    const Object& o = scene.objects.at(0);
    ASSERT_TRUE(o.mirror.has_value());
    EXPECT_FLOAT_EQ(o.mirror->reflectivity, 0.85f);
    expectNear(o.mirror->tint, {1, 1, 1});
    EXPECT_FALSE(o.mirror->two_sided);
    EXPECT_FALSE(o.mirror->fresnel);
    // Without a material a mirror's base is dark and smooth (a deep corridor stays clear); with
    // one, the material's defaults stand for what it leaves out.
    expectNear(o.parts.at(0).material.color, {0.02f, 0.02f, 0.02f});
    EXPECT_FLOAT_EQ(o.parts.at(0).material.roughness, 0.1f);
    const Scene given = parse(withObject(R"({"name": "m", "shape": "quad", "material": {"metallic": 0}, "mirror": {}})"));
    expectNear(given.objects.at(0).parts.at(0).material.color, {0.8f, 0.8f, 0.8f});
    // A quad lies in its XY plane with its front face towards +Z.
    expectNear(o.mirror->local_plane.normal, {0, 0, 1});
    EXPECT_NEAR(o.mirror->local_plane.signedDistance({0.3f, -0.2f, 0.0f}), 0.0f, 1e-5f);
}

TEST(SceneLoader, IntegralFloatIsAnInteger) {
    EXPECT_EQ(parse(withSection("render", R"({"max_depth": 3.0})")).render.max_depth, 3);
}

TEST(SceneLoader, ColorsAboveOneAreAllowed) {
    expectNear(parse(withSection("environment", R"({"color": [2, 0, 10]})")).environment.color,
               {2, 0, 10});
}

// ---- Structure and type errors -----------------------------------------------------------------

TEST(SceneLoader, ObjectsIsRequired) {
    EXPECT_TRUE(failsWith("{}", "objects", {"missing"}));
    EXPECT_TRUE(failsWith(R"({"objects": {}})", "objects", {"expected an array"}));
}

TEST(SceneLoader, TopLevelMustBeAnObject) { EXPECT_TRUE(failsWith("[1, 2]", "", {"top level"})); }

TEST(SceneLoader, UnknownKeysAtEveryLevel) {
    EXPECT_TRUE(failsWith(R"({"objects": [], "camra": {}})", "camra", {"unknown key", "camera"}));
    EXPECT_TRUE(
        failsWith(withSection("camera", R"({"fov": 40})"), "camera.fov", {"unknown key", "fov_y"}));
    EXPECT_TRUE(failsWith(withSection("render", R"({"stencils": true})"), "render.stencils",
                          {"unknown key", "stencil"}));
    EXPECT_TRUE(
        failsWith(withSection("lights", R"([{"type": "point", "position": [0,0,0], "power": 2}])"),
                  "lights[0].power", {"unknown key"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "quad", "colour": [1,1,1]})"),
                          "objects[0].colour", {"unknown key"}));
    EXPECT_TRUE(failsWith(
        withObject(R"({"name": "a", "shape": "quad", "transform": {"translation": [0,0,0]}})"),
        "objects[0].transform.translation", {"unknown key", "translate"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "a", "shape": "quad", "material": {"metalness": 1}})"),
                  "objects[0].material.metalness", {"unknown key", "metallic"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "a", "shape": "quad", "mirror": {"reflectance": 1}})"),
                  "objects[0].mirror.reflectance", {"unknown key", "reflectivity"}));
}

TEST(SceneLoader, EnvironmentColorMustBeNonNegative) {
    EXPECT_TRUE(failsWith(withSection("environment", R"({"color": [0, -0.1, 0]})"),
                          "environment.color", {"0 or greater"}));
    EXPECT_TRUE(failsWith(withSection("environment", R"({"color": [0, 0, 0], "equirect": "a.hdr"})"),
                          "environment", {"one of"}));
    EXPECT_TRUE(failsWith(withSection("environment", R"({"cubemap": "sky/"})"), "environment.cubemap",
                          {"6 image files"}));
}

TEST(SceneLoader, WrongTypes) {
    EXPECT_TRUE(failsWith(withSection("camera", R"({"fov_y": "wide"})"), "camera.fov_y",
                          {"expected a number", "string"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"position": [1, 2]})"), "camera.position",
                          {"expected an array of 3 numbers"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"position": [1, "2", 3]})"), "camera.position",
                          {"expected an array of 3 numbers"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"target": 5})"), "camera.target",
                          {"expected an array of 3 numbers"}));
    EXPECT_TRUE(failsWith(withSection("camera", "[]"), "camera", {"expected an object"}));
    EXPECT_TRUE(failsWith(withSection("render", R"({"stencil": 1})"), "render.stencil",
                          {"expected true or false"}));
    EXPECT_TRUE(failsWith(withSection("render", R"({"clip_mode": 1})"), "render.clip_mode",
                          {"expected a string"}));
    EXPECT_TRUE(failsWith(withSection("lights", "{}"), "lights", {"expected an array"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": 7, "shape": "quad"})"), "objects[0].name",
                          {"expected a string"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "q", "shape": "quad", "size": [1, 1, 1]})"),
                          "objects[0].size", {"expected an array of 2 numbers"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "b", "shape": "box", "transform": {"scale": "big"}})"),
                  "objects[0].transform.scale", {"expected a number or an array of 3 numbers"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "b", "shape": "box", "material": {"unlit": "yes"}})"),
                  "objects[0].material.unlit", {"expected true or false"}));
}

TEST(SceneLoader, IntegersMustBeIntegers) {
    EXPECT_TRUE(failsWith(withSection("render", R"({"max_depth": 2.5})"), "render.max_depth",
                          {"expected an integer"}));
    EXPECT_TRUE(failsWith(withSection("render", R"({"msaa": 4.5})"), "render.msaa",
                          {"expected an integer"}));
    EXPECT_TRUE(failsWith(withSection("render", R"({"max_depth": "2"})"), "render.max_depth",
                          {"expected an integer"}));
}

TEST(SceneLoader, NonFiniteNumbersAreRejected) {
    // Beyond a double: nlohmann refuses it while parsing; the key path is still reported.
    EXPECT_TRUE(
        failsWith(withSection("camera", R"({"fov_y": 1e999})"), "camera.fov_y", {"not finite"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"position": [0, -1e999, 0]})"),
                          "camera.position[1]", {"not finite"}));
    // A double but beyond a float.
    EXPECT_TRUE(failsWith(withSection("camera", R"({"far": 1e39})"), "camera.far", {"not finite"}));
}

TEST(SceneLoader, MalformedJsonReportsLineAndColumn) {
    const std::string text = "{\n  \"objects\": [],\n  \"camera\": {\"fov_y\": 40,}\n}";
    // The stray "}" after the trailing comma is the 26th character of line 3.
    EXPECT_TRUE(failsWith(text, "", {"invalid JSON", "line 3, column 26"}));
    EXPECT_TRUE(failsWith("{\"objects\": [", "", {"invalid JSON", "line 1", "end of input"}));
}

TEST(SceneLoader, DuplicateKeysAreRejected) {
    EXPECT_TRUE(failsWith(R"({"objects": [], "camera": {"fov_y": 40, "fov_y": 50}})",
                          "camera.fov_y", {"duplicate key"}));
    EXPECT_TRUE(failsWith(R"({"objects": [{"name": "a", "shape": "quad", "name": "b"}]})",
                          "objects[0].name", {"duplicate key"}));
}

// ---- Value errors -------------------------------------------------------------------------------

TEST(SceneLoader, CameraErrors) {
    EXPECT_TRUE(
        failsWith(withSection("camera", R"({"fov_y": 0})"), "camera.fov_y", {"between 0 and 180"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"fov_y": 180})"), "camera.fov_y",
                          {"between 0 and 180"}));
    EXPECT_TRUE(
        failsWith(withSection("camera", R"({"near": 0})"), "camera.near", {"greater than 0"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"near": 2, "far": 2})"), "camera.far",
                          {"greater than near"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"up": [0, 0, 0]})"), "camera.up", {"zero"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"position": [0, 5, 0], "target": [0, 0, 0]})"),
                          "camera.up", {"parallel"}));
    EXPECT_TRUE(failsWith(withSection("camera", R"({"position": [1, 2, 3], "target": [1, 2, 3]})"),
                          "camera.target", {"equals the camera position"}));
}

TEST(SceneLoader, LightErrors) {
    auto light = [](const std::string& j) { return withSection("lights", "[" + j + "]"); };
    EXPECT_TRUE(failsWith(light(R"({"position": [0,0,0]})"), "lights[0].type", {"missing"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "area", "position": [0,0,0]})"), "lights[0].type",
                          {"unknown light type", "area", "spot"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "point"})"), "lights[0].position", {"missing"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "point", "position": [0,0,0], "direction": [0,-1,0]})"),
                          "lights[0].direction", {"point light"}));
    EXPECT_TRUE(
        failsWith(light(R"({"type": "directional", "direction": [0,-1,0], "position": [0,0,0]})"),
                  "lights[0].position", {"directional light"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "directional", "direction": [0,0,0]})"),
                          "lights[0].direction", {"zero"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "point", "position": [0,0,0], "intensity": -1})"),
                          "lights[0].intensity", {"0 or greater"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "point", "position": [0,0,0], "color": [1,-1,1]})"),
                          "lights[0].color", {"0 or greater"}));
}

TEST(SceneLoader, SpotLightsReadTheirConeAndRange) {
    const Scene scene = parse(withSection("lights", R"([
        {"type": "spot", "position": [1, 3, 0], "direction": [0, -2, 0], "intensity": 20, "range": 8,
         "inner_cone_deg": 10, "outer_cone_deg": 30},
        {"type": "spot", "position": [0, 2, 0], "direction": [1, 0, 0]},
        {"type": "point", "position": [0, 1, 0], "range": 3}])"));
    ASSERT_EQ(scene.lights.size(), 3u);
    const Light& spot = scene.lights[0];
    EXPECT_EQ(spot.type, LightType::Spot);
    expectNear(spot.position, {1, 3, 0});
    expectNear(spot.direction, {0, -1, 0});  // normalized
    EXPECT_FLOAT_EQ(spot.range, 8.0f);
    EXPECT_FLOAT_EQ(spot.inner_cone_deg, 10.0f);
    EXPECT_FLOAT_EQ(spot.outer_cone_deg, 30.0f);
    // The cone's ramp is 1 at the inner angle and 0 at the outer one (KHR_lights_punctual).
    const glm::vec2 cone = spot.coneScaleOffset();
    EXPECT_NEAR(std::cos(glm::radians(10.0f)) * cone.x + cone.y, 1.0f, 1e-4f);
    EXPECT_NEAR(std::cos(glm::radians(30.0f)) * cone.x + cone.y, 0.0f, 1e-4f);
    EXPECT_FLOAT_EQ(scene.lights[1].inner_cone_deg, 0.0f);  // defaults
    EXPECT_FLOAT_EQ(scene.lights[1].outer_cone_deg, 45.0f);
    EXPECT_FLOAT_EQ(scene.lights[1].range, 0.0f);
    EXPECT_FLOAT_EQ(scene.lights[2].range, 3.0f);
}

TEST(SceneLoader, SpotLightErrors) {
    auto light = [](const std::string& j) { return withSection("lights", "[" + j + "]"); };
    const std::string at = R"("type": "spot", "position": [0,2,0], "direction": [0,-1,0])";
    EXPECT_TRUE(failsWith(light(R"({"type": "spot", "direction": [0,-1,0]})"), "lights[0].position",
                          {"missing", "spot light"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "spot", "position": [0,2,0]})"), "lights[0].direction",
                          {"missing", "spot light"}));
    EXPECT_TRUE(failsWith(light("{" + at + R"(, "outer_cone_deg": 95})"), "lights[0].outer_cone_deg",
                          {"at most 90", "95"}));
    EXPECT_TRUE(failsWith(light("{" + at + R"(, "outer_cone_deg": 0})"), "lights[0].outer_cone_deg", {"above 0"}));
    EXPECT_TRUE(failsWith(light("{" + at + R"(, "inner_cone_deg": 30, "outer_cone_deg": 30})"),
                          "lights[0].inner_cone_deg", {"less than outer_cone_deg", "30"}));
    EXPECT_TRUE(failsWith(light("{" + at + R"(, "inner_cone_deg": 50})"), "lights[0].inner_cone_deg",
                          {"less than outer_cone_deg (45)"}));
    EXPECT_TRUE(failsWith(light("{" + at + R"(, "inner_cone_deg": -1})"), "lights[0].inner_cone_deg", {"from 0"}));
    EXPECT_TRUE(failsWith(light("{" + at + R"(, "range": 0})"), "lights[0].range", {"greater than 0"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "point", "position": [0,0,0], "range": -2})"), "lights[0].range",
                          {"greater than 0"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "directional", "direction": [0,-1,0], "range": 5})"), "lights[0].range",
                          {"directional light has no range"}));
    EXPECT_TRUE(failsWith(light(R"({"type": "point", "position": [0,0,0], "outer_cone_deg": 30})"),
                          "lights[0].outer_cone_deg", {"only a spot light"}));
}

TEST(SceneLoader, ObjectNameErrors) {
    EXPECT_TRUE(failsWith(withObject(R"({"shape": "quad"})"), "objects[0].name", {"missing"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "", "shape": "quad"})"), "objects[0].name", {"empty"}));
    EXPECT_TRUE(
        failsWith(R"({"objects": [{"name": "a", "shape": "quad"}, {"name": "b", "shape": "box"},
                                          {"name": "a", "shape": "sphere"}]})",
                  "objects[2].name", {"duplicate name", "\"a\"", "objects[0]"}));
}

TEST(SceneLoader, ShapeErrors) {
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a"})"), "objects[0].shape", {"missing"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "cone"})"), "objects[0].shape",
                          {"unknown shape", "cone"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "box", "radius": 1})"),
                          "objects[0].radius", {"not a parameter of a box", "size"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "sphere", "size": [1, 1, 1]})"),
                          "objects[0].size", {"not a parameter of a sphere", "radius"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "quad", "model": "x.obj"})"),
                          "objects[0].model", {"not a parameter of a quad"}));
    EXPECT_TRUE(failsWith(
        withObject(R"({"name": "a", "shape": "mesh", "size": [1, 1, 1], "model": "x.obj"})"),
        "objects[0].size", {"not a parameter of a mesh", "model"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "quad", "size": [1, 0]})"),
                          "objects[0].size", {"greater than 0"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "box", "size": [1, 1, -1]})"),
                          "objects[0].size", {"greater than 0"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "sphere", "radius": 0})"),
                          "objects[0].radius", {"greater than 0"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "mesh"})"), "objects[0].model",
                          {"missing"}));
}

TEST(SceneLoader, TransformAndMaterialErrors) {
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "box", "transform": {"scale": 0}})"),
                          "objects[0].transform.scale", {"zero-size"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "a", "shape": "box", "transform": {"scale": [1, 0, 1]}})"),
                  "objects[0].transform.scale", {"zero-size"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "a", "shape": "box", "material": {"metallic": 1.5}})"),
                  "objects[0].material.metallic", {"from 0 to 1"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "a", "shape": "box", "material": {"roughness": -0.1}})"),
                  "objects[0].material.roughness", {"from 0 to 1"}));
    EXPECT_TRUE(failsWith(
        withObject(R"({"name": "a", "shape": "box", "material": {"emissive": [0, 0, -1]}})"),
        "objects[0].material.emissive", {"0 or greater"}));
}

TEST(SceneLoader, TextureMirrorKeysAndDefaults) {
    const Scene stencil = parse(withObject(R"({"name": "m", "shape": "quad", "mirror": {}})"));
    EXPECT_EQ(stencil.objects.at(0).mirror->method, MirrorMethod::Stencil);
    const Scene sharp = parse(withObject(R"({"name": "m", "shape": "quad", "mirror": {"method": "texture"}})"));
    const Mirror& s = *sharp.objects.at(0).mirror;
    EXPECT_EQ(s.method, MirrorMethod::Texture);
    EXPECT_FLOAT_EQ(s.resolution_scale, 1.0f);
    EXPECT_FLOAT_EQ(s.roughness, 0.0f);
    EXPECT_FLOAT_EQ(s.guard_band, 0.0f) << "no margin where nothing is blurred or bent";
    EXPECT_EQ(s.blur, MirrorBlur::Distance);
    // Roughness from the material, and then a guard band for the blur.
    const Scene glossy = parse(withObject(
        R"({"name": "m", "shape": "quad", "material": {"roughness": 0.3}, "mirror": {"method": "texture"}})"));
    EXPECT_FLOAT_EQ(glossy.objects.at(0).mirror->roughness, 0.3f);
    EXPECT_FLOAT_EQ(glossy.objects.at(0).mirror->guard_band, 0.1f);
    const Scene all = parse(withObject(R"({"name": "m", "shape": "quad", "material": {"roughness": 0.3},
        "mirror": {"method": "texture", "resolution_scale": 0.5, "roughness": 0.2, "blur": "uniform",
                   "distortion": 0.5, "guard_band": 0.25}})"));
    const Mirror& a = *all.objects.at(0).mirror;
    EXPECT_FLOAT_EQ(a.resolution_scale, 0.5f);
    EXPECT_FLOAT_EQ(a.roughness, 0.2f);
    EXPECT_EQ(a.blur, MirrorBlur::Uniform);
    EXPECT_FLOAT_EQ(a.distortion, 0.5f);
    EXPECT_FLOAT_EQ(a.guard_band, 0.25f);
    // A stencil mirror keeps ignoring its material's roughness for the reflection.
    const Scene stencil_glossy = parse(
        withObject(R"({"name": "m", "shape": "quad", "material": {"roughness": 0.3}, "mirror": {}})"));
    EXPECT_FLOAT_EQ(stencil_glossy.objects.at(0).mirror->roughness, 0.0f);
}

TEST(SceneLoader, UvScaleRepeatsTextures) {
    const Scene one = parse(withObject(R"({"name": "a", "shape": "quad", "material": {"uv_scale": 4}})"));
    EXPECT_FLOAT_EQ(one.objects.at(0).parts.at(0).material.uv_scale.x, 4.0f);
    EXPECT_FLOAT_EQ(one.objects.at(0).parts.at(0).material.uv_scale.y, 4.0f);
    const Scene two = parse(withObject(R"({"name": "a", "shape": "quad", "material": {"uv_scale": [2, 3]}})"));
    EXPECT_FLOAT_EQ(two.objects.at(0).parts.at(0).material.uv_scale.y, 3.0f);
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "quad", "material": {"uv_scale": 0}})"),
                          "objects[0].material.uv_scale", {"above 0"}));
}

TEST(SceneLoader, TextureMirrorErrors) {
    const auto mirror = [](const std::string& keys) {
        return withObject(R"({"name": "m", "shape": "quad", "mirror": {)" + keys + "}}");
    };
    EXPECT_TRUE(failsWith(mirror(R"("method": "mirror")"), "objects[0].mirror.method",
                          {"unknown mirror method", "\"stencil\"", "\"texture\""}));
    EXPECT_TRUE(failsWith(mirror(R"("method": "texture", "resolution_scale": 0)"), "objects[0].mirror.resolution_scale",
                          {"above 0", "at most 1"}));
    EXPECT_TRUE(failsWith(mirror(R"("method": "texture", "resolution_scale": 1.5)"),
                          "objects[0].mirror.resolution_scale", {"above 0", "at most 1"}));
    EXPECT_TRUE(failsWith(mirror(R"("method": "texture", "roughness": 1.2)"), "objects[0].mirror.roughness",
                          {"from 0 to 1"}));
    EXPECT_TRUE(failsWith(mirror(R"("method": "texture", "roughness": -0.1)"), "objects[0].mirror.roughness",
                          {"from 0 to 1"}));
    EXPECT_TRUE(failsWith(mirror(R"("method": "texture", "blur": "gaussian")"), "objects[0].mirror.blur",
                          {"unknown blur", "\"distance\"", "\"uniform\""}));
    EXPECT_TRUE(failsWith(mirror(R"("method": "texture", "guard_band": 2)"), "objects[0].mirror.guard_band",
                          {"from 0 to 1"}));
    // What only a texture can do, asked of a stencil mirror, is named rather than ignored.
    for (const char* key : {"roughness", "resolution_scale", "distortion", "guard_band"})
        EXPECT_TRUE(failsWith(mirror("\"" + std::string(key) + "\": 0.5"), std::string("objects[0].mirror.") + key,
                              {"needs \"method\": \"texture\""}))
            << key;
}

TEST(SceneLoader, MirrorErrors) {
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "m", "shape": "quad", "mirror": {"reflectivity": 1.2}})"),
                  "objects[0].mirror.reflectivity", {"from 0 to 1"}));
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "m", "shape": "quad", "mirror": {"tint": [1, 1, -1]}})"),
                  "objects[0].mirror.tint", {"0 or greater"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "m", "shape": "quad", "mirror": {"fresnel": 0}})"),
                          "objects[0].mirror.fresnel", {"expected true or false"}));
    EXPECT_TRUE(failsWith(withObject(R"({"name": "m", "shape": "quad", "mirror": true})"),
                          "objects[0].mirror", {"expected an object"}));
}

TEST(SceneLoader, MirrorOnSphereIsRejected) {
    EXPECT_TRUE(failsWith(R"({"objects": [{"name": "floor", "shape": "quad"},
                                          {"name": "ball", "shape": "sphere", "mirror": {}}]})",
                          "objects[1].mirror", {"ball", "not planar"}));
}

TEST(SceneLoader, MirrorOnBoxIsRejected) {
    EXPECT_TRUE(failsWith(withObject(R"({"name": "crate", "shape": "box", "mirror": {}})"),
                          "objects[0].mirror", {"crate", "not planar"}));
}

TEST(SceneLoader, RenderErrors) {
    EXPECT_TRUE(failsWith(withSection("render", R"({"clip_mode": "near_plane"})"),
                          "render.clip_mode", {"clip_distance", "oblique"}));
    EXPECT_TRUE(
        failsWith(withSection("render", R"({"max_depth": 9})"), "render.max_depth", {"0 to 8"}));
    EXPECT_TRUE(
        failsWith(withSection("render", R"({"max_depth": -1})"), "render.max_depth", {"0 to 8"}));
    EXPECT_TRUE(
        failsWith(withSection("render", R"({"msaa": 3})"), "render.msaa", {"1, 2, 4 or 8"}));
    EXPECT_TRUE(
        failsWith(withSection("render", R"({"msaa": 16})"), "render.msaa", {"1, 2, 4 or 8"}));
}

// ---- Overrides ----------------------------------------------------------------------------------

constexpr const char* kTwoObjects = R"({
    "objects": [
        {"name": "floor", "shape": "quad", "mirror": {"reflectivity": 0.9}},
        {"name": "ball", "shape": "sphere", "radius": 1}]})";

TEST(SceneLoader, OverrideByIndexAndByName) {
    const Scene scene =
        parse(kTwoObjects, {"objects.0.mirror.reflectivity=0.25", "objects.ball.radius=3"});
    EXPECT_FLOAT_EQ(scene.objects.at(0).mirror->reflectivity, 0.25f);
    EXPECT_NEAR(scene.meshes.at(scene.objects.at(1).parts.at(0).mesh).bounds.max.x, 3.0f, 1e-4f);
    const Scene by_name = parse(kTwoObjects, {"objects.floor.mirror.reflectivity=0.5"});
    EXPECT_FLOAT_EQ(by_name.objects.at(0).mirror->reflectivity, 0.5f);
}

TEST(SceneLoader, OverridesApplyInOrderAndCreateKeys) {
    // kTwoObjects has no camera, render or transform: the overrides create them.
    const Scene scene =
        parse(kTwoObjects, {"camera.fov_y=30", "camera.position=[0,2,5]", "render.stencil=false",
                            "render.msaa=2", "render.msaa=1", "objects.ball.transform.scale=2"});
    EXPECT_FLOAT_EQ(scene.camera.fov_y_deg, 30.0f);
    expectNear(scene.camera.position, {0, 2, 5});
    EXPECT_FALSE(scene.render.stencil);
    EXPECT_EQ(scene.render.msaa, 1) << "the later override wins";
    expectNear(scene.objects.at(1).transform.scale, {2, 2, 2});
    // A whole mirror section made from nothing turns a sphere-turned-quad into a mirror.
    const Scene quad = parse(R"({"objects": [{"name": "ball", "shape": "sphere"}]})",
                             {"objects.ball.shape=quad", "objects.ball.mirror.two_sided=true"});
    ASSERT_TRUE(quad.objects.at(0).mirror.has_value());
    EXPECT_TRUE(quad.objects.at(0).mirror->two_sided);
    EXPECT_EQ(quad.objects.at(0).shape, "quad");
    // Overrides reach validation: a quad with the sphere's radius left over is an error.
    EXPECT_TRUE(failsWith(kTwoObjects, "objects[1].radius", {"not a parameter of a quad"},
                          {"objects.ball.shape=quad"}));
}

TEST(SceneLoader, OverrideValueFallsBackToAString) {
    EXPECT_EQ(parse(kTwoObjects, {"render.clip_mode=oblique"}).render.clip_mode, ClipMode::Oblique);
    EXPECT_EQ(parse(kTwoObjects, {"render.clip_mode=\"oblique\""}).render.clip_mode,
              ClipMode::Oblique);
    // A value that is a string where a number belongs is caught by validation, naming the scene.
    EXPECT_TRUE(
        failsWith(kTwoObjects, "camera.fov_y", {"expected a number"}, {"camera.fov_y=wide"}));
}

TEST(SceneLoader, OverridesAreValidated) {
    EXPECT_TRUE(failsWith(kTwoObjects, "render.msaa", {"1, 2, 4 or 8"}, {"render.msaa=3"}));
    EXPECT_TRUE(
        failsWith(kTwoObjects, "render.stencils", {"unknown key"}, {"render.stencils=false"}));
    EXPECT_TRUE(failsWith(kTwoObjects, "objects[0].mirror.reflectivity", {"from 0 to 1"},
                          {"objects.floor.mirror.reflectivity=2"}));
}

TEST(SceneLoader, BadOverrides) {
    const std::string set = "--set";
    EXPECT_TRUE(failsWith(kTwoObjects, "render.stencil", {"'='"}, {"render.stencil"}, ".", set));
    EXPECT_TRUE(failsWith(kTwoObjects, "", {"empty key path"}, {"=1"}, ".", set));
    EXPECT_TRUE(failsWith(kTwoObjects, "render..stencil", {"empty segment"},
                          {"render..stencil=true"}, ".", set));
    EXPECT_TRUE(failsWith(kTwoObjects, "objects.2.radius", {"out of range", "2 elements"},
                          {"objects.2.radius=1"}, ".", set));
    EXPECT_TRUE(failsWith(kTwoObjects, "objects.wall.radius", {"no element named", "wall"},
                          {"objects.wall.radius=1"}, ".", set));
    EXPECT_TRUE(failsWith(kTwoObjects, "objects.ball.radius.x",
                          {"objects.ball.radius", "not an object"}, {"objects.ball.radius.x=1"},
                          ".", set));
    EXPECT_TRUE(
        failsWith(kTwoObjects, "camera.fov_y", {"not finite"}, {"camera.fov_y=1e999"}, ".", set));
}

// ---- Files
// ----------------------------------------------------------------------------------------

TEST_F(SceneLoaderFiles, PlanarMeshMirrorFindsItsPlane) {
    write("models/floor.obj", kPlanarQuadObj);
    const Scene scene =
        parse(withObject(R"({"name": "floor", "shape": "mesh", "model": "models/floor.obj",
                                            "mirror": {"reflectivity": 0.7}})"),
              {}, dir());
    const Object& floor = scene.objects.at(0);
    ASSERT_FALSE(floor.parts.empty());
    ASSERT_TRUE(floor.mirror.has_value());
    EXPECT_FLOAT_EQ(floor.mirror->reflectivity, 0.7f);
    expectNear(floor.mirror->local_plane.normal, {0, 1, 0});
    EXPECT_NEAR(floor.mirror->local_plane.signedDistance({5, 0.25f, -3}), 0.0f, 1e-5f);
}

TEST_F(SceneLoaderFiles, NonPlanarMeshMirrorIsRejected) {
    write("tetra.obj", kTetrahedronObj);
    EXPECT_TRUE(failsWith(
        withObject(R"({"name": "tetra", "shape": "mesh", "model": "tetra.obj", "mirror": {}})"),
        "objects[0].mirror", {"tetra", "not planar"}, {}, dir()));
    // Without a mirror the same model loads.
    EXPECT_EQ(
        parse(withObject(R"({"name": "tetra", "shape": "mesh", "model": "tetra.obj"})"), {}, dir())
            .objects.at(0)
            .shape,
        "mesh");
}

TEST_F(SceneLoaderFiles, MissingOrUnsupportedModel) {
    EXPECT_TRUE(
        failsWith(withObject(R"({"name": "a", "shape": "mesh", "model": "nowhere/gone.obj"})"),
                  "objects[0].model", {"not found", "gone.obj"}, {}, dir()));
    write("model.fbx", "not a model");
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "mesh", "model": "model.fbx"})"),
                          "objects[0].model", {"unsupported", "model.fbx"}, {}, dir()));
    write("broken.obj", "v 0 0 0\n");  // no faces
    EXPECT_TRUE(failsWith(withObject(R"({"name": "a", "shape": "mesh", "model": "broken.obj"})"),
                          "objects[0].model", {"broken.obj"}, {}, dir()));
}

TEST_F(SceneLoaderFiles, SceneMaterialReplacesOnlyTheFactorsItSets) {
    write("painted.obj", std::string("mtllib painted.mtl\nusemtl paint\n") + kPlanarQuadObj);
    write("painted.mtl", "newmtl paint\nKd 0.2 0.4 0.6\n");
    const std::string object = R"({"name": "p", "shape": "mesh", "model": "painted.obj")";
    const Scene plain = parse(withObject(object + "}"), {}, dir());
    expectNear(plain.objects.at(0).parts.at(0).material.color, {0.2f, 0.4f, 0.6f});

    const Scene scene =
        parse(withObject(object + R"(, "material": {"roughness": 0.1, "double_sided": true}})"), {},
              dir());
    for (const MeshPart& part : scene.objects.at(0).parts) {
        expectNear(part.material.color, {0.2f, 0.4f, 0.6f});  // from the model
        EXPECT_FLOAT_EQ(part.material.roughness, 0.1f);       // from the scene
        EXPECT_TRUE(part.material.double_sided);
    }
}

TEST_F(SceneLoaderFiles, SceneMaterialKeepsModelTextures) {
    // The repository's textured glTF box, found from this source file.
    const fs::path box =
        fs::absolute(fs::path(__FILE__)).parent_path().parent_path().parent_path() / "assets" /
        "models" / "BoxTextured.glb";
    if (!fs::exists(box)) GTEST_SKIP() << "no " << box;
    const std::string object =
        R"({"name": "box", "shape": "mesh", "model": ")" + box.generic_string() + "\"";
    const Scene plain = parse(withObject(object + "}"), {}, dir());
    const int texture = plain.objects.at(0).parts.at(0).material.base_color_texture;
    ASSERT_GE(texture, 0) << "BoxTextured.glb should have a base colour texture";
    const Scene scene =
        parse(withObject(object + R"(, "material": {"color": [1, 0, 0]}})"), {}, dir());
    EXPECT_EQ(scene.objects.at(0).parts.at(0).material.base_color_texture, texture);
    expectNear(scene.objects.at(0).parts.at(0).material.color, {1, 0, 0});
}

TEST_F(SceneLoaderFiles, LoadSceneResolvesModelsAgainstTheFile) {
    write("scenes/models/floor.obj", kPlanarQuadObj);
    write("scenes/room.json",
          withObject(
              R"({"name": "floor", "shape": "mesh", "model": "models/floor.obj", "mirror": {}})"));
    const std::string path = (dir_ / "scenes" / "room.json").string();
    const Scene scene = loadScene(path, {"objects.floor.mirror.fresnel=true"});
    EXPECT_EQ(scene.source, path);
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_TRUE(scene.objects[0].mirror->fresnel);
}

TEST_F(SceneLoaderFiles, LoadSceneErrorsNameTheFile) {
    const std::string missing = (dir_ / "missing.json").string();
    try {
        loadScene(missing);
        ADD_FAILURE() << "loaded a missing file";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), missing);
    }
    write("bad.json", R"({"objects": [], "render": {"msaa": 5}})");
    const std::string bad = (dir_ / "bad.json").string();
    try {
        loadScene(bad);
        ADD_FAILURE() << "loaded an invalid scene";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), bad);
        EXPECT_EQ(e.key(), "render.msaa");
    }
}

// ---- The built-in default scene -----------------------------------------------------------------

TEST(SceneLoader, DefaultSceneLoads) {
    const auto resource = findResource("default_scene.json");
    if (!resource) GTEST_SKIP() << "default_scene.json is not embedded in this build";
    EXPECT_EQ(defaultSceneJson(), std::string(resource->text()));
    const Scene scene = loadDefaultScene();
    EXPECT_EQ(scene.source, "builtin:/default_scene.json");
    EXPECT_FALSE(scene.objects.empty());
    for (const Object& o : scene.objects) {
        EXPECT_FALSE(o.parts.empty()) << o.name;
        if (o.mirror) {
            EXPECT_NEAR(glm::length(o.mirror->local_plane.normal), 1.0f, 1e-4f) << o.name;
        }
    }
    // Overrides work on it too.
    EXPECT_EQ(loadDefaultScene({"render.max_depth=0"}).render.max_depth, 0);
}

}  // namespace
}  // namespace speculum
