// Planar mirrors, checked against the geometry: where reflected objects land, which pixels the
// stencil lets the reflection touch, what the clip plane removes, and how deep mirrors nest.
#include "mirror_scenes.hpp"

namespace speculum::test {
namespace {

TEST(PlanarMirror, SphereAppearsAtItsCentreAndAtItsMirroredCentre) {
    const Scene scene = parse(tiltedMirrorScene().dump());
    const Image image = render(scene, kW, kH);
    const MirrorGeometry m = mirrorGeometry(scene, "mirror");
    const glm::vec3 centre{0.6f, 0.3f, 0.8f};
    const glm::vec2 direct = project(scene.camera, kW, kH, centre);
    const glm::vec2 mirrored = project(scene.camera, kW, kH, mirrorPoint(centre, m.point, m.normal));
    ASSERT_GT(glm::distance(direct, mirrored), 20.0f) << "the test needs the two images apart";

    const Blob real = findColor(image, kRed, 40);
    const Blob image_in_mirror = findColor(image, kRedInMirror, 40);
    ASSERT_GT(real.count, 20);
    ASSERT_GT(image_in_mirror.count, 20);
    EXPECT_LT(glm::distance(real.centroid, direct), 2.0f) << "direct image at " << real.centroid.x << "," << real.centroid.y;
    EXPECT_LT(glm::distance(image_in_mirror.centroid, mirrored), 2.0f)
        << "reflection at " << image_in_mirror.centroid.x << "," << image_in_mirror.centroid.y << ", expected "
        << mirrored.x << "," << mirrored.y;
    // The reflection is inside the mirror's outline.
    EXPECT_GT(insideDistance(projectAll(scene, m.corners), image_in_mirror.centroid), 5.0f);
}

TEST(PlanarMirror, ObliqueClippingPutsTheReflectionInTheSamePlace) {
    const Scene scene = parse(tiltedMirrorScene().dump(), {"render.clip_mode=\"oblique\""});
    const Image image = render(scene, kW, kH);
    const MirrorGeometry m = mirrorGeometry(scene, "mirror");
    const glm::vec2 mirrored = project(scene.camera, kW, kH, mirrorPoint({0.6f, 0.3f, 0.8f}, m.point, m.normal));
    const Blob b = findColor(image, kRedInMirror, 40);
    ASSERT_GT(b.count, 20);
    EXPECT_LT(glm::distance(b.centroid, mirrored), 2.0f);
}


TEST(PlanarMirror, StencilKeepsTheReflectionInsideTheMirror) {
    const json s = stencilScene();
    const Scene scene = parse(s.dump());
    const std::vector<glm::vec2> outline = projectAll(scene, mirrorGeometry(scene, "mirror").corners);
    const Image with = render(scene, kW, kH);
    const Image without_reflection = render(s.dump(), kW, kH, {"objects.mirror.mirror.reflectivity=0"});
    int outside_differences = 0, inside_differences = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const float d = insideDistance(outline, {x + 0.5f, y + 0.5f});
            const bool differs = with.at(x, y) != without_reflection.at(x, y);
            if (d < -1.5f && differs) ++outside_differences;
            if (d > 1.5f && differs) ++inside_differences;
        }
    EXPECT_EQ(outside_differences, 0);
    EXPECT_GT(inside_differences, 100) << "the mirror should show a reflection";
}

TEST(PlanarMirror, AReflectionThatSeesNothingShowsTheBackgroundOverAnEarlierMirror) {
    // A floor mirror wholly behind a wall mirror, marked and drawn first (the wall has written no
    // depth yet), then covered by the wall. The wall (black, reflectivity 1) sees only the sky of a
    // colour environment: every pixel of it must be that colour, not the floor's surface that was
    // drawn there before (the depth reset starts each reflection from the background).
    json s = baseScene({0, 0.3f, 3}, {0, 0, -2});
    s["environment"]["color"] = {0.2, 0.4, 0.8};
    json floor = mirrorQuad("floor", {0, -1, -3.5f}, {-90, 0, 0}, {4, 3}, 0.5f);
    floor["material"] = unlit({1, 0, 0});
    json wall = mirrorQuad("wall", {0, 0, -2}, {0, 0, 0}, {3, 2}, 1.0f);
    wall["material"] = unlit({0, 0, 0});
    s["objects"].push_back(floor);
    s["objects"].push_back(wall);
    for (const char* msaa : {"render.msaa=1", "render.msaa=4"}) {
        const Scene scene = parse(s.dump(), {msaa});
        const Image image = render(scene, kW, kH);
        const std::vector<glm::vec2> outline = projectAll(scene, mirrorGeometry(scene, "wall").corners);
        int inside = 0, wrong = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                if (insideDistance(outline, {x + 0.5f, y + 0.5f}) < 2.0f) continue;
                ++inside;
                if (maxChannelDifference(image.at(x, y), {51, 102, 204}) > 1) ++wrong;  // 0.2, 0.4, 0.8 × 255
            }
        EXPECT_GT(inside, 1000) << msaa;
        EXPECT_EQ(wrong, 0) << msaa << ": of " << inside << " pixels inside the wall";
    }
}

TEST(PlanarMirror, ReflectionLodSimplifiesOnlyWhatTheMirrorShows) {
    // render.reflection_lod 0.25: the reflected view draws each sphere with at most a quarter of
    // its triangles, the camera's own view all of them. Outside the mirror nothing changes; inside,
    // the reflected balls' outlines move by a facet's sagitta at most.
    // Culling off: it skips the clusters of a mesh that face away, and so would count fewer
    // triangles than each mesh has.
    const json s = stencilScene();
    const Scene full = parse(s.dump(), {"render.msaa=1", "render.cull=false"});
    const Scene lod = parse(s.dump(), {"render.msaa=1", "render.cull=false", "render.reflection_lod=0.25"});
    const auto [full_stats, with_full] = renderFrame(full, kW, kH);
    const auto [lod_stats, with_lod] = renderFrame(lod, kW, kH);
    const Scene camera_only = parse(s.dump(), {"render.msaa=1", "render.cull=false", "render.reflections=false"});
    const long long camera_triangles = renderFrame(camera_only, kW, kH).stats.triangles;
    // What the reflected view drew (the frame's triangles less the camera view's): a quarter,
    // but for the mirror's own quad in its stencil passes (never simplified: 2 triangles each).
    const long long reflected_full = full_stats.triangles - camera_triangles;
    const long long reflected_lod = lod_stats.triangles - camera_triangles;
    ASSERT_GT(reflected_full, 1000) << "the test needs a ball in the mirror";
    EXPECT_GT(reflected_lod, reflected_full / 10);
    EXPECT_LE(reflected_lod, reflected_full / 4 + 8);
    const std::vector<glm::vec2> outline = projectAll(full, mirrorGeometry(full, "mirror").corners);
    int outside_differences = 0, inside = 0, inside_differences = 0;
    std::vector<bool> inside_mask(std::size_t(kW * kH), false);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const float d = insideDistance(outline, {x + 0.5f, y + 0.5f});
            const bool differs = with_full.at(x, y) != with_lod.at(x, y);
            if (d < -1.5f && differs) ++outside_differences;
            if (d > 1.5f) {
                ++inside;
                inside_differences += differs;
                inside_mask[std::size_t(y * kW + x)] = true;
            }
        }
    EXPECT_EQ(outside_differences, 0);
    EXPECT_GT(inside_differences, 0) << "the reflection drew the full meshes";
    EXPECT_LT(inside_differences, inside / 20) << "more than the balls' outlines changed";
    EXPECT_LT(meanDifference(with_full, with_lod, inside_mask), 1.0);
}

TEST(PlanarMirror, WithoutStencilTheReflectionSpillsOutOfTheMirror) {
    const json s = stencilScene();
    const Scene scene = parse(s.dump());
    const std::vector<glm::vec2> outline = projectAll(scene, mirrorGeometry(scene, "mirror").corners);
    const Image spilled = render(s.dump(), kW, kH, {"render.stencil=false"});
    const Image plain = render(s.dump(), kW, kH, {"render.reflections=false"});
    int outside_differences = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            if (insideDistance(outline, {x + 0.5f, y + 0.5f}) < -1.5f && spilled.at(x, y) != plain.at(x, y))
                ++outside_differences;
    EXPECT_GT(outside_differences, 100);
}


void expectBehindMirrorClipped(const std::string& clip_mode) {
    const json s = behindMirrorScene();
    const Scene scene = parse(s.dump());
    // Where the box's mirror image would be seen: its centre reflected in z = 0.
    const glm::vec2 at = project(scene.camera, kW, kH, {0.3f, 0.2f, 1.5f});
    const std::string mode = "render.clip_mode=\"" + clip_mode + "\"";
    const Image clipped = render(s.dump(), kW, kH, {mode});
    const Image unclipped = render(s.dump(), kW, kH, {mode, "render.clip_plane=false"});
    EXPECT_LE(maxChannelDifference(pixelAt(clipped, at), kMirrorOverBlack), 3) << clip_mode;
    EXPECT_LE(maxChannelDifference(pixelAt(unclipped, at), kGreenInMirror), 3) << clip_mode;
    // Either way the box itself stays hidden behind the mirror: no pure green anywhere.
    EXPECT_EQ(findColor(clipped, {0, 255, 0}, 10).count, 0);
}

TEST(PlanarMirror, ClipPlaneRemovesWhatIsBehindTheMirror) { expectBehindMirrorClipped("clip_distance"); }
TEST(PlanarMirror, ObliqueNearPlaneRemovesWhatIsBehindTheMirror) { expectBehindMirrorClipped("oblique"); }

// A box through the mirror, most of it behind: the reflected view must cut it at the plane, by
// gl_ClipDistance (compiled for the view's plane count) or by the oblique near plane, two
// independent mechanisms that must agree; without the clip plane its hidden part shows.
TEST(PlanarMirror, BothClipModesCutAnObjectThroughTheMirrorAtItsPlane) {
    json s = behindMirrorScene();
    s["objects"][1]["transform"]["translate"] = {0.3, 0.2, -0.2};  // z from −0.5 to 0.1
    s["camera"]["position"] = {-1.5, 1.0, 3.5};  // from aside: the cut box and its image apart
    const auto differing = [](const Image& a, const Image& b) {
        int n = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) n += maxChannelDifference(a.at(x, y), glm::u8vec3(b.at(x, y))) > 3;
        return n;
    };
    // A renderer of its own, whose first frame has no reflection: the box's program is first built
    // for a view without clip planes, and the reflected view must not reuse it. With MSAA every
    // view draws radiance (one program for both, but for the planes).
    Renderer renderer;
    const auto frame = [&](const std::string& setting) {
        const Scene scene = parse(s.dump(), {setting, "render.msaa=4"});
        renderer.upload(scene);
        renderer.render(scene, kW, kH);
        return renderer.readImage();
    };
    frame("render.reflections=false");
    const Image by_distance = frame("render.clip_mode=\"clip_distance\"");
    const Image by_projection = frame("render.clip_mode=\"oblique\"");
    const Image unclipped = frame("render.clip_plane=false");
    // The two may differ along the cut's edge only.
    EXPECT_LE(differing(by_distance, by_projection), kW * kH / 200);
    EXPECT_GT(differing(by_distance, unclipped), 300);
}

TEST(PlanarMirror, PartlyOccludedMirrorShowsItsReflectionOnlyWhereItIsVisible) {
    json s = tiltedMirrorScene();
    const Scene plain = parse(s.dump());
    const MirrorGeometry m = mirrorGeometry(plain, "mirror");
    const glm::vec3 image = mirrorPoint({0.6f, 0.3f, 0.8f}, m.point, m.normal);
    // An unlit white card between the eye and the ball's reflection, covering it on screen.
    const glm::vec3 eye{0, 0, 4};
    const glm::vec3 card = eye + 0.5f * (image - eye);
    s["objects"].push_back({{"name", "card"}, {"shape", "quad"}, {"size", {0.25, 0.25}},
                            {"transform", {{"translate", vec(card)}}}, {"material", unlit({1, 1, 1})}});
    const Scene scene = parse(s.dump());
    const Image img = render(scene, kW, kH);
    const glm::vec2 at = project(scene.camera, kW, kH, image);
    EXPECT_EQ(maxChannelDifference(pixelAt(img, at), {255, 255, 255}), 0) << "the card covers the reflection";
    EXPECT_EQ(findColor(img, kRedInMirror, 40).count, 0) << "no reflected ball shows through the card";
    // The rest of the mirror still reflects: its own blend over black is there.
    EXPECT_GT(findColor(img, kMirrorOverBlack, 3).count, 200);
}

// Camera behind a mirror (it faces +z; the eye at z < 0).
json backViewScene(bool two_sided) {
    json s = baseScene({0.2f, 0.1f, -4}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {0, 0, 0}, {3, 3}, 0.5f, two_sided));
    s["objects"].push_back(sphere("front_ball", {0.3f, 0.3f, 1.0f}, 0.2f, {1, 0, 0}));   // the reflecting side
    s["objects"].push_back(sphere("back_ball", {-0.4f, -0.2f, -1.2f}, 0.2f, {0, 1, 0}));  // the eye's side
    return s;
}

TEST(PlanarMirror, OneSidedMirrorFromBehindShowsItsBaseMaterial) {
    const Scene scene = parse(backViewScene(false).dump());
    const Image img = render(scene, kW, kH);
    // The mirror's centre shows its base colour exactly, and neither ball is reflected.
    EXPECT_EQ(maxChannelDifference(pixelAt(img, project(scene.camera, kW, kH, {0, 0, 0})), {0, 0, 255}), 0);
    const glm::vec2 back_image = project(scene.camera, kW, kH, {-0.4f, -0.2f, 1.2f});
    EXPECT_EQ(maxChannelDifference(pixelAt(img, back_image), {0, 0, 255}), 0);
    EXPECT_EQ(findColor(img, kGreenInMirror, 40).count, 0);
}

TEST(PlanarMirror, TwoSidedMirrorReflectsOnBothSides) {
    // From the back: the back ball is reflected (at its mirrored centre) and the front ball,
    // which lies behind the mirror as the eye now sees it, is clipped away.
    const Scene back = parse(backViewScene(true).dump());
    const Image from_back = render(back, kW, kH);
    const glm::vec2 back_image = project(back.camera, kW, kH, {-0.4f, -0.2f, 1.2f});
    const Blob green = findColor(from_back, kGreenInMirror, 40);
    ASSERT_GT(green.count, 20);
    EXPECT_LT(glm::distance(green.centroid, back_image), 2.0f);
    EXPECT_EQ(findColor(from_back, kRedInMirror, 40).count, 0) << "the front ball must not show from the back";
    EXPECT_EQ(findColor(from_back, kRed, 40).count, 0);

    // From the front: the front ball's reflection, and not the back ball's.
    json s = backViewScene(true);
    s["camera"]["position"] = {1.5, 0.8, 4};
    const Scene front = parse(s.dump());
    const Image from_front = render(front, kW, kH);
    const Blob red = findColor(from_front, kRedInMirror, 40);
    ASSERT_GT(red.count, 20);
    EXPECT_LT(glm::distance(red.centroid, project(front.camera, kW, kH, {0.3f, 0.3f, -1.0f})), 2.0f);
    EXPECT_EQ(findColor(from_front, kGreenInMirror, 40).count, 0);
}

TEST(PlanarMirror, WithoutClipPlaneTheBackViewShowsTheSlicedFrontObject) {
    // osgreflect's unresolved case, made visible: a two-sided mirror seen from behind with the
    // clip plane off shows the object on the far side in the reflection.
    const Scene back = parse(backViewScene(true).dump(), {"render.clip_plane=false"});
    const Image img = render(back, kW, kH);
    EXPECT_GT(findColor(img, kRedInMirror, 40).count, 20);
}


TEST(PlanarMirror, FacingMirrorsNestExactlyMaxDepthLevels) {
    // Images of x = 0.5 in x = -2, then in x = 2 seen in x = -2, and so on.
    const float image_x[] = {-4.5f, -7.5f, -12.5f, -15.5f};
    for (int depth = 1; depth <= 3; ++depth) {
        const Scene scene = parse(facingMirrorsScene().dump(), {"render.max_depth=" + std::to_string(depth)});
        const Image img = render(scene, kW, kH);
        float weight = 1.0f;
        for (int level = 1; level <= 4; ++level) {
            weight *= 0.8f;
            const float expected = float(seenInMirror({0, 0, 0}, {0.5f, 0, 0}, weight).r);
            const glm::vec4 px = glm::vec4(pixelAt(img, project(scene.camera, kW, kH, {image_x[level - 1], 0, 0})));
            if (level <= depth) {
                EXPECT_NEAR(px.r, expected, 4.0f) << "max_depth " << depth << ", image " << level;
                EXPECT_LE(px.g + px.b, 2.0f);
            } else {
                EXPECT_LE(px.r, 2.0f) << "max_depth " << depth << " must not show image " << level;
            }
        }
    }
}

TEST(PlanarMirror, FlipWindingKeepsOneSidedSurfacesVisibleInTheReflection) {
    // A one-sided card facing the mirror (its back to the camera): seen only in the reflection.
    json s = baseScene({0, 0, 4}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {0, 0, 0}, {3, 3}));
    s["objects"].push_back({{"name", "card"}, {"shape", "quad"}, {"size", {0.5, 0.5}},
                            {"transform", {{"translate", {0.4, 0.3, 1.5}}, {"rotate", {0, 180, 0}}}},
                            {"material", unlit({1, 1, 0})}});
    const Scene scene = parse(s.dump());
    const glm::vec2 at = project(scene.camera, kW, kH, {0.4f, 0.3f, -1.5f});
    const Image flipped = render(scene, kW, kH);
    EXPECT_LE(maxChannelDifference(pixelAt(flipped, at), seenInMirror(kBlue, {1, 1, 0}, 0.5f)), 3);
    const Image inside_out = render(s.dump(), kW, kH, {"render.flip_winding=false"});
    EXPECT_LE(maxChannelDifference(pixelAt(inside_out, at), kMirrorOverBlack), 3);
    // Directly, the card shows its back, which is culled either way.
    EXPECT_EQ(findColor(flipped, {255, 255, 0}, 10).count, 0);
}

TEST(PlanarMirror, NegativeScaleObjectsKeepTheirFacesInTheReflection) {
    // Winding follows det(R · M): a mirrored (scale −1) one-sided card standing on a floor mirror,
    // facing the camera, is visible directly and in the floor (which sees it from the front too).
    json s = baseScene({0, 1.5f, 4}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("floor", {0, 0, 0}, {-90, 0, 0}, {4, 4}));
    s["objects"].push_back({{"name", "card"}, {"shape", "quad"}, {"size", {0.6, 0.6}},
                            {"transform", {{"translate", {0.3, 0.5, 0.5}}, {"scale", {-1, 1, 1}}}},
                            {"material", unlit({1, 1, 0})}});
    const Scene scene = parse(s.dump());
    const Image img = render(scene, kW, kH);
    const Blob direct = findColor(img, {255, 255, 0}, 3);
    const Blob reflected = findColor(img, seenInMirror(kBlue, {1, 1, 0}, 0.5f), 3);
    EXPECT_GT(direct.count, 100) << "seen directly";
    EXPECT_GT(reflected.count, 50) << "seen in the mirror";
    EXPECT_LT(glm::distance(reflected.centroid, project(scene.camera, kW, kH, {0.3f, -0.5f, 0.5f})), 3.0f);
}

TEST(PlanarMirror, ReflectedLightsLightTheMirrorWorldFromTheRightSide) {
    // A white ball lit from straight above, over a floor mirror. In the mirror world the light is
    // below the image ball, so of two points on the image ball facing the camera the lower one
    // is brighter; without reflected lights it is the other way round.
    json s = baseScene({0, 1, 5}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("floor", {0, 0, 0}, {-90, 0, 0}, {6, 8}, 1.0f));
    s["objects"].push_back({{"name", "ball"}, {"shape", "sphere"}, {"radius", 0.5},
                            {"transform", {{"translate", {0, 1, 0}}}},
                            {"material", {{"color", {1, 1, 1}}, {"roughness", 1.0}}}});
    s["lights"].push_back({{"type", "point"}, {"position", {0, 3, 0}}, {"intensity", 8}});
    // Shadows follow the real light, so with reflect_lights off the image ball's lit side
    // (its real underside) is in the ball's own shadow: this test is about direction alone.
    s["render"]["shadows"] = false;
    const Scene scene = parse(s.dump());
    const glm::vec3 image_centre{0, -1, 0};
    const glm::vec2 low = project(scene.camera, kW, kH, image_centre + 0.5f * glm::normalize(glm::vec3(0, -1, 1)));
    const glm::vec2 high = project(scene.camera, kW, kH, image_centre + 0.5f * glm::normalize(glm::vec3(0, 1, 1)));
    const Image right = render(scene, kW, kH);
    const Image wrong = render(s.dump(), kW, kH, {"render.reflect_lights=false"});
    EXPECT_GT(int(pixelAt(right, low).r), int(pixelAt(right, high).r) + 20);
    EXPECT_GT(int(pixelAt(wrong, high).r), int(pixelAt(wrong, low).r) + 20);
}

TEST(PlanarMirror, BlendOffShowsThePureReflection) {
    const Scene scene = parse(tiltedMirrorScene().dump(), {"render.blend=false"});
    const Image img = render(scene, kW, kH);
    EXPECT_GT(findColor(img, kRed, 40).count, 40) << "direct and reflected ball both pure red";
    EXPECT_EQ(findColor(img, kMirrorOverBlack, 3).count, 0) << "no mirror surface";
}

TEST(PlanarMirror, ReflectionsOffShowsOpaqueMirrors) {
    const Scene scene = parse(tiltedMirrorScene().dump(), {"render.reflections=false"});
    const Image img = render(scene, kW, kH);
    EXPECT_EQ(findColor(img, kRedInMirror, 40).count, 0);
    EXPECT_GT(findColor(img, {0, 0, 255}, 0).count, 1000);
}

TEST(PlanarMirror, FresnelReflectsMoreAtGrazingAngles) {
    // The same mirror seen head-on and at a grazing angle: with Fresnel, the grazing view is
    // closer to the reflected colour (a grey sky) than the head-on view.
    auto scene_at = [](glm::vec3 eye, bool fresnel) {
        json s = baseScene(eye, {0, 0, 0});
        json m = mirrorQuad("mirror", {0, 0, 0}, {-90, 0, 0}, {20, 20}, 0.2f);
        m["mirror"]["fresnel"] = fresnel;
        m["material"] = unlit({0, 0, 0});
        s["objects"].push_back(m);
        s["environment"]["color"] = {0.5, 0.5, 0.5};
        return s.dump();
    };
    const float grazing = render(scene_at({0, 0.3f, 6}, true), kW, kH).at(kW / 2, kH / 2).r;
    const float head_on = render(scene_at({0, 6, 1.5f}, true), kW, kH).at(kW / 2, kH / 2).r;
    const float constant = render(scene_at({0, 0.3f, 6}, false), kW, kH).at(kW / 2, kH / 2).r;
    const float weighted = float(seenInMirror({0, 0, 0}, {0.5f, 0.5f, 0.5f}, 0.2f).r);
    EXPECT_NEAR(head_on, weighted, 6.0f);
    EXPECT_NEAR(constant, weighted, 2.0f);
    EXPECT_GT(grazing, head_on + 40.0f);
}

TEST(PlanarMirror, AMirrorCutIntoTilesShowsWhatTheWholeMirrorShows) {
    // Coplanar tiles that cover a mirror are the same surface, so every pixel must agree with
    // the whole mirror's: each tile's reflected view, scissor, stencil level and culling only
    // cut the one reflection into pieces. Lit objects, so that reflected lights are checked too;
    // a 3×2 tiling of a 3×2 floor seen at an angle, so that the seams cross the reflection.
    auto scene = [](int columns, int rows) {
        json s = baseScene({0.7f, 1.6f, 3.2f}, {0, 0.2f, 0});
        s["lights"].push_back({{"type", "directional"}, {"direction", {-0.3, -1, -0.5}}, {"intensity", 2.5}});
        s["objects"].push_back({{"name", "ball"}, {"shape", "sphere"}, {"radius", 0.35},
                                {"transform", {{"translate", {0.2, 0.45, 0.1}}}},
                                {"material", {{"color", {0.9, 0.3, 0.2}}, {"roughness", 0.4}}}});
        s["objects"].push_back({{"name", "box"}, {"shape", "box"}, {"size", {0.4, 0.7, 0.4}},
                                {"transform", {{"translate", {-0.8, 0.35, -0.4}}, {"rotate", {0, 30, 0}}}},
                                {"material", {{"color", {0.2, 0.6, 0.9}}, {"roughness", 0.3}}}});
        const glm::vec2 size{3.0f / columns, 2.0f / rows};
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c) {
                const glm::vec3 centre{-1.5f + (c + 0.5f) * size.x, 0, -1.0f + (r + 0.5f) * size.y};
                json tile = mirrorQuad("tile" + std::to_string(r * columns + c), centre, {-90, 0, 0}, size);
                tile["material"] = {{"color", {0.3, 0.3, 0.35}}};
                s["objects"].push_back(tile);
            }
        return s.dump();
    };
    const Image whole = render(scene(1, 1), kW, kH);
    const Image tiled = render(scene(3, 2), kW, kH);
    const Image without_reflections = render(scene(1, 1), kW, kH, {"render.reflections=false"});
    int differing = 0, reflected = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (whole.at(x, y) != tiled.at(x, y)) ++differing;
            if (whole.at(x, y) != without_reflections.at(x, y)) ++reflected;
        }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(reflected, 2000) << "the mirror should show the objects' reflections";
}

}  // namespace
}  // namespace speculum::test
