// The renderer's contract with a caller: the one upload policy and probe images tied to the
// scene they belong to.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace speculum
