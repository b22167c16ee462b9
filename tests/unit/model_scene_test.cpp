// A model as the scene (speculum/model_scene.hpp) without GL: the glTF's cameras and
// KHR_lights_punctual lights at their nodes' world transforms, the default camera, light and
// floor, --camera and --floor errors, and --set on the built scene.
#include "speculum/model_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "gltf_writer.hpp"
#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"
#include "test_dir.hpp"

namespace speculum {
namespace {

using nlohmann::json;
using test::addNode;
using test::rotationJson;
using test::vec3Json;

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

// The world matrix of a node under a parent, each as T · R (glTF 2.0 §3.5.2), built directly.
glm::mat4 trMatrix(glm::vec3 t, glm::quat r) { return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r); }

const glm::quat kParentRotation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0));
const glm::vec3 kParentTranslation{1.0f, 2.0f, 0.0f};
const glm::quat kChildRotation = glm::angleAxis(glm::radians(-40.0f), glm::vec3(1, 0, 0));
const glm::vec3 kChildTranslation{0.0f, 1.0f, 3.0f};

// The square at the origin, and a parent node whose child places whatever `child` says.
std::string writeModel(const std::string& name, const json& child, const json& extra = json::object()) {
    json doc = test::squareGltf();
    addNode(doc, {{"mesh", 0}});
    const int parent = addNode(doc, {{"translation", vec3Json(kParentTranslation)}, {"rotation", rotationJson(kParentRotation)}});
    json c = child;
    c["translation"] = vec3Json(kChildTranslation);
    c["rotation"] = rotationJson(kChildRotation);
    const int index = addNode(doc, c, false);
    doc["nodes"][parent]["children"] = {index};
    doc.update(extra);
    const std::string path = (test::freshTestDir("model_scene") / name).string();
    test::writeText(path, doc.dump());
    return path;
}

const glm::mat4 kChildWorld = trMatrix(kParentTranslation, kParentRotation) * trMatrix(kChildTranslation, kChildRotation);

TEST(ModelScene, KhrLightsArePlacedAtTheirNodesWorldTransform) {
    const json lights = {{"KHR_lights_punctual",
                          {{"lights", {{{"type", "spot"}, {"name", "key"}, {"color", {1, 0.5, 0.25}}, {"intensity", 30},
                                        {"range", 7}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}}}}}}};
    const std::string path = writeModel("spot.gltf", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
                                        {{"extensions", lights}, {"extensionsUsed", {"KHR_materials_unlit", "KHR_lights_punctual"}}});
    const Scene scene = loadModelScene(path);
    ASSERT_EQ(scene.lights.size(), 1u) << "the file's light replaces the default key light";
    const Light& l = scene.lights[0];
    EXPECT_EQ(l.type, LightType::Spot);
    expectNear(l.position, glm::vec3(kChildWorld[3]));
    // KHR_lights_punctual: a light points along its node's −Z.
    expectNear(l.direction, glm::normalize(glm::vec3(kChildWorld * glm::vec4(0, 0, -1, 0))));
    expectNear(l.color, {1, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(l.intensity, 30.0f);  // candela in both
    EXPECT_FLOAT_EQ(l.range, 7.0f);
    EXPECT_NEAR(l.inner_cone_deg, 0.2 * 180.0 / M_PI, 1e-4);
    EXPECT_NEAR(l.outer_cone_deg, 0.6 * 180.0 / M_PI, 1e-4);
}

TEST(ModelScene, PointAndDirectionalLightsAndTheLimitOfEight) {
    json defs = json::array();
    defs.push_back({{"type", "directional"}, {"intensity", 3}});
    for (int i = 0; i < 9; ++i) defs.push_back({{"type", "point"}, {"intensity", i}, {"name", "bulb" + std::to_string(i)}});
    json doc = test::squareGltf();
    addNode(doc, {{"mesh", 0}});
    for (int i = 0; i < 10; ++i)
        addNode(doc, {{"translation", {i, 1, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}});
    doc["extensions"] = {{"KHR_lights_punctual", {{"lights", defs}}}};
    const std::string path = (test::freshTestDir("model_scene") / "many.gltf").string();
    test::writeText(path, doc.dump());
    testing::internal::CaptureStderr();
    const Scene scene = loadModelScene(path);
    const std::string warnings = testing::internal::GetCapturedStderr();
    ASSERT_EQ(scene.lights.size(), 8u);
    EXPECT_EQ(scene.lights[0].type, LightType::Directional);
    expectNear(scene.lights[0].direction, {0, 0, -1});  // an untransformed node's −Z
    EXPECT_FLOAT_EQ(scene.lights[0].intensity, 3.0f);  // lux in both
    EXPECT_EQ(scene.lights[3].type, LightType::Point);
    expectNear(scene.lights[3].position, {3, 1, 0});
    EXPECT_NE(warnings.find("at most 8"), std::string::npos) << warnings;
    EXPECT_NE(warnings.find("bulb7, bulb8"), std::string::npos) << warnings;
}

TEST(ModelScene, GltfCameraIsTheNodesViewWithTheFilesParameters) {
    const json cameras = {{{"type", "perspective"}, {"name", "main"},
                           {"perspective", {{"yfov", 0.7}, {"znear", 0.05}, {"zfar", 40}, {"aspectRatio", 3.0}}}},
                          {{"type", "perspective"}, {"name", "wide"}, {"perspective", {{"yfov", 1.2}, {"znear", 0.1}}}}};
    json doc_extra = {{"cameras", cameras}};
    const std::string path = writeModel("camera.gltf", {{"camera", 0}, {"name", "camera_node"}}, doc_extra);
    const Scene scene = loadModelScene(path);
    const Camera& c = scene.camera;
    expectNear(c.position, glm::vec3(kChildWorld[3]));
    // §3.10: the camera looks along its node's −Z, +Y up.
    expectNear(glm::normalize(c.target - c.position), glm::normalize(glm::vec3(kChildWorld * glm::vec4(0, 0, -1, 0))));
    expectNear(glm::normalize(c.up), glm::normalize(glm::vec3(kChildWorld * glm::vec4(0, 1, 0, 0))));
    EXPECT_NEAR(c.fov_y_deg, 0.7 * 180.0 / M_PI, 1e-4);
    EXPECT_FLOAT_EQ(c.near, 0.05f);
    EXPECT_FLOAT_EQ(c.far, 40.0f);
    // By node name too; a camera no node places cannot be chosen (and is warned about).
    EXPECT_NO_THROW(loadModelScene(path, {.camera = "camera_node"}));
    EXPECT_NO_THROW(loadModelScene(path, {.camera = "main"}));
    try {
        loadModelScene(path, {.camera = "1"});
        ADD_FAILURE() << "camera 1 is placed by no node";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "--camera");
        EXPECT_NE(e.reason().find("has no camera 1"), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find("0 (\"main\")"), std::string::npos) << e.what();
    }
}

TEST(ModelScene, InfiniteFarIsBoundedPastTheFloor) {
    // glTF 2.0 §3.10.2: without zfar the projection is infinite; Speculum's depth buffer needs a
    // far plane, set beyond everything the scene holds.
    const json cameras = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.01}}}}};
    const std::string path = writeModel("infinite.gltf", {{"camera", 0}}, {{"cameras", cameras}});
    const Scene scene = loadModelScene(path);
    const Aabb floor = scene.objectBounds(*scene.find("floor"));
    const glm::vec3 floor_centre = scene.find("floor")->transform.translate;
    float farthest = 0.0f;
    for (float dx : {floor.min.x, floor.max.x})
        for (float dz : {floor.min.y, floor.max.y})  // the quad's local XY lies in the world's XZ
            farthest = std::max(farthest, glm::distance(scene.camera.position, floor_centre + glm::vec3(dx, 0, dz)));
    EXPECT_FLOAT_EQ(scene.camera.near, 0.01f);
    EXPECT_GT(scene.camera.far, farthest);
    EXPECT_LE(scene.camera.far / scene.camera.near, 1e6f + 1.0f);
}

TEST(ModelScene, CameraErrorsNameTheCameraAndListTheFilesCameras) {
    const json cameras = {{{"type", "orthographic"}, {"name", "top"},
                           {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}};
    const std::string path = writeModel("ortho.gltf", {{"camera", 0}}, {{"cameras", cameras}});
    auto fails = [&](const std::string& camera, const std::string& words) {
        try {
            loadModelScene(path, {.camera = camera});
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), "--camera");
            EXPECT_NE(e.reason().find(words), std::string::npos) << e.what();
            return;
        }
        ADD_FAILURE() << "--camera " << camera << " loaded";
    };
    fails("nope", "no camera named \"nope\"; the file's cameras: 0 (\"top\") orthographic");
    fails("7", "has no camera 7");
    fails("top", "orthographic; Speculum's cameras are perspective only");
    // Without --camera, an orthographic camera is passed over for the framing camera.
    testing::internal::CaptureStderr();
    const Scene scene = loadModelScene(path);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("orthographic"), std::string::npos);
    EXPECT_FLOAT_EQ(scene.camera.fov_y_deg, 45.0f);
    // glTF 2.0 §5.12: yfov must be above 0.
    const json bad = {{{"type", "perspective"}, {"perspective", {{"yfov", 0}, {"znear", 0.1}}}}};
    const std::string bad_path = writeModel("bad.gltf", {{"camera", 0}}, {{"cameras", bad}});
    try {
        loadModelScene(bad_path);
        ADD_FAILURE() << "yfov 0 loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "cameras[0].perspective.yfov") << e.what();
    }
}

TEST(ModelScene, FramingCameraKeyLightEnvironmentAndFloor) {
    const std::string path = writeModel("plain.gltf", json::object());
    const Scene scene = loadModelScene(path);
    // The square (side 1, at the origin, in XY): bounds [-0.5, 0.5]² × {0}.
    const float radius = std::sqrt(0.5f);
    ASSERT_EQ(scene.objects.size(), 2u);
    const Object& floor = *scene.find("floor");
    ASSERT_TRUE(floor.mirror.has_value());
    EXPECT_NEAR(floor.transform.translate.y, -0.5f, 1e-2f * radius);
    EXPECT_LE(floor.transform.translate.y, -0.5f);
    const Aabb floor_bounds = scene.objectBounds(floor);
    EXPECT_NEAR(floor_bounds.max.x - floor_bounds.min.x, 6.0f * radius, 1e-4f);
    // The whole bounding sphere in view: its angular radius within half the field of view.
    const Camera& c = scene.camera;
    EXPECT_FLOAT_EQ(c.fov_y_deg, 45.0f);
    const float distance = glm::distance(c.position, glm::vec3(0.0f));
    EXPECT_LT(std::asin(radius / distance), glm::radians(22.5f));
    EXPECT_GT(c.position.y, 0.0f) << "looking slightly down";
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].type, LightType::Directional);
    EXPECT_EQ(scene.environment.kind, EnvironmentKind::Equirect);
    EXPECT_GT(scene.environment.equirect.width, 0);

    EXPECT_FALSE(loadModelScene(path, {.floor = FloorKind::Plain}).find("floor")->mirror.has_value());
    EXPECT_EQ(loadModelScene(path, {.floor = FloorKind::None}).objects.size(), 1u);
    EXPECT_THROW(parseFloorKind("wood"), Error);
}

TEST(ModelScene, SetOverridesApplyToTheBuiltScene) {
    const std::string path = writeModel("set.gltf", json::object());
    const Scene scene = loadModelScene(path, {}, {"objects.floor.mirror.reflectivity=0.3", "lights.0.intensity=7",
                                                  "camera.fov_y=30", "objects.model.material.color=[0,1,0]"});
    EXPECT_FLOAT_EQ(scene.find("floor")->mirror->reflectivity, 0.3f);
    EXPECT_FLOAT_EQ(scene.lights[0].intensity, 7.0f);
    EXPECT_FLOAT_EQ(scene.camera.fov_y_deg, 30.0f);
    expectNear(scene.find("model")->parts.at(0).material.color, {0, 1, 0});
    try {
        loadModelScene(path, {}, {"camera.fov_y=300"});
        ADD_FAILURE() << "fov 300 loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "camera.fov_y");
        EXPECT_EQ(e.file(), path);
    }
}

TEST(ModelScene, ObjHasNoCamerasAndSceneFilesAreNotModels) {
    EXPECT_TRUE(isModelFile("a/b.GLB"));
    EXPECT_TRUE(isModelFile("x.obj"));
    EXPECT_FALSE(isModelFile("scene.json"));
    const std::string teapot = std::string(SPECULUM_ASSET_DIR) + "/models/teapot.obj";
    EXPECT_EQ(loadModelScene(teapot).objects.size(), 2u);
    try {
        loadModelScene(teapot, {.camera = "0"});
        ADD_FAILURE() << "an OBJ camera was chosen";
    } catch (const Error& e) {
        EXPECT_NE(e.reason().find("OBJ file, which holds no cameras"), std::string::npos) << e.what();
    }
}

// glTF 2.0 §3.5.1: a file of two scenes placing the square at x = −3 (scene 0) and x = 4 (scene
// 1, the file's `scene`). A mesh object shows the file's scene, or the one its `scene` key
// names; `--scene` does the same for a model shown as the scene.
TEST(ModelScene, SceneKeyAndOptionChooseOneOfTheFilesScenes) {
    json doc = test::squareGltf();
    addNode(doc, {{"mesh", 0}, {"translation", {-3, 0, 0}}});
    const int second = addNode(doc, {{"mesh", 0}, {"translation", {4, 0, 0}}}, false);
    doc["scenes"].push_back({{"nodes", {second}}});
    doc["scene"] = 1;
    const std::filesystem::path dir = test::freshTestDir("model_scenes");
    test::writeText((dir / "two.gltf").string(), doc.dump());
    const auto placedAt = [](const Scene& scene, const std::string& object) { return scene.find(object)->parts.at(0).local[3].x; };
    const auto load = [&](const std::string& extra) {
        return parseScene(R"({"objects": [{"name": "m", "shape": "mesh", "model": "two.gltf")" + extra + "}]}", "room.json",
                          dir.string());
    };
    EXPECT_FLOAT_EQ(placedAt(load(""), "m"), 4.0f);  // the file's `scene`
    EXPECT_FLOAT_EQ(placedAt(load(R"(, "scene": 0)"), "m"), -3.0f);
    EXPECT_FLOAT_EQ(placedAt(load(R"(, "scene": 1)"), "m"), 4.0f);
    const auto refused = [&](const std::string& extra, const std::string& key, const std::string& words) {
        try {
            load(extra);
            ADD_FAILURE() << extra << " loaded";
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), "room.json") << e.what();
            EXPECT_EQ(e.key(), key) << e.what();
            EXPECT_NE(e.reason().find(words), std::string::npos) << e.what();
        }
    };
    refused(R"(, "scene": 2)", "objects[0].scene", "there is no scene 2: " + (dir / "two.gltf").string() + " has 2 scenes (0 to 1)");
    refused(R"(, "scene": -1)", "objects[0].scene", "0 or more");
    refused(R"(, "scene": 0.5)", "objects[0].scene", "expected an integer");
    try {
        parseScene(R"({"objects": [{"name": "b", "shape": "box", "scene": 0}]})", "room.json", dir.string());
        ADD_FAILURE() << "a box took a scene";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "objects[0].scene") << e.what();
    }

    const std::string path = (dir / "two.gltf").string();
    EXPECT_FLOAT_EQ(placedAt(loadModelScene(path), "model"), 4.0f);
    EXPECT_FLOAT_EQ(placedAt(loadModelScene(path, {.scene = 0}), "model"), -3.0f);
    try {
        loadModelScene(path, {.scene = 5});
        ADD_FAILURE() << "--scene 5 loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "--scene");
        EXPECT_NE(e.reason().find("there is no scene 5"), std::string::npos) << e.what();
    }
}

// An unlit colour is a display value, glTF's factor linear (docs/scene-format.md): the import
// converts an unlit model's factor, and a scene that switches a model's material to or from
// unlit without giving a colour converts it back, so that the colour keeps its meaning.
TEST(ModelScene, UnlitColoursAreDisplayValuesEitherWayTheSceneSwitchesThem) {
    const float linear = 0.2f;
    const float display = 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;  // IEC 61966-2-1
    const std::filesystem::path dir = test::freshTestDir("model_scene_unlit");
    const auto modelWith = [&](const std::string& name, bool unlit) {
        json doc = test::squareGltf();
        addNode(doc, {{"mesh", 0}});
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {linear, linear, linear, 1};
        if (!unlit) doc["materials"][0].erase("extensions");
        const std::string path = (dir / name).string();
        test::writeText(path, doc.dump());
        return path;
    };
    const std::string unlit_model = modelWith("unlit.gltf", true), lit_model = modelWith("lit.gltf", false);
    const auto colour = [](const std::string& model, const json& material) {
        json s = {{"objects", {{{"name", "m"}, {"shape", "mesh"}, {"model", model}}}}};
        if (!material.is_null()) s["objects"][0]["material"] = material;
        const Scene scene = parseScene(s.dump(), "test.json", ".");
        const Material& m = scene.objects.at(0).parts.at(0).material;
        return std::pair{m.color.r, m.unlit};
    };
    EXPECT_NEAR(colour(unlit_model, nullptr).first, display, 1e-5f);
    EXPECT_TRUE(colour(unlit_model, nullptr).second);
    EXPECT_NEAR(colour(lit_model, nullptr).first, linear, 1e-6f);
    EXPECT_NEAR(colour(lit_model, {{"unlit", true}}).first, display, 1e-5f);
    EXPECT_NEAR(colour(unlit_model, {{"unlit", false}}).first, linear, 1e-5f);
    // A colour given with the switch is taken as given.
    EXPECT_NEAR(colour(lit_model, {{"unlit", true}, {"color", {0.7, 0.7, 0.7}}}).first, 0.7f, 1e-6f);
}

}  // namespace
}  // namespace speculum
