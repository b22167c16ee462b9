// Texture mirrors (mirror.method "texture"), checked against the stencil method and the geometry:
// at roughness 0 the two methods give the same image; the oblique near plane cuts the
// reflection exactly at the mirror; a rough floor blurs its reflection with height above it.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "gl/objects.hpp"
#include "../unit/test_dir.hpp"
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

TEST(TextureMirror, ThePartOfAnObjectBehindTheMirrorIsCutAway) {
    // A green box through the mirror z = 0, most of it behind. Unclipped, its hidden part would
    // be drawn into the texture between the mirrored eye and the mirror, and be seen in the
    // mirror where the real eye's ray passes in front of the box: at the image of (0.5, 0, 0.6).
    json s = baseScene({-1.5f, 0.3f, 3}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {0, 0, 0}, {4, 3}));
    s["objects"].push_back({{"name", "box"}, {"shape", "box"}, {"size", {0.3, 0.3, 1.0}},
                            {"transform", {{"translate", {0.5, 0, -0.3}}}}, {"material", unlit({0, 1, 0})}});
    for (const char* mode : {"clip_distance", "oblique"}) {
        const std::vector<std::string> texture =
            plus(textureMethod({"mirror"}), {std::string("render.clip_mode=\"") + mode + "\""});
        const Scene scene = parse(s.dump(), texture);
        const glm::vec2 at = project(scene.camera, kW, kH, {0.5f, 0.0f, 0.6f});
        const Image clipped = render(scene, kW, kH);
        const Image unclipped = render(s.dump(), kW, kH, plus(texture, {"render.clip_plane=false"}));
        EXPECT_LE(maxChannelDifference(pixelAt(clipped, at), kMirrorOverBlack), 3) << mode;
        EXPECT_LE(maxChannelDifference(pixelAt(unclipped, at), kGreenInMirror), 3) << mode << ": the test must see it";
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

// A normal map of one normal: tilted by `degrees` from the surface normal towards the tangent
// (+u). Returns its path and the normal as the shader decodes it (bytes / 255 · 2 − 1).
std::pair<std::string, glm::vec3> constantNormalMap(float degrees) {
    const float a = glm::radians(degrees);
    const glm::vec3 m{std::sin(a), 0.0f, std::cos(a)};
    const glm::u8vec3 bytes = glm::u8vec3(glm::round((m * 0.5f + 0.5f) * 255.0f));
    Image image{4, 4, std::vector<std::uint8_t>(4 * 4 * 4)};
    for (int i = 0; i < 16; ++i) {
        image.rgba[std::size_t(i) * 4 + 0] = bytes.x;
        image.rgba[std::size_t(i) * 4 + 1] = bytes.y;
        image.rgba[std::size_t(i) * 4 + 2] = bytes.z;
        image.rgba[std::size_t(i) * 4 + 3] = 255;
    }
    const std::string path = (processTestDir() / ("tilt_" + std::to_string(int(degrees * 100)) + ".png")).string();
    writePng(image, path);
    return {path, glm::vec3(bytes) / 255.0f * 2.0f - 1.0f};
}

// A floor texture mirror (half reflective, unlit blue, bent by `normal_map` at distortion 1)
// facing a dark wall at z = −3 with a small red marker on it.
json bentFloorScene(const std::string& normal_map, float floor_size, float guard_band) {
    json s = baseScene({0, 1.2f, 3}, {0, 0.3f, 0});
    json floor = mirrorQuad("floor", {0, 0, 0}, {-90, 0, 0}, {floor_size, floor_size});
    floor["material"]["normal_texture"] = normal_map;
    floor["mirror"]["method"] = "texture";
    floor["mirror"]["distortion"] = 1.0;
    floor["mirror"]["guard_band"] = guard_band;
    s["objects"].push_back(floor);
    s["objects"].push_back({{"name", "wall"}, {"shape", "quad"}, {"size", {10, 4}},
                            {"transform", {{"translate", {0, 1.5, -3}}}}, {"material", unlit({0.1f, 0.1f, 0.1f})}});
    s["objects"].push_back({{"name", "marker"}, {"shape", "quad"}, {"size", {0.16, 0.16}},
                            {"transform", {{"translate", {0, 0.6, -2.99}}}}, {"material", unlit({1, 0, 0})}});
    return s;
}

// Where the marker's reflection is seen when the floor's normal is `n` everywhere: the pixel
// whose ray, reflected about n at the floor y = 0, passes through the marker's centre.
glm::vec2 bentImage(const Camera& camera, int w, int h, glm::vec3 n) {
    const glm::vec3 target{0, 0.6f, -2.99f};
    auto miss = [&](glm::vec2 px) {
        const glm::mat4 inverse = glm::inverse(
            glm::perspective(glm::radians(camera.fov_y_deg), float(w) / float(h), camera.near, camera.far) *
            glm::lookAt(camera.position, camera.target, camera.up));
        const glm::vec2 ndc{px.x / w * 2 - 1, 1 - px.y / h * 2};
        const glm::vec4 far = inverse * glm::vec4(ndc, 1, 1);
        const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - camera.position);
        if (d.y >= 0) return 1e9f;
        const glm::vec3 x = camera.position + d * (-camera.position.y / d.y);
        const glm::vec3 r = glm::reflect(d, n);
        if (r.z >= 0) return 1e9f;
        const glm::vec3 q = x + r * ((target.z - x.z) / r.z);
        return glm::distance(q, target);
    };
    glm::vec2 best{0, 0};
    float best_miss = 1e9f;
    for (float step : {1.0f, 0.05f}) {
        const glm::vec2 centre = best;
        const float reach = step == 1.0f ? float(std::max(w, h)) : 1.5f;
        for (float y = (step == 1.0f ? 0.0f : centre.y - reach); y <= (step == 1.0f ? float(h) : centre.y + reach); y += step)
            for (float x = (step == 1.0f ? 0.0f : centre.x - reach); x <= (step == 1.0f ? float(w) : centre.x + reach);
                 x += step)
                if (const float m = miss({x, y}); m < best_miss) {
                    best_miss = m;
                    best = {x, y};
                }
    }
    return best;
}

TEST(TextureMirror, ATiltedNormalMapMovesTheReflectionAsTheTiltPredicts) {
    constexpr int w = 480, h = 360;
    const glm::u8vec3 marker = seenInMirror(kBlue, {1, 0, 0}, 0.5f);
    glm::vec2 flat{0.0f};
    for (float degrees : {0.0f, 2.0f, 5.0f}) {
        const auto [path, m] = constantNormalMap(degrees);
        const Scene scene = parse(bentFloorScene(path, 8, 0.1f).dump());
        const Image image = render(scene, w, h);
        // The floor quad's tangent frame (T = +x, B = +z in the world, N = +y): the map's normal.
        const glm::vec3 n = glm::normalize(glm::vec3(m.x, m.z, m.y));
        const glm::vec2 expected = bentImage(scene.camera, w, h, n);
        const Blob seen = findColor(image, marker, 24, expected, 20.0f);
        ASSERT_GT(seen.count, 10) << degrees << "°: no reflection of the marker near " << expected.x << "," << expected.y;
        std::printf("  tilt %.0f°: reflection at %.2f, %.2f, expected %.2f, %.2f\n", degrees, seen.centroid.x,
                    seen.centroid.y, expected.x, expected.y);
        EXPECT_LT(glm::distance(seen.centroid, expected), 2.0f) << degrees << "°";
        if (degrees == 0.0f) flat = expected;
        else EXPECT_GT(glm::distance(expected, flat), 1.0f * degrees) << "the test needs the tilt to move it";
    }
}

TEST(TextureMirror, TheGuardBandKeepsBentLookupsInsideTheTexture) {
    // A 3 × 3 floor bent by 3°, seen from five places along x: with the default 10 % guard band
    // the mirror shows what a band far wider shows (no lookup clamped at the texture's edge);
    // without one, the bent lookups run off the edge and smear its last texels.
    constexpr int w = 240, h = 180;
    const std::string map = constantNormalMap(3.0f).first;
    long long clamped_without_guard = 0;
    for (float x : {-1.5f, -0.75f, 0.0f, 0.75f, 1.5f}) {
        const std::vector<std::string> camera{"camera.position=[" + std::to_string(x) + ", 1.2, 3]",
                                              "camera.target=[" + std::to_string(x * 0.5f) + ", 0.3, 0]"};
        const Scene scene = parse(bentFloorScene(map, 3, 0.1f).dump(), camera);
        const std::vector<bool> mask = mirrorPixels(scene, {"floor"}, w, h);
        const Image guarded = render(scene, w, h);
        const Image wide = render(bentFloorScene(map, 3, 0.6f).dump(), w, h, camera);
        const Image none = render(bentFloorScene(map, 3, 0.0f).dump(), w, h, camera);
        const Agreement a = agreement(wide, guarded, mask);
        EXPECT_GE(a.within_3, 0.999) << "camera x " << x;
        clamped_without_guard += std::llround((1.0 - agreement(wide, none, mask).within_3) * double(a.pixels));
    }
    EXPECT_GT(clamped_without_guard, 100) << "without a guard band the edge must show";
}

// render.msaa asks for up to 8 samples; a driver with fewer (llvmpipe: 4) gives the frame its
// maximum, and a texture mirror's own multisampled texture must take the same rather than ask the
// GL for more than it makes (which it refuses: GL_INVALID_OPERATION). Where the driver has 8, 8x
// renders as well.
TEST(TextureMirror, AnMsaaAboveTheDriversMaximumRendersAsTheMaximum) {
    json s = baseScene({0, 0.7f, 3}, {0, 0.2f, 0});
    s["objects"].push_back({{"name", "floor"}, {"shape", "quad"}, {"size", {8, 8}},
                            {"transform", {{"rotate", {-90, 0, 0}}}}, {"material", unlit({0, 0, 0})},
                            {"mirror", {{"reflectivity", 1.0}, {"method", "texture"}, {"roughness", 0.2}}}});
    s["objects"].push_back({{"name", "bar"}, {"shape", "box"}, {"size", {1.6, 1.2, 0.05}},
                            {"transform", {{"translate", {0, 0.6, 0}}}}, {"material", unlit({1, 1, 1})}});
    Image eight;
    ASSERT_NO_THROW(eight = render(s.dump(), 160, 120, {"render.msaa=8"}));
    const int most = gl::supportedSamples(8);
    if (most < 8) {
        EXPECT_EQ(meanDifference(eight, render(s.dump(), 160, 120, {"render.msaa=" + std::to_string(most)})), 0.0)
            << "the driver's maximum is " << most;
    }
    // The reflection is there: the bar's white at its mirror image, 0.3 below the floor.
    const glm::vec2 reflected = project(parse(s.dump()).camera, 160, 120, {0.0f, -0.3f, 0.025f});
    EXPECT_LE(maxChannelDifference(pixelAt(eight, reflected), {255, 255, 255}), 8);
}

}  // namespace
}  // namespace speculum::test
