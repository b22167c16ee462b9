// Model files render where their bounds say, with their textures, and the default scene renders.
#include <set>

#include <nlohmann/json.hpp>

#include "render_fixture.hpp"

namespace speculum::test {
namespace {

using nlohmann::json;

constexpr int kW = 160, kH = 120;

json modelScene(const std::string& model, bool unlit) {
    json object = {{"name", "model"}, {"shape", "mesh"}, {"model", model}};
    if (unlit) object["material"] = {{"color", {1, 1, 1}}, {"unlit", true}};
    return {{"camera", {{"position", {0, 1, 6}}, {"target", {0, 0, 0}}}},
            {"environment", {{"color", {0, 0, 0}}}},
            {"lights", {{{"type", "directional"}, {"direction", {-0.3, -1, -0.5}}, {"intensity", 3}}}},
            {"objects", {object}},
            {"render", {{"msaa", 1}}}};
}

// The projected bounds of the model's box; every lit pixel must be inside, and the model must
// fill a fair share of it.
void expectInsideProjectedBounds(const Scene& scene, const Image& img) {
    const Object& o = scene.objects.at(0);
    const Aabb box = scene.objectBounds(o);
    glm::vec2 lo{1e9f}, hi{-1e9f};
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 p{c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z};
        const glm::vec2 s = project(scene.camera, kW, kH, glm::vec3(o.modelMatrix() * glm::vec4(p, 1)));
        lo = glm::min(lo, s);
        hi = glm::max(hi, s);
    }
    int covered = 0, outside = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (img.at(x, y) == glm::u8vec4(0, 0, 0, 255)) continue;
            ++covered;
            if (x + 0.5f < lo.x - 1 || x + 0.5f > hi.x + 1 || y + 0.5f < lo.y - 1 || y + 0.5f > hi.y + 1) ++outside;
        }
    EXPECT_EQ(outside, 0);
    EXPECT_GT(covered, 0.2f * (hi.x - lo.x) * (hi.y - lo.y));
}

TEST(Models, ObjTeapotWithComputedNormals) {
    const Scene scene = parse(modelScene("models/teapot.obj", true).dump(), {"objects.model.transform.scale=0.08"});
    ASSERT_FALSE(scene.meshes.empty());
    for (const Vertex& v : scene.meshes[0].vertices) ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
    expectInsideProjectedBounds(scene, render(scene, kW, kH));
}

TEST(Models, GltfWithSeparateFilesAndTextures) {
    const Scene scene = parse(modelScene("models/Suzanne/Suzanne.gltf", false).dump());
    ASSERT_EQ(scene.textures.size(), 2u);
    EXPECT_EQ(scene.textures[0].width, 1024);
    const Image img = render(scene, kW, kH);
    expectInsideProjectedBounds(scene, img);
}

TEST(Models, BinaryGltfTextureShowsOnTheBox) {
    const Scene scene = parse(modelScene("models/BoxTextured.glb", true).dump());
    ASSERT_EQ(scene.textures.size(), 1u);
    const Image img = render(scene, kW, kH);
    // The texture (a logo on a plain ground) gives the unlit white box many distinct colours.
    std::set<std::uint32_t> colours;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const glm::u8vec4 p = img.at(x, y);
            colours.insert(p.r << 16 | p.g << 8 | p.b);
        }
    EXPECT_GT(colours.size(), 20u);
    expectInsideProjectedBounds(scene, img);
}

TEST(Models, NegativeScaleNodesRenderBothDirectlyAndReflected) {
    json s = modelScene("models/NegativeScaleTest.glb", true);
    s["objects"][0]["transform"] = {{"scale", 0.25}, {"translate", {0, 0.4, 0}}};
    const Scene scene = parse(s.dump());
    const Image direct = render(scene, kW, kH);
    expectInsideProjectedBounds(scene, direct);
    // Under a floor mirror, the reflected copy is as complete as the direct one: count pixels.
    s["objects"].push_back({{"name", "floor"}, {"shape", "quad"}, {"size", {20, 20}},
                            {"transform", {{"rotate", {-90, 0, 0}}, {"translate", {0, -0.6, 0}}}},
                            {"material", {{"color", {0, 0, 0}}, {"unlit", true}}},
                            {"mirror", {{"reflectivity", 1.0}}}});
    s["camera"]["position"] = {0, 0.2, 6};
    const Scene mirrored = parse(s.dump());
    const Image both = render(mirrored, kW, kH);
    int top = 0, bottom = 0;
    const float horizon = project(mirrored.camera, kW, kH, {0, -0.6f, 0}).y;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            if (both.at(x, y) != glm::u8vec4(0, 0, 0, 255)) (y + 0.5f < horizon ? top : bottom)++;
    ASSERT_GT(top, 100);
    EXPECT_GT(bottom, top / 2) << "the reflection must not lose faces (culled by a wrong winding)";
}

TEST(DefaultScene, RendersWithBothMirrorsReflecting) {
    Scene scene = loadDefaultScene({"render.msaa=1"});
    const Image with = render(scene, kW, kH);
    scene.render.reflections = false;
    const Image without = render(scene, kW, kH);
    // Each mirror's centre looks different with reflections on.
    for (const char* name : {"floor_mirror", "wall_mirror"}) {
        const Object& m = *scene.find(name);
        const glm::vec2 at = project(scene.camera, kW, kH, glm::vec3(m.modelMatrix() * glm::vec4(0, 0, 0, 1)));
        EXPECT_GT(maxChannelDifference(pixelAt(with, at), glm::u8vec3(pixelAt(without, at))), 8) << name;
    }
}

}  // namespace
}  // namespace speculum::test
