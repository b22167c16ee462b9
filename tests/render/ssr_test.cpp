// Screen-space reflections against geometry: a small unlit sphere over a perfectly smooth metal
// floor (not a mirror object) is reflected where its mirrored centre projects; where the
// reflected thing is off screen, or a ray goes to the sky or passes behind a thin plate, the
// pixel is the fallback's (the same render with SSR off). The Hi-Z pyramid read back holds at
// each texel the minimum of the texels below it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/programs.hpp"
#include "render/ssr_pass.hpp"
#include "render_fixture.hpp"

namespace speculum::test {
namespace {

using nlohmann::json;
constexpr int kW = 320, kH = 240;

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

// A uniform grey environment, no lights: the floor (white metal, roughness 0, F_env = 1) shows
// the environment exactly, or with SSR what the trace found.
json floorScene(glm::vec3 eye, glm::vec3 target) {
    return {{"camera", {{"position", vec(eye)}, {"target", vec(target)}, {"fov_y", 50}, {"near", 0.1}, {"far", 100}}},
            {"environment", {{"color", {0.2, 0.2, 0.2}}}},
            {"lights", json::array()},
            {"objects",
             {{{"name", "floor"}, {"shape", "quad"}, {"size", {40, 40}}, {"transform", {{"rotate", {-90, 0, 0}}}},
               {"material", {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0}}}}}},
            {"render", {{"msaa", 1}, {"ssr_thickness", 0.1}, {"ssr_max_steps", 128}}}};
}

json unlitSphere(glm::vec3 at, float radius, glm::vec3 color) {
    return {{"name", "ball"}, {"shape", "sphere"}, {"radius", radius}, {"transform", {{"translate", vec(at)}}},
            {"material", {{"color", vec(color)}, {"unlit", true}}}};
}

Image renderSsr(const json& scene, bool ssr, std::vector<std::string> overrides = {}) {
    overrides.push_back(std::string("render.ssr=") + (ssr ? "true" : "false"));
    return render(scene.dump(), kW, kH, overrides);
}

int maxDifference(glm::u8vec4 a, glm::u8vec4 b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST(Ssr, SphereReflectionLiesAtTheProjectionOfItsMirroredCentre) {
    const glm::vec3 eye{0.0f, 1.2f, 4.0f}, centre{0.0f, 0.45f, 0.0f};
    json scene = floorScene(eye, {0.0f, 0.2f, 0.0f});
    scene["objects"].push_back(unlitSphere(centre, 0.15f, {0, 1, 0}));
    const Scene parsed = parse(scene.dump());
    const glm::vec2 direct = project(parsed.camera, kW, kH, centre);
    const glm::vec2 mirrored = project(parsed.camera, kW, kH, mirrorPoint(centre, {0, 0, 0}, {0, 1, 0}));
    ASSERT_GT(mirrored.y, direct.y + 20.0f);
    const float radius = 0.45f * (mirrored.y - direct.y);  // a disc around the reflection, short of the sphere
    const Image off = renderSsr(scene, false);
    // At full resolution, and at half (render.ssr_half_resolution: a ray per 2 × 2 pixels).
    double full_rays = 0.0;
    for (const bool half : {false, true}) {
        const Image on = renderSsr(scene, true, {std::string("render.ssr_half_resolution=") + (half ? "true" : "false")});
        const Blob reflection = findColor(on, {0, 255, 0}, 60, mirrored, radius);
        const Blob sphere = findColor(on, {0, 255, 0}, 60, direct, radius);
        std::printf("  %s: sphere %d px at (%.2f, %.2f); reflection %d px at (%.2f, %.2f), expected (%.2f, %.2f)\n",
                    half ? "half resolution" : "full resolution", sphere.count, sphere.centroid.x, sphere.centroid.y,
                    reflection.count, reflection.centroid.x, reflection.centroid.y, mirrored.x, mirrored.y);
        ASSERT_GT(sphere.count, 50);
        // SSR sees only what the camera sees: the underside the floor shows is not on screen.
        ASSERT_GT(reflection.count, 0.4 * sphere.count) << (half ? "half" : "full");
        EXPECT_LT(glm::length(reflection.centroid - mirrored), 2.0f) << (half ? "half" : "full");
        // One ray per floor pixel at full resolution (the floor fills the image below its
        // horizon), one per 2 × 2 block at half resolution: a quarter as many.
        const double rays = double(sharedRenderer().ssrLookups().size());
        if (!half) {
            full_rays = rays;
            EXPECT_GT(rays, 0.4 * kW * kH);
        } else {
            EXPECT_NEAR(rays / full_rays, 0.25, 0.02);
        }
    }
    // Without SSR the floor reflects the environment only.
    EXPECT_EQ(findColor(off, {0, 255, 0}, 60, mirrored, radius).count, 0);
    renderSsr(scene, false);
    EXPECT_TRUE(sharedRenderer().ssrLookups().empty());  // the last frame had SSR off
}

// The sphere above the top of the image: its mirrored centre projects onto the floor, but its
// reflected rays leave the screen, and the floor there shows the fallback (the environment).
TEST(Ssr, WhereTheReflectedRayLeavesTheScreenThePixelIsTheFallbacks) {
    const glm::vec3 eye{0.0f, 2.0f, 4.0f}, centre{0.0f, 2.5f, 0.0f};
    json scene = floorScene(eye, {0.0f, 0.0f, 0.0f});
    scene["objects"].push_back(unlitSphere(centre, 0.3f, {0, 1, 0}));
    const Scene parsed = parse(scene.dump());
    const glm::vec2 direct = project(parsed.camera, kW, kH, centre);
    const glm::vec2 mirrored = project(parsed.camera, kW, kH, mirrorPoint(centre, {0, 0, 0}, {0, 1, 0}));
    ASSERT_LT(direct.y, -30.0f) << "the sphere must be off screen";
    ASSERT_GT(mirrored.y, 0.0f);
    ASSERT_LT(mirrored.y, float(kH));
    const Image on = renderSsr(scene, true);
    const Image off = renderSsr(scene, false);
    int worst = 0;
    for (int y = std::max(0, int(mirrored.y) - 20); y < std::min(kH, int(mirrored.y) + 20); ++y)
        for (int x = std::max(0, int(mirrored.x) - 20); x < std::min(kW, int(mirrored.x) + 20); ++x)
            worst = std::max(worst, maxDifference(on.at(x, y), off.at(x, y)));
    std::printf("  largest difference around the mirrored centre (%.1f, %.1f): %d levels\n", mirrored.x, mirrored.y,
                worst);
    EXPECT_LE(worst, 2);
}

// A thin unlit red plate floating above the floor, facing the camera. A floor pixel's reflected
// ray either meets the plate (computed here) or passes under it, then behind it in screen space,
// then to the sky: those must show the fallback, with no red streak below the plate's true
// reflection; rays that meet the plate show red.
TEST(Ssr, RaysBehindAThinPlateOrIntoTheSkyAreMisses) {
    const glm::vec3 eye{0.0f, 1.0f, 4.0f};
    const float half_width = 0.6f, y0 = 0.5f, y1 = 0.9f, z = 0.0f, thickness = 0.02f;
    json scene = floorScene(eye, {0.0f, 0.3f, 0.0f});
    scene["objects"].push_back({{"name", "plate"}, {"shape", "box"}, {"size", {2 * half_width, y1 - y0, thickness}},
                                {"transform", {{"translate", {0.0, (y0 + y1) / 2, z}}}},
                                {"material", {{"color", {1, 0, 0}}, {"unlit", true}}}});
    const Scene parsed = parse(scene.dump());
    const Image off = renderSsr(scene, false);
    const Image on = renderSsr(scene, true);
    const std::vector<float> lookups = sharedRenderer().ssrLookups();
    // Floor pixels by where their reflected ray goes: into the plate, under it (then behind it,
    // in screen space, before the sky), or past its sides and over it into the sky.
    int reflected = 0, red_reflected = 0, under = 0, red_under = 0, sky = 0, worst_sky = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Ray ray = pixelRay(parsed.camera, kW, kH, x, y);
            if (ray.direction.y >= 0.0f) continue;
            const float t = -ray.origin.y / ray.direction.y;
            const glm::vec3 p = ray.origin + t * ray.direction;
            // Floor pixels not covered by the plate in front of them (the plate's front face at z + t/2).
            const float t_plate = (z + thickness / 2 - ray.origin.z) / ray.direction.z;
            const glm::vec3 q = ray.origin + t_plate * ray.direction;
            if (t_plate > 0 && t_plate < t && std::abs(q.x) < half_width + 0.05f && q.y > y0 - 0.05f) continue;
            const glm::vec3 r{ray.direction.x, -ray.direction.y, ray.direction.z};
            if (r.z >= 0.0f || p.z < z) continue;
            const glm::vec3 h = p + ((z + thickness / 2 - p.z) / r.z) * r;
            // A margin at the plate's edges: the image has no sub-pixel answer there.
            const float margin = 0.04f;
            const glm::u8vec4 c = on.at(x, y);
            const bool red = c.r > 150 && c.g < 100;
            if (std::abs(h.x) < half_width - margin && h.y > y0 + margin && h.y < y1 - margin) {
                ++reflected;
                red_reflected += red;
            } else if (std::abs(h.x) < half_width - margin && h.y < y0 - margin) {
                ++under;
                red_under += red;
            } else if (std::abs(h.x) > half_width + margin || h.y > y1 + margin) {
                ++sky;
                worst_sky = std::max(worst_sky, maxDifference(c, off.at(x, y)));
            }
        }
    std::vector<float> sorted = lookups;
    std::sort(sorted.begin(), sorted.end());
    std::printf("  floor pixels whose ray meets the plate: %d (%d red); passes under it: %d (%d red); goes to the "
                "sky: %d (largest difference from SSR off %d levels)\n  depth lookups per ray: median %.0f, max %.0f "
                "over %zu rays\n",
                reflected, red_reflected, under, red_under, sky, worst_sky,
                sorted.empty() ? 0.0f : sorted[sorted.size() / 2], sorted.empty() ? 0.0f : sorted.back(), sorted.size());
    ASSERT_GT(reflected, 200);
    // Measured: 1210 of 1224 (before the linear tail, rows of these rays ran out of steps and
    // about a quarter showed the fallback).
    EXPECT_GE(red_reflected, 0.95 * reflected);
    ASSERT_GT(under, 200);
    EXPECT_LE(red_under, 0.01 * under) << "a streak behind the plate";
    ASSERT_GT(sky, 10000);
    EXPECT_LE(worst_sky, 3);
    ASSERT_FALSE(sorted.empty());
    EXPECT_LE(sorted.back(), float(parsed.render.ssr_max_steps + 1));  // the cap, and the validation's lookup
}

// The resolver's first rule: where the surface is a planar mirror, its own reflection answers.
// A stencil floor mirror (blended with dual-source factors, then the camera's view writes SSR's
// four draw buffers: a leftover dual-source blend function failed that draw) shows the same
// image with SSR on as off, while a glossy metal ball beside it gains SSR's reflection of the
// green board beside it.
TEST(Ssr, AStencilMirrorKeepsItsOwnReflectionInAnSsrFrame) {
    const glm::vec3 eye{0.0f, 1.2f, 4.0f};
    json scene = floorScene(eye, {0.0f, 0.3f, 0.0f});
    scene["objects"][0]["mirror"] = {{"reflectivity", 1.0}};
    // A green board to the ball's left, facing it (and seen by the camera).
    scene["objects"].push_back({{"name", "board"}, {"shape", "box"}, {"size", {0.05, 1.0, 1.6}},
                                {"transform", {{"translate", {-0.5, 0.5, 0.0}}}},
                                {"material", {{"color", {0, 1, 0}}, {"unlit", true}}}});
    scene["objects"].push_back({{"name", "metal"}, {"shape", "sphere"}, {"radius", 0.3},
                                {"transform", {{"translate", {0.2, 0.5, 0.0}}}},
                                {"material", {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0}}}});
    const Scene parsed = parse(scene.dump());
    const Image off = renderSsr(scene, false);
    const Image on = renderSsr(scene, true);
    // Floor pixels: those whose camera ray meets the floor before either sphere's bounds.
    int floor = 0, worst = 0, metal = 0, metal_changed = 0;
    const glm::vec2 metal_centre = project(parsed.camera, kW, kH, {0.2f, 0.5f, 0.0f});
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Ray ray = pixelRay(parsed.camera, kW, kH, x, y);
            const float t = ray.direction.y < 0.0f ? -ray.origin.y / ray.direction.y : -1.0f;
            const auto hitsSphere = [&](glm::vec3 c, float r) {
                const glm::vec3 oc = ray.origin - c;
                const float b = glm::dot(oc, ray.direction), disc = b * b - (glm::dot(oc, oc) - r * r);
                return disc > 0.0f && -b - std::sqrt(disc) < t;
            };
            const float t_board = (-0.5f + 0.03f - ray.origin.x) / ray.direction.x;  // the board's +x face
            const glm::vec3 b = ray.origin + t_board * ray.direction;
            const bool board = t_board > 0.0f && t_board < t && b.y < 1.05f && std::abs(b.z) < 0.85f;
            if (t > 0.0f && !board && !hitsSphere({0.2f, 0.5f, 0.0f}, 0.33f)) {
                ++floor;
                worst = std::max(worst, maxDifference(on.at(x, y), off.at(x, y)));
            }
            if (glm::length(glm::vec2(x, y) - metal_centre) < 15.0f) {
                ++metal;
                metal_changed += on.at(x, y).g > off.at(x, y).g + 8;
            }
        }
    std::printf("  floor mirror: %d px, largest difference SSR on/off %d levels; metal ball: %d of %d px changed\n",
                floor, worst, metal_changed, metal);
    ASSERT_GT(floor, 20000);
    EXPECT_LE(worst, 2);
    // The board's face is seen nearly edge on, so SSR finds it for part of the ball's left side
    // only (measured: 96 of 709 pixels); with SSR off the ball shows the grey environment alone.
    EXPECT_GT(metal_changed, 0.05 * metal) << "SSR must still answer on the ball: the board's green";
}

TEST(Ssr, AMirrorInFrontOfAGlossySurfaceGetsNoScreenSpaceReflection) {
    // A black wall mirror standing on the glossy floor hides the floor behind it; a green board
    // stands further back, where the floor's reflected rays would find it. SSR reads the camera's
    // scene-pass outputs, which must hold the mirror there (nothing to trace), not the floor the
    // mirror covers: the mirror's pixels are the same with SSR on and off.
    const glm::vec3 eye{0.0f, 1.2f, 4.0f};
    json scene = floorScene(eye, {0.0f, 0.3f, 0.0f});
    scene["objects"].push_back({{"name", "wall mirror"}, {"shape", "quad"}, {"size", {1.6, 0.8}},
                                {"transform", {{"translate", {0.0, 0.45, 0.0}}}},
                                {"material", {{"color", {0, 0, 0}}, {"unlit", true}}},
                                {"mirror", {{"reflectivity", 0.5}}}});
    scene["objects"].push_back({{"name", "board"}, {"shape", "box"}, {"size", {3.0, 2.0, 0.05}},
                                {"transform", {{"translate", {0.0, 1.0, -1.5}}}},
                                {"material", {{"color", {0, 1, 0}}, {"unlit", true}}}});
    const Scene parsed = parse(scene.dump());
    const Image off = renderSsr(scene, false);
    const Image on = renderSsr(scene, true);
    // The mirror's pixels: those whose camera ray meets its plane (z = 0) inside it, shrunk by
    // 0.05 so that edge pixels are left out.
    int mirror = 0, worst = 0, floor_changed = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Ray ray = pixelRay(parsed.camera, kW, kH, x, y);
            const glm::vec3 p = ray.origin + (-ray.origin.z / ray.direction.z) * ray.direction;
            if (std::abs(p.x) < 0.75f && std::abs(p.y - 0.45f) < 0.35f) {
                ++mirror;
                worst = std::max(worst, maxDifference(on.at(x, y), off.at(x, y)));
            } else if (ray.direction.y < 0.0f && p.y < 0.0f) {
                floor_changed += on.at(x, y).g > off.at(x, y).g + 8;  // the floor in front shows the board
            }
        }
    std::printf("  wall mirror: %d px, largest difference SSR on/off %d levels; floor: %d px show the board\n",
                mirror, worst, floor_changed);
    ASSERT_GT(mirror, 3000);
    EXPECT_LE(worst, 2);
    EXPECT_GT(floor_changed, 100) << "SSR must be working in this frame";
}

// The pyramid built from a known depth image of odd size: level 0 is the image, and each texel
// above is the minimum of the 2 × 2 below it, with the extra row and column where the level
// below is odd.
TEST(Ssr, HiZPyramidTexelIsTheMinimumOfTheTexelsBelow) {
    sharedRenderer();  // the shared context is current
    constexpr int w = 37, h = 23;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> depth(0.0f, 1.0f);
    std::vector<float> image(std::size_t(w) * h);
    for (float& d : image) d = depth(rng);
    gl::Texture source(GL_TEXTURE_2D);
    source.storage(1, GL_R32F, w, h);
    source.setFilter(GL_NEAREST, GL_NEAREST);
    source.upload(-1, w, h, GL_RED, GL_FLOAT, image.data());
    Programs programs;
    gl::VertexArray empty = gl::VertexArray::create();
    HiZPyramid pyramid;
    pyramid.ensure(w, h);
    pyramid.build(programs, empty.id(), source);
    ASSERT_EQ(pyramid.levels(), 6);  // 37x23, 18x11, 9x5, 4x2, 2x1, 1x1
    std::vector<float> below = pyramid.read(0);
    ASSERT_EQ(below, image);
    int checked = 0;
    for (int level = 1; level < pyramid.levels(); ++level) {
        const int bw = HiZPyramid::levelSize(w, level - 1), bh = HiZPyramid::levelSize(h, level - 1);
        const int lw = HiZPyramid::levelSize(w, level), lh = HiZPyramid::levelSize(h, level);
        const std::vector<float> here = pyramid.read(level);
        for (int y = 0; y < lh; ++y)
            for (int x = 0; x < lw; ++x) {
                // The texels below: 2x, 2x + 1 (and 2x + 2 for the last column over an odd width).
                const int x_end = x == lw - 1 ? bw : std::min(2 * x + 2, bw);
                const int y_end = y == lh - 1 ? bh : std::min(2 * y + 2, bh);
                float m = 1e9f;
                for (int v = 2 * y; v < y_end; ++v)
                    for (int u = 2 * x; u < x_end; ++u) m = std::min(m, below[std::size_t(v) * bw + u]);
                EXPECT_EQ(here[std::size_t(y) * lw + x], m) << "level " << level << " texel " << x << ", " << y;
                ++checked;
            }
        below = here;
    }
    EXPECT_EQ(checked, 18 * 11 + 9 * 5 + 4 * 2 + 2 * 1 + 1);
    EXPECT_EQ(below.front(), *std::min_element(image.begin(), image.end()));
}

}  // namespace
}  // namespace speculum::test
