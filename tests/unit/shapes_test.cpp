// Built-in shapes face outwards, only planar geometry fits a mirror plane, and a mirror built in
// code gets the plane its geometry has.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"
#include "speculum/shapes.hpp"

namespace speculum {
namespace {

// Every triangle's winding normal points away from the centre and agrees with its vertex normals.
void expectOutwardFacing(const Mesh& mesh) {
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[i]];
        const Vertex& b = mesh.vertices[mesh.indices[i + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::length(n) < 1e-9f) continue;  // the sphere's poles
        const glm::vec3 centroid = (a.position + b.position + c.position) / 3.0f;
        EXPECT_GT(glm::dot(n, centroid), 0.0f) << "triangle " << i / 3;
        EXPECT_GT(glm::dot(n, a.normal), 0.0f) << "triangle " << i / 3;
    }
}

TEST(Shapes, BoxFacesOutwardWithTheRequestedSize) {
    const Mesh box = makeBox({2, 4, 6});
    expectOutwardFacing(box);
    EXPECT_EQ(box.indices.size(), 36u);
    EXPECT_EQ(box.bounds.min, glm::vec3(-1, -2, -3));
    EXPECT_EQ(box.bounds.max, glm::vec3(1, 2, 3));
}

TEST(Shapes, SphereFacesOutwardWithItsRadius) {
    const Mesh sphere = makeSphere(1.5f, 16, 8);
    expectOutwardFacing(sphere);
    for (const Vertex& v : sphere.vertices) EXPECT_NEAR(glm::length(v.position), 1.5f, 1e-5f);
}

TEST(Shapes, QuadFrontFaceIsPlusZ) {
    const Mesh quad = makeQuad({3, 2});
    const glm::vec3 n = glm::cross(quad.vertices[quad.indices[1]].position - quad.vertices[quad.indices[0]].position,
                                   quad.vertices[quad.indices[2]].position - quad.vertices[quad.indices[0]].position);
    EXPECT_GT(n.z, 0.0f);
    EXPECT_EQ(quad.bounds.min, glm::vec3(-1.5f, -1, 0));
    EXPECT_EQ(quad.bounds.max, glm::vec3(1.5f, 1, 0));
}

Scene sceneWith(Mesh mesh, glm::mat4 local = glm::mat4(1.0f)) {
    Scene scene;
    scene.meshes.push_back(std::move(mesh));
    Object o;
    o.parts.push_back({0, local, {}});
    scene.objects.push_back(o);
    return scene;
}

TEST(FitPlane, QuadIsPlanarWithItsFrontNormal) {
    Scene s = sceneWith(makeQuad({2, 2}), glm::translate(glm::mat4(1.0f), {0, 0, 0.5f}));
    auto p = fitPlane(s, s.objects[0]);
    ASSERT_TRUE(p);
    EXPECT_NEAR(glm::distance(p->normal, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
    EXPECT_NEAR(p->signedDistance({0, 0, 0.5f}), 0.0f, 1e-6f);
}

TEST(FitPlane, MirroredPartFlipsTheFront) {
    // A part scaled by -1 in z keeps its triangles' front facing -z once the winding flips.
    Scene s = sceneWith(makeQuad({2, 2}), glm::scale(glm::mat4(1.0f), {1, 1, -1}));
    auto p = fitPlane(s, s.objects[0]);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->normal.z, -1.0f, 1e-6f);
}

TEST(FitPlane, CurvedAndSolidShapesAreNotPlanar) {
    Scene sphere = sceneWith(makeSphere(1.0f));
    EXPECT_FALSE(fitPlane(sphere, sphere.objects[0]));
    Scene box = sceneWith(makeBox({1, 1, 1}));
    EXPECT_FALSE(fitPlane(box, box.objects[0]));
    Scene flat = sceneWith(makeBox({1, 1, 0}));  // a box of zero depth has no consistent front
    EXPECT_FALSE(fitPlane(flat, flat.objects[0]));
}

// A floor mirror built in code, as examples/embed builds one: a quad turned to face +Y, raised.
TEST(SceneInCode, MirrorPlaneIsTheGeometrysPlane) {
    Scene scene;
    Transform floor;
    floor.rotate_deg = {-90, 0, 0};
    floor.translate = {0, 0.25f, 0};
    Object& object = addObject(scene, "floor", makeQuad({3, 2}), {}, floor);
    Mirror settings;
    settings.reflectivity = 0.6f;
    makeMirror(scene, object, settings);

    ASSERT_TRUE(object.mirror);
    EXPECT_EQ(object.mirror->reflectivity, 0.6f);  // the caller's settings are kept
    const Plane world = object.worldMirrorPlane();
    EXPECT_NEAR(glm::distance(world.normal, glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
    // Every vertex of the geometry, in world space, lies on the plane.
    const Mesh& mesh = scene.meshes[object.parts[0].mesh];
    for (const Vertex& v : mesh.vertices)
        EXPECT_NEAR(world.signedDistance(glm::vec3(object.modelMatrix() * glm::vec4(v.position, 1))), 0.0f, 1e-5f);
    EXPECT_NEAR(world.signedDistance({0, 0, 0}), -0.25f, 1e-5f);

    // The same mirror read from a scene file has the same plane.
    const Scene loaded = parseScene(R"({"objects": [{"name": "floor", "shape": "quad", "size": [3, 2],
        "transform": {"rotate": [-90, 0, 0], "translate": [0, 0.25, 0]}, "mirror": {}}]})",
                                    "test", ".");
    const Plane from_file = loaded.objects[0].mirror->local_plane;
    EXPECT_NEAR(glm::distance(object.mirror->local_plane.normal, from_file.normal), 0.0f, 1e-6f);
    EXPECT_NEAR(from_file.signedDistance(object.mirror->local_plane.point), 0.0f, 1e-6f);
}

TEST(SceneInCode, NonPlanarMirrorIsAnErrorNamingIt) {
    Scene scene;
    Object& object = addObject(scene, "crate", makeBox({1, 1, 1}));
    try {
        makeMirror(scene, object);
        FAIL() << "a box became a mirror";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'crate' is not planar"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(object.mirror);  // left unchanged
}

TEST(SceneInCode, AddObjectAppendsItsMeshAndMaterial) {
    Scene scene;
    scene.meshes.push_back(makeQuad({1, 1}));
    Material red;
    red.color = {1, 0, 0};
    const Object& ball = addObject(scene, "ball", makeSphere(0.5f), red);
    ASSERT_EQ(scene.meshes.size(), 2u);
    ASSERT_EQ(ball.parts.size(), 1u);
    EXPECT_EQ(ball.parts[0].mesh, 1);
    EXPECT_EQ(ball.parts[0].material.color, glm::vec3(1, 0, 0));
    EXPECT_EQ(scene.find("ball"), &ball);
}

}  // namespace
}  // namespace speculum
