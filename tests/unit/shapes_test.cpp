// Built-in shapes face outwards, and only planar geometry fits a mirror plane.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/shapes.hpp"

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

}  // namespace
}  // namespace speculum
