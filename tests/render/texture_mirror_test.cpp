// Texture mirrors (mirror.method "texture"), checked against the stencil method and the geometry:
// at roughness 0 the two methods give the same image; the oblique near plane cuts the
// reflection exactly at the mirror; a rough floor blurs its reflection with height above it.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mirror_scenes.hpp"

namespace speculum::test {
namespace {

std::vector<std::string> textureMethod(const std::vector<std::string>& mirrors) {
    std::vector<std::string> out;
    for (const std::string& m : mirrors) out.push_back("objects." + m + ".mirror.method=\"texture\"");
    return out;
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// The pixels whose centres lie inside any of the mirrors' outlines.
std::vector<bool> mirrorPixels(const Scene& scene, const std::vector<std::string>& mirrors, int w, int h) {
    std::vector<bool> mask(std::size_t(w) * h, false);
    for (const std::string& name : mirrors) {
        const std::vector<glm::vec3> corners = mirrorGeometry(scene, name).corners;
        std::vector<glm::vec2> outline;
        for (glm::vec3 c : corners) outline.push_back(project(scene.camera, w, h, c));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (insideDistance(outline, {x + 0.5f, y + 0.5f}) > 0.0f) mask[std::size_t(y) * w + x] = true;
    }
    return mask;
}

struct Agreement {
    double mean = 0.0;          // mean absolute difference per channel, 8-bit levels
    double within_3 = 0.0;      // share of pixels whose channels all differ by 3 levels or less
    long long pixels = 0;
};

Agreement agreement(const Image& a, const Image& b, const std::vector<bool>& mask) {
    Agreement r;
    long long close = 0;
    double sum = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!mask[std::size_t(y) * a.width + x]) continue;
            const glm::ivec4 d = glm::abs(glm::ivec4(a.at(x, y)) - glm::ivec4(b.at(x, y)));
            sum += d.r + d.g + d.b;
            close += std::max({d.r, d.g, d.b}) <= 3;
            ++r.pixels;
        }
    r.mean = sum / (3.0 * double(std::max(r.pixels, 1LL)));
    r.within_3 = double(close) / double(std::max(r.pixels, 1LL));
    return r;
}

// `textured` of `mirrors` drawn by the texture method against all of them by the stencil.
void expectSameImage(const std::string& what, const json& scene_json, const std::vector<std::string>& mirrors,
                     const std::vector<std::string>& overrides, std::vector<std::string> textured = {}) {
    constexpr int w = kW, h = kH;
    if (textured.empty()) textured = mirrors;
    const Scene scene = parse(scene_json.dump(), overrides);
    const Image stencil = render(scene, w, h);
    const Image texture = render(scene_json.dump(), w, h, plus(overrides, textureMethod(textured)));
    const Agreement a = agreement(stencil, texture, mirrorPixels(scene, mirrors, w, h));
    std::printf("  %-34s %6lld mirror pixels: mean |difference| %.3f, within 3 levels %.2f %%\n", what.c_str(),
                a.pixels, a.mean, 100.0 * a.within_3);
    ASSERT_GT(a.pixels, 500) << what;
    EXPECT_LT(a.mean, 1.0) << what;
    EXPECT_GE(a.within_3, 0.99) << what;
}

TEST(TextureMirror, AtRoughnessZeroItGivesTheStencilMirrorsImage) {
    expectSameImage("tilted mirror", tiltedMirrorScene(), {"mirror"}, {});
    expectSameImage("tilted mirror, oblique", tiltedMirrorScene(), {"mirror"}, {"render.clip_mode=\"oblique\""});
    expectSameImage("small mirror", stencilScene(), {"mirror"}, {});
    expectSameImage("box behind the mirror", behindMirrorScene(), {"mirror"}, {});
    for (int depth = 1; depth <= 3; ++depth)
        expectSameImage("facing mirrors, max_depth " + std::to_string(depth), facingMirrorsScene(), {"left", "right"},
                        {"render.max_depth=" + std::to_string(depth)});
}

TEST(TextureMirror, AtRoughnessZeroTheLitDefaultSceneMatchesWithMsaa) {
    // Lit, textured, 4x MSAA, the wall mirror seen in the floor and the floor in the wall. The
    // floor's material roughness (0.3) would blur it: roughness 0 is asked for explicitly.
    const std::string scene_json = defaultSceneJson();
    const std::vector<std::string> sharp{"objects.floor_mirror.mirror.roughness=0",
                                         "objects.wall_mirror.mirror.roughness=0"};
    const Scene scene = parse(scene_json);
    const Image stencil = render(scene, 320, 180);
    const Image texture =
        render(scene_json, 320, 180, plus(textureMethod({"floor_mirror", "wall_mirror"}), sharp));
    const Agreement a = agreement(stencil, texture, mirrorPixels(scene, {"floor_mirror", "wall_mirror"}, 320, 180));
    std::printf("  default scene: %lld mirror pixels, mean |difference| %.3f, within 3 levels %.2f %%\n", a.pixels,
                a.mean, 100.0 * a.within_3);
    EXPECT_LT(a.mean, 1.0);
    EXPECT_GE(a.within_3, 0.99);
}

TEST(TextureMirror, StencilMirrorsSeeTextureMirrorsAndTheOtherWayRound) {
    // Each method inside the other, to depth 3: the nested images land as the stencil's do.
    for (const char* texture_one : {"left", "right"})
        expectSameImage(std::string("facing mirrors, ") + texture_one + " a texture", facingMirrorsScene(),
                        {"left", "right"}, {"render.max_depth=3"}, {texture_one});
}

TEST(TextureMirror, WhatIsBehindTheMirrorNeverAppears) {
    for (const char* mode : {"clip_distance", "oblique"}) {
        const json s = behindMirrorScene();
        const Scene scene = parse(s.dump());
        const glm::vec2 at = project(scene.camera, kW, kH, {0.3f, 0.2f, 1.5f});  // the box's mirror image
        const std::vector<std::string> texture =
            plus(textureMethod({"mirror"}), {std::string("render.clip_mode=\"") + mode + "\""});
        const Image clipped = render(s.dump(), kW, kH, texture);
        const Image unclipped = render(s.dump(), kW, kH, plus(texture, {"render.clip_plane=false"}));
        EXPECT_LE(maxChannelDifference(pixelAt(clipped, at), kMirrorOverBlack), 3) << mode;
        EXPECT_LE(maxChannelDifference(pixelAt(unclipped, at), kGreenInMirror), 3) << mode << ": the test must see it";
        EXPECT_EQ(findColor(clipped, kGreenInMirror, 10).count, 0) << mode;
    }
}

TEST(TextureMirror, AnObjectCrossingTheMirrorIsCutExactlyAtThePlane) {
    // A flat green card through the mirror z = 0: its front half seen directly, its reflection
    // behind; walking up the centre column, pure green turns to reflected green where the card
    // meets the plane, and the reflection ends at the image of the card's front edge.
    json s = baseScene({0, 1.6f, 3}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {0, 0, 0}, {3, 3}));
    s["objects"].push_back({{"name", "card"}, {"shape", "quad"}, {"size", {1.0, 1.2}},
                            {"transform", {{"rotate", {-90, 0, 0}}}},
                            {"material", {{"color", {0, 1, 0}}, {"unlit", true}, {"double_sided", true}}}});
    constexpr int w = 240, h = 240;
    for (const char* mode : {"clip_distance", "oblique"}) {
        const Scene scene = parse(s.dump(), plus(textureMethod({"mirror"}), {std::string("render.clip_mode=\"") + mode + "\""}));
        const Image image = render(scene, w, h);
        const float contact = project(scene.camera, w, h, {0, 0, 0}).y;
        const float far_edge = project(scene.camera, w, h, {0, 0, -0.6f}).y;  // the front edge's image
        const int x = w / 2;
        // Rows (y down) where the column turns from pure to reflected green and from that to the mirror.
        float to_reflected = -1, to_mirror = -1;
        for (int y = h - 1; y > 0; --y) {
            const glm::u8vec4 below = image.at(x, y), above = image.at(x, y - 1);
            if (to_reflected < 0 && maxChannelDifference(below, {0, 255, 0}) <= 3 &&
                maxChannelDifference(above, {0, 255, 0}) > 3)
                to_reflected = float(y);
            if (to_reflected >= 0 && to_mirror < 0 && maxChannelDifference(below, kGreenInMirror) <= 12 &&
                maxChannelDifference(above, kGreenInMirror) > 12)
                to_mirror = float(y);
        }
        EXPECT_NEAR(to_reflected, contact, 1.0f) << mode;
        EXPECT_NEAR(to_mirror, far_edge, 1.0f) << mode;
        EXPECT_GT(findColor(image, kGreenInMirror, 6).count, 200) << mode;
    }
}

// The 10–90 % width, in pixels, of the rising edge nearest `x_edge` on row `y`, measured in
// radiance (the blur is linear there; the display transform is not).
float edgeWidth(const Image& image, int y, float x_edge) {
    std::vector<float> r(std::size_t(image.width));
    for (int x = 0; x < image.width; ++x) r[std::size_t(x)] = fromDisplay(glm::vec3(image.at(x, y)) / 255.0f).r;
    const int centre = int(std::round(x_edge));
    const int lo = std::max(0, centre - 60), hi = std::min(image.width - 1, centre + 60);
    const float low = *std::min_element(r.begin() + lo, r.begin() + hi + 1);
    const float high = *std::max_element(r.begin() + lo, r.begin() + hi + 1);
    auto crossing = [&](float level) {
        const float v = low + level * (high - low);
        for (int x = lo; x < hi; ++x)
            if (r[std::size_t(x)] < v && r[std::size_t(x + 1)] >= v)
                return float(x) + (v - r[std::size_t(x)]) / (r[std::size_t(x + 1)] - r[std::size_t(x)]);
        return float(hi);
    };
    return crossing(0.9f) - crossing(0.1f);
}

TEST(TextureMirror, ARoughFloorBlursItsReflectionWithHeightAndKeepsContactSharp) {
    // A white board standing on a rough black floor mirror that reflects everything (roughness
    // 0.3); its left edge's reflection, row by row.
    json s = baseScene({0, 0.7f, 3}, {0, 0.2f, 0});
    s["render"]["msaa"] = 4;
    s["objects"].push_back({{"name", "floor"}, {"shape", "quad"}, {"size", {8, 8}},
                            {"transform", {{"rotate", {-90, 0, 0}}}}, {"material", unlit({0, 0, 0})},
                            {"mirror", {{"reflectivity", 1.0}, {"method", "texture"}, {"roughness", 0.3}}}});
    s["objects"].push_back({{"name", "bar"}, {"shape", "box"}, {"size", {1.6, 1.2, 0.05}},
                            {"transform", {{"translate", {0, 0.6, 0}}}}, {"material", unlit({1, 1, 1})}});
    constexpr int w = 320, h = 240;
    const Scene scene = parse(s.dump());
    const Image image = render(scene, w, h);
    // Rows of the reflection at heights above the floor (mirrored below it), on the bar's face.
    const float heights[] = {0.01f, 0.1f, 0.25f, 0.45f, 0.7f};
    float previous = 0.0f;
    for (float height : heights) {
        const glm::vec2 edge = project(scene.camera, w, h, {-0.8f, -height, 0.025f});
        const float width = edgeWidth(image, int(edge.y), edge.x);
        std::printf("  reflection %.2f above the floor: edge 10-90 %% over %.2f px\n", height, width);
        if (height == heights[0]) {
            EXPECT_LE(width, 2.0f) << "sharp at contact";
        } else {
            EXPECT_GT(width, previous) << "blur grows with height, at " << height;
        }
        previous = width;
    }
    // And the direct image of the bar stays sharp: the blur is the reflection's alone.
    const glm::vec2 direct = project(scene.camera, w, h, {-0.8f, 0.45f, 0.025f});
    EXPECT_LE(edgeWidth(image, int(direct.y), direct.x), 2.0f);
}

}  // namespace
}  // namespace speculum::test
