// Cluster culling (render.cull) leaves out only triangles that the GL would not draw: every view
// (the camera's, reflections two deep, probe faces six-pass and layered, the winding artifact,
// simplified meshes in reflections)
// renders exactly the same pixels with it on and off, while a large share of each sphere, the
// part that faces away from the eye, is never sent.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mirror_scenes.hpp"

namespace speculum::test {
namespace {

// Spheres over a floor mirror beside a wall mirror (reflections of reflections), one with a
// negative scale (its winding flips), one half out of the picture (frustum culling), and a
// chrome ball with a probe that sees them all on several faces. Lit, so each face's shading
// shows.
json clusterScene() {
    json s = baseScene({0.4f, 1.3f, 4.2f}, {0, 0.3f, 0});
    s["lights"].push_back({{"type", "directional"}, {"direction", {-0.3, -1, -0.5}}, {"intensity", 2.5}});
    s["environment"] = {{"color", {0.15, 0.2, 0.3}}};
    for (json mirror : {mirrorQuad("floor", {0, 0, 0}, {-90, 0, 0}, {5, 5}, 0.9f),
                        mirrorQuad("wall", {0, 1.2f, -1.6f}, {0, 0, 0}, {3, 2.4f}, 0.9f)}) {
        mirror["material"] = unlit({0.05f, 0.05f, 0.05f});  // the reflections, barely tinted
        s["objects"].push_back(mirror);
    }
    const auto lit = [](const std::string& name, glm::vec3 at, float radius, glm::vec3 color) {
        json o = sphere(name, at, radius, color);
        o["material"] = {{"color", vec(color)}, {"roughness", 0.4}};
        return o;
    };
    s["objects"].push_back(lit("ball", {0.2f, 0.6f, 0.2f}, 0.5f, {0.9f, 0.4f, 0.1f}));
    json flipped = lit("flipped", {1.3f, 0.45f, -0.4f}, 0.4f, {0.2f, 0.8f, 0.3f});
    flipped["transform"]["scale"] = {-1.0, 1.0, 1.0};
    s["objects"].push_back(flipped);
    s["objects"].push_back(lit("edge", {-2.6f, 0.5f, 0.3f}, 0.5f, {0.8f, 0.8f, 0.2f}));
    json chrome = lit("chrome", {-1.0f, 0.45f, 0.6f}, 0.4f, {1, 1, 1});
    chrome["material"] = {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0.0}};
    chrome["probe"] = {{"resolution", 64}, {"update", "every_frame"}};
    s["objects"].push_back(chrome);
    s["render"]["max_depth"] = 2;
    return s;
}

struct Variant {
    std::string name;
    std::vector<std::string> overrides;
};

class ClusterCulling : public ::testing::TestWithParam<Variant> {};

TEST_P(ClusterCulling, SkipsTrianglesThatFaceAwayWithoutChangingAPixel) {
    const json s = clusterScene();
    std::vector<std::string> on = GetParam().overrides, off = on;
    on.push_back("render.cull=true");
    off.push_back("render.cull=false");
    const auto [culled_stats, culled] = renderFrame(parse(s.dump(), on), kW, kH);
    const auto [all_stats, all] = renderFrame(parse(s.dump(), off), kW, kH);
    int differing = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) differing += culled.at(x, y) != all.at(x, y);
    EXPECT_EQ(differing, 0) << "pixels changed by culling";
    EXPECT_EQ(all_stats.culled_triangles, 0);
    // Half of each sphere faces away from each eye (where the winding is right, and for the
    // camera's own view always), less what the clusters' cones give up: well over a tenth of
    // the frame. (Whole objects outside a view are culled too, and not counted here.)
    EXPECT_GT(culled_stats.culled_triangles, all_stats.triangles / 10);
    EXPECT_LT(culled_stats.triangles + culled_stats.culled_triangles, all_stats.triangles + 1)
        << "a culled triangle drawn after all";
}

// One sphere in the camera's view: the triangles drawn and skipped add up to the sphere's, and
// the skipped ones are most of the half that faces away.
TEST(ClusterCullingShare, TheCameraSkipsMostOfTheHalfOfASphereThatFacesAway) {
    json s = baseScene({0, 0, 4}, {0, 0, 0});
    s["objects"].push_back(sphere("ball", {0, 0, 0}, 1.0f, {1, 0, 0}));
    const Scene scene = parse(s.dump());
    const long long triangles = static_cast<long long>(scene.meshes.at(0).indices.size() / 3);
    const FrameStats stats = renderFrame(scene, kW, kH).stats;
    EXPECT_EQ(stats.triangles + stats.culled_triangles, triangles);
    // From 4 radii away the eye sees a cap of 1 − 1/4 of the sphere's height: 3/8 of its area
    // faces it, 5/8 away (a UV sphere's triangles crowd at the poles, which are on the rim).
    EXPECT_GT(stats.culled_triangles, triangles * 3 / 10);
    EXPECT_LT(stats.culled_triangles, triangles * 5 / 8);
}

INSTANTIATE_TEST_SUITE_P(
    Views, ClusterCulling,
    ::testing::Values(Variant{"Default", {}}, Variant{"LayeredProbe", {"render.probe_mode=layered"}},
                      Variant{"NoFlipWinding", {"render.flip_winding=false"}},
                      Variant{"ObliqueClip", {"render.clip_mode=oblique"}},
                      Variant{"NoStencil", {"render.stencil=false"}},
                      Variant{"ReflectionLod", {"render.reflection_lod=0.5"}}),
    [](const ::testing::TestParamInfo<Variant>& info) { return info.param.name; });

}  // namespace
}  // namespace speculum::test
