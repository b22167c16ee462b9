// Shadow maps against geometry: where a shadow falls follows from the light's ray through the
// occluder, directly and in a floor mirror; a lit plane at grazing light keeps its lit value.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../unit/test_dir.hpp"
#include "gltf_quad.hpp"
#include "render_fixture.hpp"

namespace speculum::test {
namespace {

using nlohmann::json;
constexpr int kW = 320, kH = 240;

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

// A black sky, no ambient: a shadowed lit surface is black, a lit one is not.
json baseScene(glm::vec3 eye, glm::vec3 target, glm::vec3 up = {0, 1, 0}) {
    return {{"camera", {{"position", vec(eye)}, {"target", vec(target)}, {"up", vec(up)}, {"fov_y", 50}, {"near", 0.1},
                        {"far", 100}}},
            {"environment", {{"color", {0, 0, 0}}}},
            {"lights", json::array()},
            {"objects", json::array()},
            {"render", {{"msaa", 1}, {"shadows", true}}}};
}

json grey(float roughness = 1.0f) { return {{"color", {0.7, 0.7, 0.7}}, {"roughness", roughness}}; }

json floorQuad(float size) {
    return {{"name", "floor"}, {"shape", "quad"}, {"size", {size, size}},
            {"transform", {{"rotate", {-90, 0, 0}}}}, {"material", grey()}};
}

json litSphere(glm::vec3 at, float radius) {
    return {{"name", "ball"}, {"shape", "sphere"}, {"radius", radius}, {"transform", {{"translate", vec(at)}}},
            {"material", grey()}};
}

float luma(glm::u8vec4 c) { return 0.299f * c.r + 0.587f * c.g + 0.114f * c.b; }

// The centroid of the pixels in [x0, x1) × [y0, y1) darker than half of `lit`.
Blob darkPixels(const Image& image, int x0, int x1, int y0, int y1, float lit) {
    Blob b;
    for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y)
        for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x)
            if (luma(image.at(x, y)) < 0.5f * lit) {
                b.centroid += glm::vec2(x + 0.5f, y + 0.5f);
                b.count += 1;
            }
    if (b.count) b.centroid /= float(b.count);
    return b;
}

// Sphere (radius 0.3) over an 8×8 floor under a directional light, seen from straight above
// (x right, −z up in the image).
json sphereInSunlight(glm::vec3 centre, glm::vec3 direction) {
    json scene = baseScene({0.6f, 6.0f, 0.0f}, {0.6f, 0.0f, 0.0f}, {0, 0, -1});
    scene["lights"].push_back({{"type", "directional"}, {"direction", vec(direction)}, {"intensity", 3}});
    scene["objects"].push_back(floorQuad(8));
    scene["objects"].push_back(litSphere(centre, 0.3f));
    return scene;
}

// The floor's pixels darker than half of `lit` in sphereInSunlight's view, between x = 0.45
// (left of it is the sphere itself, dark on its unlit side) and x = 2.5 (right of it the view
// passes the floor's edge, x = 4).
Blob shadowRightOfTheSphere(const Image& image, const Camera& camera, float lit) {
    const int x0 = int(project(camera, kW, kH, {0.45f, 0.0f, 0.0f}).x);
    const int x1 = int(project(camera, kW, kH, {2.5f, 0.0f, 0.0f}).x);
    return darkPixels(image, x0, x1, 0, kH, lit);
}

// Where a directional light's ray through `centre` meets the floor y = 0, in the image.
glm::vec2 shadowCentre(const Camera& camera, glm::vec3 centre, glm::vec3 direction) {
    return project(camera, kW, kH, centre - direction * (centre.y / direction.y));
}

// The floor is parallel to the image, so the shadow's centroid is the projection of the centre
// of its ellipse, the point where the light's ray through the sphere's centre meets the floor.
TEST(Shadows, SphereShadowCentreIsWhereTheLightRayThroughItsCentreMeetsTheFloor) {
    const glm::vec3 centre{0.0f, 1.0f, 0.0f};
    const glm::vec3 direction = glm::normalize(glm::vec3(1.0f, -1.0f, 0.3f));
    const json scene = sphereInSunlight(centre, direction);
    const Scene s = parse(scene.dump());
    const Image image = render(s, kW, kH);

    const glm::vec2 expected = shadowCentre(s.camera, centre, direction);
    const float lit = luma(pixelAt(image, project(s.camera, kW, kH, {2.5f, 0.0f, 1.5f})));
    ASSERT_GT(lit, 40.0f);
    const Blob shadow = shadowRightOfTheSphere(image, s.camera, lit);
    ASSERT_GT(shadow.count, 200);
    EXPECT_NEAR(shadow.centroid.x, expected.x, 2.0f);
    EXPECT_NEAR(shadow.centroid.y, expected.y, 2.0f);

    // Without shadows the same pixels are lit.
    const Image unshadowed = render(parse(scene.dump(), {"render.shadows=false"}), kW, kH);
    EXPECT_EQ(shadowRightOfTheSphere(unshadowed, s.camera, lit).count, 0);

    // The reference tracer's shadow rays put the same shadow in the same place, and the two
    // shadows cover the same pixels but for the filtered edge (a pixel's width of the ellipse).
    TraceOptions options;
    options.samples_per_pixel = 4;
    const Image traced = displayImage(traceImage(s, kW, kH, options).radiance);
    const Blob traced_shadow = shadowRightOfTheSphere(traced, s.camera, lit);
    EXPECT_NEAR(traced_shadow.centroid.x, expected.x, 1.0f);
    EXPECT_NEAR(traced_shadow.centroid.y, expected.y, 1.0f);
    EXPECT_NEAR(float(traced_shadow.count), float(shadow.count), 0.1f * float(shadow.count));
}

// The maps are drawn again only when what they hold would change. Frames of one renderer: a
// second frame of the same scene draws no caster (as many draws as the frame without shadows)
// and the same image; a moved sphere, a turned light and a new upload of the same meshes each
// draw the maps again, and the shadow lies where the light's ray through the sphere's centre
// meets the floor (as in the test above) for the scene as it is now.
TEST(Shadows, MapsAreDrawnAgainOnlyWhenAnObjectALightOrTheMeshesChange) {
    const json doc = sphereInSunlight({0.0f, 1.0f, 0.0f}, glm::normalize(glm::vec3(1.0f, -1.0f, 0.3f)));
    Scene scene = parse(doc.dump());
    Renderer& r = sharedRenderer();

    const Scene unshadowed = parse(doc.dump(), {"render.shadows=false"});
    r.upload(unshadowed);
    const int view_draws = r.render(unshadowed, kW, kH).draw_calls;
    const float lit_floor = luma(pixelAt(r.readImage(), project(scene.camera, kW, kH, {2.5f, 0.0f, 1.5f})));
    ASSERT_GT(lit_floor, 40.0f);
    // The shadow's centroid against the geometry's, for the sphere and light as they are.
    auto expectShadowWhereTheGeometryPutsIt = [&](const Image& image, const char* when) {
        const glm::vec2 expected =
            shadowCentre(scene.camera, scene.objects[1].transform.translate, scene.lights[0].direction);
        const Blob shadow = shadowRightOfTheSphere(image, scene.camera, lit_floor);
        ASSERT_GT(shadow.count, 200) << when;
        EXPECT_NEAR(shadow.centroid.x, expected.x, 2.0f) << when;
        EXPECT_NEAR(shadow.centroid.y, expected.y, 2.0f) << when;
    };

    r.upload(scene);
    const FrameStats first = r.render(scene, kW, kH);
    const Image first_image = r.readImage();
    EXPECT_GT(first.draw_calls, view_draws);
    expectShadowWhereTheGeometryPutsIt(first_image, "first frame");
    const FrameStats again = r.render(scene, kW, kH);
    EXPECT_EQ(again.draw_calls, view_draws) << "the unchanged scene's maps were drawn again";
    EXPECT_EQ(r.readImage().rgba, first_image.rgba);

    scene.objects[1].transform.translate = {0.0f, 1.0f, -0.6f};
    EXPECT_GT(r.render(scene, kW, kH).draw_calls, view_draws);
    expectShadowWhereTheGeometryPutsIt(r.readImage(), "the sphere moved");
    EXPECT_EQ(r.render(scene, kW, kH).draw_calls, view_draws);

    scene.lights[0].direction = glm::normalize(glm::vec3(1.3f, -1.0f, -0.2f));
    EXPECT_GT(r.render(scene, kW, kH).draw_calls, view_draws);
    expectShadowWhereTheGeometryPutsIt(r.readImage(), "the light turned");

    r.upload(scene);  // the same meshes again: new buffers, so the maps are drawn again
    EXPECT_GT(r.render(scene, kW, kH).draw_calls, view_draws);
    expectShadowWhereTheGeometryPutsIt(r.readImage(), "after a new upload");
}

// A frame that throws while it draws the maps (here an alpha-tested caster pointing past the
// scene's textures, the last caster drawn) leaves them part drawn: the next frame of the scene
// as it was draws them again and comes out as before, the sphere's shadow included.
TEST(Shadows, AFrameThatFailsWhileDrawingTheMapsLeavesThemToBeDrawnAgain) {
    json doc = sphereInSunlight({0.0f, 1.0f, 0.0f}, glm::normalize(glm::vec3(1.0f, -1.0f, 0.3f)));
    doc["objects"][1]["material"]["alpha_mode"] = "mask";  // opaque where drawn: alpha 1, no texture
    Scene scene = parse(doc.dump());
    Renderer& r = sharedRenderer();
    r.upload(scene);
    const Image before = r.renderImage(scene, kW, kH);
    const float lit = luma(pixelAt(before, project(scene.camera, kW, kH, {2.5f, 0.0f, 1.5f})));
    ASSERT_GT(shadowRightOfTheSphere(before, scene.camera, lit).count, 200);

    scene.objects[1].parts[0].material.base_color_texture = 99;
    EXPECT_ANY_THROW(r.render(scene, kW, kH));
    scene.objects[1].parts[0].material.base_color_texture = -1;
    EXPECT_EQ(r.renderImage(scene, kW, kH).rgba, before.rgba);
}

// A sphere's shadow on a wall, and that shadow in a floor mirror: the reflection puts it at the
// mirror image of the wall point, because shadows are looked up in world space in every view.
// The camera looks along −z at a wall z = −2, parallel to the image, so centroids project.
TEST(Shadows, ShadowOnAWallAppearsWhereTheFloorMirrorReflectsIt) {
    const glm::vec3 centre{0.0f, 1.2f, -1.0f};
    const glm::vec3 direction = glm::normalize(glm::vec3(1.0f, -0.3f, -1.0f));
    json scene = baseScene({0.0f, 0.8f, 3.0f}, {0.0f, 0.8f, -2.0f});
    scene["camera"]["fov_y"] = 60;
    scene["lights"].push_back({{"type", "directional"}, {"direction", vec(direction)}, {"intensity", 3}});
    scene["objects"].push_back({{"name", "wall"}, {"shape", "quad"}, {"size", {8, 6}},
                                {"transform", {{"translate", {0, 1, -2}}}}, {"material", grey()}});
    scene["objects"].push_back({{"name", "floor_mirror"}, {"shape", "quad"}, {"size", {8, 8}},
                                {"transform", {{"translate", {0, 0, 1}}, {"rotate", {-90, 0, 0}}}},
                                {"material", {{"color", {0, 0, 0}}, {"roughness", 1}}},
                                {"mirror", {{"reflectivity", 1.0}, {"fresnel", false}}}});
    scene["objects"].push_back(litSphere(centre, 0.3f));
    const Scene s = parse(scene.dump());
    const Image image = render(s, kW, kH);

    const glm::vec3 on_wall = centre + direction * ((-2.0f - centre.z) / direction.z);
    const glm::vec3 in_mirror{on_wall.x, -on_wall.y, on_wall.z};
    const int x0 = int(project(s.camera, kW, kH, {0.5f, 0.0f, -2.0f}).x);  // right of the sphere
    const int horizon = int(std::lround(project(s.camera, kW, kH, {0.0f, 0.0f, -2.0f}).y));
    const float lit = luma(pixelAt(image, project(s.camera, kW, kH, {-1.5f, 2.0f, -2.0f})));
    const float lit_reflected = luma(pixelAt(image, project(s.camera, kW, kH, {-1.5f, -0.4f, -2.0f})));
    ASSERT_GT(lit, 40.0f);
    ASSERT_GT(lit_reflected, 40.0f);

    const Blob direct = darkPixels(image, x0, kW, 0, horizon - 1, lit);
    const Blob reflected = darkPixels(image, x0, kW, horizon + 1, kH, lit_reflected);
    ASSERT_GT(direct.count, 100);
    ASSERT_GT(reflected.count, 100);
    const glm::vec2 expected_direct = project(s.camera, kW, kH, on_wall);
    const glm::vec2 expected_reflected = project(s.camera, kW, kH, in_mirror);
    EXPECT_NEAR(direct.centroid.x, expected_direct.x, 2.0f);
    EXPECT_NEAR(direct.centroid.y, expected_direct.y, 2.0f);
    EXPECT_NEAR(reflected.centroid.x, expected_reflected.x, 2.0f);
    EXPECT_NEAR(reflected.centroid.y, expected_reflected.y, 2.0f);
}

// A plane lit at grazing light with nothing over it: no pixel darker than its unshadowed value
// by more than 2 % (shadow acne is the plane shadowing itself through depth quantisation).
void expectNoAcne(const json& light) {
    json scene = baseScene({0.0f, 3.0f, 6.0f}, {0.0f, 0.0f, 0.0f});
    scene["lights"].push_back(light);
    scene["objects"].push_back(floorQuad(10));
    const Image shadowed = render(scene.dump(), kW, kH);
    const Image unshadowed = render(scene.dump(), kW, kH, {"render.shadows=false"});
    int checked = 0, acne = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const float off = luma(unshadowed.at(x, y));
            if (off < 10.0f) continue;  // outside the floor or the light
            checked += 1;
            if (luma(shadowed.at(x, y)) < 0.98f * off - 0.5f) acne += 1;
        }
    EXPECT_GT(checked, kW * kH / 4);
    EXPECT_EQ(acne, 0) << "of " << checked << " lit floor pixels";
}

TEST(Shadows, NoAcneUnderGrazingDirectionalLight) {
    // 84° from the normal.
    expectNoAcne({{"type", "directional"}, {"direction", vec(glm::normalize(glm::vec3(1.0f, -0.105f, 0.2f)))},
                  {"intensity", 20}});
}

TEST(Shadows, NoAcneUnderAGrazingPointLight) {
    // 0.25 above the floor: at 3 away the light arrives 85° from the normal (a cube shadow map).
    expectNoAcne({{"type", "point"}, {"position", {-2.0, 0.25, 0.0}}, {"intensity", 8}});
}

// A point light, a sphere and the floor: the floor point on the line from the light through the
// sphere's centre is in the shadow (cube map), a point beside the shadow is lit.
TEST(Shadows, PointLightShadowsTheFloorBehindTheSphere) {
    const glm::vec3 light{-1.0f, 2.0f, 0.0f}, centre{0.0f, 1.0f, 0.0f};
    json scene = baseScene({0.5f, 6.0f, 0.0f}, {0.5f, 0.0f, 0.0f}, {0, 0, -1});
    scene["lights"].push_back({{"type", "point"}, {"position", vec(light)}, {"intensity", 12}});
    scene["objects"].push_back(floorQuad(8));
    scene["objects"].push_back(litSphere(centre, 0.3f));
    const Scene s = parse(scene.dump());
    const Image image = render(s, kW, kH);
    const glm::vec3 d = centre - light;
    const glm::vec3 behind = light + d * (light.y / -d.y);  // (1, 0, 0)
    const glm::vec3 beside = behind + glm::vec3(0.0f, 0.0f, 1.0f);
    EXPECT_LT(luma(pixelAt(image, project(s.camera, kW, kH, behind))), 3.0f);
    EXPECT_GT(luma(pixelAt(image, project(s.camera, kW, kH, beside))), 40.0f);
    // And the tracer's shadow rays agree.
    TraceOptions options;
    options.samples_per_pixel = 1;
    const Image traced = displayImage(traceImage(s, kW, kH, options).radiance);
    EXPECT_LT(luma(pixelAt(traced, project(s.camera, kW, kH, behind))), 3.0f);
    EXPECT_GT(luma(pixelAt(traced, project(s.camera, kW, kH, beside))), 40.0f);
}

// The cube map of a point light, and an alpha test, between frames of one renderer: the light
// moved puts the shadow where its new ray through the sphere's centre meets the floor, and a
// cutoff raised past the sphere's alpha leaves the sphere, and so its shadow, out.
TEST(Shadows, MapsAreDrawnAgainWhenAPointLightMovesOrACastersCutoffChanges) {
    const glm::vec3 centre{0.0f, 1.0f, 0.0f};
    json doc = baseScene({0.5f, 6.0f, 0.0f}, {0.5f, 0.0f, 0.0f}, {0, 0, -1});
    doc["lights"].push_back({{"type", "point"}, {"position", {-1, 2, 0}}, {"intensity", 12}});
    doc["objects"].push_back(floorQuad(8));
    json ball = litSphere(centre, 0.3f);
    ball["material"]["alpha"] = 0.6;
    ball["material"]["alpha_mode"] = "mask";
    ball["material"]["alpha_cutoff"] = 0.5;
    doc["objects"].push_back(ball);
    Scene scene = parse(doc.dump());
    Renderer& r = sharedRenderer();
    r.upload(scene);
    auto behindTheSphere = [&] {  // where the light's ray through the centre meets the floor
        const glm::vec3 light = scene.lights[0].position, d = centre - light;
        return project(scene.camera, kW, kH, light + d * (light.y / -d.y));
    };
    const glm::vec2 first_shadow = behindTheSphere();  // (1, 0, 0)
    Image image = r.renderImage(scene, kW, kH);
    EXPECT_LT(luma(pixelAt(image, first_shadow)), 3.0f);

    scene.lights[0].position = {-1.0f, 2.0f, -1.0f};  // the ray now meets the floor at (1, 0, 1)
    image = r.renderImage(scene, kW, kH);
    EXPECT_LT(luma(pixelAt(image, behindTheSphere())), 3.0f) << "the light moved";
    EXPECT_GT(luma(pixelAt(image, first_shadow)), 40.0f) << "the light moved";

    scene.objects[1].parts[0].material.alpha_cutoff = 0.7f;  // above its alpha: not drawn
    image = r.renderImage(scene, kW, kH);
    EXPECT_GT(luma(pixelAt(image, behindTheSphere())), 40.0f) << "the cutoff rose";
}

// The same with a spot light, whose map is one perspective view over its cone.
TEST(Shadows, SpotLightShadowsTheFloorBehindTheSphere) {
    const glm::vec3 light{-1.0f, 2.0f, 0.0f}, centre{0.0f, 1.0f, 0.0f};
    json scene = baseScene({0.5f, 6.0f, 0.0f}, {0.5f, 0.0f, 0.0f}, {0, 0, -1});
    scene["lights"].push_back({{"type", "spot"}, {"position", vec(light)}, {"direction", vec(centre - light)},
                               {"outer_cone_deg", 40}, {"inner_cone_deg", 30}, {"intensity", 12}});
    scene["objects"].push_back(floorQuad(8));
    scene["objects"].push_back(litSphere(centre, 0.3f));
    const Scene s = parse(scene.dump());
    const Image image = render(s, kW, kH);
    const glm::vec3 d = centre - light;
    const glm::vec3 behind = light + d * (light.y / -d.y);   // (1, 0, 0), on the spot's axis
    const glm::vec3 beside = behind + glm::vec3(0.0f, 0.0f, 0.8f);  // 16° off the axis: inside the cone
    EXPECT_LT(luma(pixelAt(image, project(s.camera, kW, kH, behind))), 3.0f);
    EXPECT_GT(luma(pixelAt(image, project(s.camera, kW, kH, beside))), 40.0f);
}

// A MASK quad whose base colour texture is a 4 × 4 checker of alpha 0 and 1, held flat one unit
// over a floor, under a directional light: the shadow on the floor has a hole wherever the
// light's ray from the floor point meets the quad at a texel of alpha 0 (glTF 2.0 §3.9.4: the
// surface is not there), in the shadow maps and the tracer's shadow rays alike. A BLEND quad
// casts the same shadow (an alpha test at ½). Seen from above, beside the quad.
TEST(Shadows, MaskedQuadShadowHasHolesWhereItsAlphaIsBelowTheCutoff) {
    const std::filesystem::path dir = freshTestDir("speculum_mask_shadow_");
    writePng(gltf_quad::makeImage(4, [](int x, int y) { return glm::u8vec4(255, 255, 255, (x + y) % 2 ? 255 : 0); }),
             (dir / "checker.png").string());
    const glm::vec3 direction = glm::normalize(glm::vec3(2.0f, -1.0f, 0.0f));
    for (const char* mode : {"MASK", "BLEND"}) {
        const json material = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0}}},
                               {"alphaMode", mode}, {"alphaCutoff", 0.5}};
        gltf_quad::writeText(dir / "mask.gltf", gltf_quad::quadGltf(material, {"checker.png"}));
        json scene = baseScene({2.0f, 5.0f, 0.0f}, {2.0f, 0.0f, 0.0f}, {0, 0, -1});
        scene["lights"].push_back({{"type", "directional"}, {"direction", vec(direction)}, {"intensity", 3}});
        scene["objects"].push_back(floorQuad(8));
        // The quad's (x, y) at world (x, 1, −y), facing +y: uv ((x + 1) / 2, (1 + z) / 2) at (x, 1, z).
        scene["objects"].push_back({{"name", "mask"}, {"shape", "mesh"}, {"model", (dir / "mask.gltf").string()},
                                    {"transform", {{"translate", {0, 1, 0}}, {"rotate", {-90, 0, 0}}}}});
        const Scene s = parse(scene.dump());
        TraceOptions options;
        options.samples_per_pixel = 4;
        for (const bool tracer : {false, true}) {
            const Image image = tracer ? displayImage(traceImage(s, kW, kH, options).radiance) : render(s, kW, kH);
            const float lit = luma(pixelAt(image, project(s.camera, kW, kH, {2.0f, 0.0f, 1.8f})));
            ASSERT_GT(lit, 40.0f);
            int holes = 0, shadowed = 0, wrong = 0;
            std::string first;
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x) {
                    const Ray ray = pixelRay(s.camera, kW, kH, x, y);
                    const glm::vec3 floor = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
                    // Where the light's ray back from the floor point crosses the quad's plane y = 1.
                    const glm::vec3 q = floor - direction * ((1.0f - floor.y) / -direction.y);
                    const glm::vec2 uv{(q.x + 1.0f) / 2.0f, (1.0f + q.z) / 2.0f};
                    const glm::vec2 texel = uv * 4.0f;
                    // Inside the quad's shadow and clear of the texel edges (a PCF kernel and a sample's spread).
                    const float margin = 0.12f;  // texels: 0.03 units on the floor
                    if (floor.x < 1.2f || uv.x < 0.0f || uv.x > 1.0f || uv.y < 0.0f || uv.y > 1.0f) continue;
                    if (std::abs(texel.x - std::round(texel.x)) < margin || std::abs(texel.y - std::round(texel.y)) < margin)
                        continue;
                    const bool opaque = (int(texel.x) + int(texel.y)) % 2 == 1;
                    const float l = luma(image.at(x, y));
                    const bool ok = opaque ? l < 0.3f * lit : l > 0.7f * lit;
                    (opaque ? shadowed : holes) += 1;
                    if (!ok && wrong++ == 0)
                        first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): luma " + std::to_string(l) +
                                " of lit " + std::to_string(lit) + (opaque ? ", expected shadow" : ", expected a hole");
                }
            const std::string who = std::string(mode) + (tracer ? " (tracer)" : " (rasterizer)");
            EXPECT_GT(holes, 1000) << who;
            EXPECT_GT(shadowed, 1000) << who;
            EXPECT_EQ(wrong, 0) << who << ": " << first;
        }
    }
}

}  // namespace
}  // namespace speculum::test
