// The rasterizer against the reference tracer (include/speculum/trace.hpp), scored with the
// project's metrics (include/speculum/compare.hpp): where a technique is exact the two agree,
// and where it approximates, the comparison ranks the switches as the geometry says it must.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "render_fixture.hpp"

namespace speculum::test {
namespace {

using nlohmann::json;

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }
json unlit(glm::vec3 c) { return {{"color", vec(c)}, {"unlit", true}}; }

struct Scored {
    ImageMetrics image, reflection;
};

// Pixels on a geometric edge of the reference (a neighbour more than ΔE 5 away): there MSAA's
// 4 samples and the reference's 16 average different parts of the edge.
std::vector<std::uint8_t> withoutEdges(const Image& reference, std::vector<std::uint8_t> mask) {
    const int w = reference.width, h = reference.height;
    auto lab = [&](int x, int y) {
        const glm::u8vec4 p = reference.at(x, y);
        return srgbToLab(glm::dvec3(p.r, p.g, p.b) / 255.0);
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t& m = mask[std::size_t(y) * w + x];
            if (!m) continue;
            const glm::dvec3 here = lab(x, y);
            for (int dy = -1; dy <= 1 && m; ++dy)
                for (int dx = -1; dx <= 1 && m; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    if (ciede2000(here, lab(nx, ny)) > 5.0) m = 0;
                }
        }
    return mask;
}

struct Comparison {
    Image reference;
    std::vector<std::uint8_t> mask;  // the reflection mask, edges removed
};

enum class Mask {
    ReflectionWithoutEdges,  // at least half the samples depend on a reflection; no geometric edges
    FullyReflecting,         // every sample does: a mirror sphere's pixels without its silhouette
};

// The reference of a scene, traced once, and the pixels to score.
Comparison reference(const Scene& scene, int width, int height, int spp, Mask kind = Mask::ReflectionWithoutEdges) {
    TraceOptions options;
    options.samples_per_pixel = spp;
    const TraceResult traced = traceImage(scene, width, height, options);
    Comparison c;
    c.reference = displayImage(traced.radiance);
    c.mask.resize(traced.reflection.size());
    const float threshold = kind == Mask::FullyReflecting ? 1.0f : 0.5f;
    for (std::size_t i = 0; i < c.mask.size(); ++i) c.mask[i] = traced.reflection[i] >= threshold;
    if (kind == Mask::ReflectionWithoutEdges) c.mask = withoutEdges(c.reference, c.mask);
    return c;
}

Scored score(const Comparison& c, const Scene& variant) {
    const Image raster = render(variant, c.reference.width, c.reference.height);
    return {compareImages(c.reference, raster), compareImages(c.reference, raster, c.mask)};
}

void print(const char* what, const Scored& s) {
    std::printf("  %-28s image: PSNR %6.2f dB, mean dE %5.2f, >JND %5.2f %% | reflection (%lld px): PSNR %6.2f dB, "
                "mean dE %5.2f, >JND %5.2f %%\n",
                what, s.image.psnr, s.image.delta_e_mean, 100.0 * s.image.over_jnd, s.reflection.pixels,
                s.reflection.psnr, s.reflection.delta_e_mean, 100.0 * s.reflection.over_jnd);
}

json baseScene(glm::vec3 eye, glm::vec3 target) {
    return {{"camera", {{"position", vec(eye)}, {"target", vec(target)}, {"fov_y", 50}}},
            {"environment", {{"color", {0.1, 0.1, 0.12}}}},
            {"lights", json::array()},
            {"objects", json::array()}};
}

json sphere(const std::string& name, glm::vec3 at, float radius, const json& material) {
    return {{"name", name}, {"shape", "sphere"}, {"radius", radius}, {"transform", {{"translate", vec(at)}}},
            {"material", material}};
}

json mirrorQuad(const std::string& name, glm::vec3 at, glm::vec3 rotate, glm::vec2 size, float reflectivity,
                bool two_sided = false) {
    return {{"name", name}, {"shape", "quad"}, {"size", {size.x, size.y}},
            {"transform", {{"translate", vec(at)}, {"rotate", vec(rotate)}}},
            {"material", unlit({0.05f, 0.05f, 0.3f})},
            {"mirror", {{"reflectivity", reflectivity}, {"two_sided", two_sided}}}};
}

// The planar-mirror test scenes (tests/render/planar_mirror_test.cpp's, lit and unlit), where a
// stencil mirror at roughness 0 is exact to its depth.
std::vector<std::pair<std::string, json>> planarScenes() {
    std::vector<std::pair<std::string, json>> scenes;
    {
        json s = baseScene({0, 0, 4}, {0, 0, 0});
        s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {10, 30, 0}, {2, 2}, 0.5f));
        s["objects"].push_back(sphere("ball", {0.6f, 0.3f, 0.8f}, 0.12f, unlit({1, 0, 0})));
        scenes.emplace_back("tilted mirror", s);
    }
    {
        json s = baseScene({1.8f, 0.3f, 2.5f}, {-2, 0, 0});
        s["objects"].push_back(mirrorQuad("left", {-2, 0, 0}, {0, 90, 0}, {6, 3}, 0.8f));
        s["objects"].push_back(mirrorQuad("right", {2, 0, 0}, {0, -90, 0}, {6, 3}, 0.8f));
        s["objects"].push_back(sphere("ball", {0.5f, 0, 0}, 0.25f, unlit({0.9f, 0.3f, 0.1f})));
        s["render"] = {{"max_depth", 3}};
        scenes.emplace_back("facing mirrors, 3 levels", s);
    }
    {
        json s = baseScene({0.2f, 0.1f, -4}, {0, 0, 0});
        s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {0, 0, 0}, {3, 3}, 0.5f, true));
        s["objects"].push_back(sphere("front_ball", {0.3f, 0.3f, 1.0f}, 0.2f, unlit({1, 0, 0})));
        s["objects"].push_back(sphere("back_ball", {-0.4f, -0.2f, -1.2f}, 0.2f, unlit({0, 1, 0})));
        scenes.emplace_back("two-sided mirror from behind", s);
    }
    {
        // Lit: a glossy ball over a black floor mirror, under a point light. One level and a
        // black environment: the ball's own environment term then sees black in both (it has
        // no probe in the raster; the mirror at the last level is its black base material), and
        // only the mirror reflects, the ball lit by the light mirrored into the mirror world.
        json s = baseScene({0, 1.5f, 4}, {0, 0.3f, 0});
        s["environment"]["color"] = {0, 0, 0};
        s["render"] = {{"max_depth", 1}};
        s["lights"].push_back({{"type", "point"}, {"position", {1, 3, 2}}, {"intensity", 12}});
        json floor = mirrorQuad("floor", {0, 0, 0}, {-90, 0, 0}, {4, 4}, 0.9f);
        floor["material"] = unlit({0, 0, 0});
        s["objects"].push_back(floor);
        s["objects"].push_back(sphere("ball", {-0.3f, 0.6f, 0}, 0.6f, {{"color", {0.8, 0.3, 0.2}}, {"roughness", 0.3}}));
        scenes.emplace_back("lit ball over a floor mirror", s);
    }
    return scenes;
}

TEST(GroundTruth, StencilMirrorsAgreeWithTheReferenceInTheReflectionMask) {
    constexpr int kW = 200, kH = 150;
    for (const auto& [name, json_scene] : planarScenes()) {
        const Scene scene = parse(json_scene.dump());
        const Comparison c = reference(scene, kW, kH, 16);
        const Scored s = score(c, scene);
        print(name.c_str(), s);
        ASSERT_GT(s.reflection.pixels, 500) << name << ": the mirror must fill part of the image";
        EXPECT_GE(s.reflection.psnr, 40.0) << name;
        EXPECT_LE(s.reflection.over_jnd, 0.005) << name;
    }
}

// A closed room of six unlit walls, each its own colour, 2·half wide, and a perfect mirror sphere
// (white metal, roughness 0) with a probe at its centre, seen from `eye_offset` away.
struct Room {
    float half = 12.0f;
    float radius = 0.3f;
    glm::vec3 eye_offset{0.15f, 0.25f, 0.85f};
};
json probeRoom(glm::vec3 sphere_at, bool box_projection, Room room = {}) {
    const float kRoomHalf = room.half;
    json s = baseScene(sphere_at + room.eye_offset, sphere_at);
    s["environment"]["color"] = {0, 0, 0};
    const struct {
        const char* name;
        glm::vec3 at, rotate, color;
    } walls[] = {{"floor", {0, -1, 0}, {-90, 0, 0}, {0.55f, 0.45f, 0.35f}},
                 {"ceiling", {0, 1, 0}, {90, 0, 0}, {0.9f, 0.9f, 0.85f}},
                 {"back", {0, 0, -1}, {0, 0, 0}, {0.2f, 0.35f, 0.8f}},
                 {"front", {0, 0, 1}, {0, 180, 0}, {0.9f, 0.8f, 0.2f}},
                 {"left", {-1, 0, 0}, {0, 90, 0}, {0.8f, 0.2f, 0.15f}},
                 {"right", {1, 0, 0}, {0, -90, 0}, {0.2f, 0.7f, 0.3f}}};
    for (const auto& w : walls)
        s["objects"].push_back({{"name", w.name}, {"shape", "quad"}, {"size", {2 * kRoomHalf, 2 * kRoomHalf}},
                                {"transform", {{"translate", vec(kRoomHalf * w.at)}, {"rotate", vec(w.rotate)}}},
                                {"material", unlit(w.color)}});
    json ball = sphere("ball", sphere_at, room.radius, {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0}});
    ball["probe"] = {{"resolution", 256}, {"near", 0.05}, {"far", 50}};
    if (box_projection)
        ball["probe"]["box_projection"] = {{"min", vec(glm::vec3(-kRoomHalf))}, {"max", vec(glm::vec3(kRoomHalf))}};
    s["objects"].push_back(ball);
    return s;
}

TEST(GroundTruth, ProbeAtTheCentreOfAnUnlitRoomMatchesTheReferenceOnTheSphere) {
    // Large enough that the reflected wall edges, which the raster shades once per pixel (MSAA
    // samples coverage, not shading) and the reference 16 times, are thin against the sphere.
    constexpr int kW = 512, kH = 384;
    // The room 24 units wide: the sphere is nearly a point in it, so a probe at its centre sees
    // (almost) what each of its points does.
    const Scene scene = parse(probeRoom({0, 0, 0}, false).dump());
    // The sphere's pixels: those whose every sample hits it (its silhouette is MSAA's business).
    const ImageMetrics m = score(reference(scene, kW, kH, 16, Mask::FullyReflecting), scene).reflection;
    std::printf("  sphere: %lld px, mean dE %.2f, within JND %.2f %%\n", m.pixels, m.delta_e_mean,
                100.0 * (1.0 - m.over_jnd));
    ASSERT_GT(m.pixels, 2000) << "the sphere must fill a good part of the image";
    EXPECT_GE(1.0 - m.over_jnd, 0.97);
}

TEST(GroundTruth, ComparisonRanksProbeParallaxAndItsCorrection) {
    // A probe's map is right only at the probe: the sphere's own points see the walls from up to
    // a radius away, an error that grows as the walls come closer (off the room's centre). Box
    // projection corrects the lookups against the room's walls, which are exactly the box.
    constexpr int kW = 200, kH = 150;
    const Room small{3.0f, 0.5f, {0.15f, 0.2f, 1.0f}};
    const glm::vec3 off_centre{0.4f, -0.3f, 1.8f};  // towards the wall the visible side reflects
    const Scene centred = parse(probeRoom({0, 0, 0}, false, small).dump());
    const Scene moved = parse(probeRoom(off_centre, false, small).dump());
    const Scene corrected = parse(probeRoom(off_centre, true, small).dump());
    const Scored at_centre = score(reference(centred, kW, kH, 16, Mask::FullyReflecting), centred);
    // One reference for both: box projection changes only the raster.
    const Comparison moved_reference = reference(moved, kW, kH, 16, Mask::FullyReflecting);
    const Scored off = score(moved_reference, moved);
    const Scored boxed = score(moved_reference, corrected);
    print("probe at the centre", at_centre);
    print("probe off the centre", off);
    print("off, box projection", boxed);
    EXPECT_LT(at_centre.reflection.delta_e_mean, off.reflection.delta_e_mean);
    EXPECT_LT(boxed.reflection.delta_e_mean, off.reflection.delta_e_mean);
    EXPECT_GT(boxed.reflection.psnr, off.reflection.psnr);
}

TEST(GroundTruth, ComparisonRanksEveryPlanarSwitchBelowAllOn) {
    // A floor mirror smaller than the view (the stencil matters), a ball below it (the clip
    // plane matters) and lit one-sided boxes above it, whose faces differ (the winding matters).
    constexpr int kW = 200, kH = 150;
    json s = baseScene({0, 1.6f, 3.6f}, {0, 0.2f, 0});
    s["lights"].push_back({{"type", "point"}, {"position", {1.5, 3, 2}}, {"intensity", 12}});
    s["objects"].push_back(mirrorQuad("floor", {0, 0, 0}, {-90, 0, 0}, {2.4f, 2.0f}, 0.8f));
    s["objects"].push_back({{"name", "box"}, {"shape", "box"}, {"size", {0.5, 0.5, 0.5}},
                            {"transform", {{"translate", {-0.5, 0.4, 0}}, {"rotate", {0, 30, 0}}}},
                            {"material", {{"color", {0.9, 0.7, 0.1}}, {"roughness", 0.7}}}});
    s["objects"].push_back({{"name", "box2"}, {"shape", "box"}, {"size", {0.4, 0.8, 0.4}},
                            {"transform", {{"translate", {0.6, 0.5, -0.2}}, {"rotate", {0, -20, 0}}}},
                            {"material", {{"color", {0.1, 0.7, 0.3}}, {"roughness", 0.7}}}});
    s["objects"].push_back(sphere("below", {0.1f, -0.6f, 0.2f}, 0.35f, unlit({0.9f, 0.1f, 0.6f})));
    const Scene scene = parse(s.dump());
    const Comparison c = reference(scene, kW, kH, 16);
    const Scored all_on = score(c, scene);
    print("all on", all_on);
    for (const char* set : {"render.stencil=false", "render.clip_plane=false", "render.flip_winding=false"}) {
        const Scored off = score(c, parse(s.dump(), {set}));
        print(set, off);
        EXPECT_LT(off.image.psnr, all_on.image.psnr) << set;
        EXPECT_GT(off.image.delta_e_mean, all_on.image.delta_e_mean) << set;
    }
}

TEST(GroundTruth, PrefilteredGlossyMetalStaysNearTheTrueIntegral) {
    // A rough gold sphere under the HDR panorama: the raster's split-sum lookup (one prefiltered
    // level, roughness-aware Schlick instead of the BRDF's integral) against the reference's GGX
    // importance-sampled integral of the same panorama.
    constexpr int kW = 160, kH = 120;
    json s = baseScene({0, 0, 3}, {0, 0, 0});
    s["environment"] = {{"equirect", "environments/venice_sunset_1k.hdr"}};
    s["objects"].push_back(sphere("ball", {0, 0, 0}, 1.0f,
                                  {{"color", {1.0, 0.77, 0.34}}, {"metallic", 1}, {"roughness", 0.5}}));
    const Scene scene = parse(s.dump());
    TraceOptions options;
    options.samples_per_pixel = 64;
    const TraceResult traced = traceImage(scene, kW, kH, options);
    const Image ref = displayImage(traced.radiance);
    std::vector<std::uint8_t> on_sphere(traced.reflection.size());
    for (std::size_t i = 0; i < on_sphere.size(); ++i) on_sphere[i] = traced.reflection[i] >= 0.5f;
    const ImageMetrics rough = compareImages(ref, render(scene, kW, kH), on_sphere);
    std::printf("  roughness 0.5 gold: %lld px, mean dE %.2f, p99 %.2f\n", rough.pixels, rough.delta_e_mean,
                rough.delta_e_p99);
    ASSERT_GT(rough.pixels, 3000);
    // Measured on llvmpipe: 8.9. The raster's split sum weights the prefiltered radiance by the
    // roughness-aware Schlick term alone, without the BRDF's single-scattering energy loss: at
    // roughness 0.5 this BRDF reflects about 80 % of a uniform environment at normal incidence
    // (Karis 2013's DFG table; 54 % at 0.8), so the raster is some 25 % too bright on this gold,
    // ΔE 6 to 9 in its tones. The reference's 64 samples add ΔE 1 to 2 of noise. A bound of 11
    // leaves room for drivers and fails on errors of weight or orientation, which move the mean
    // by far more (the material at roughness 0.8: 20).
    EXPECT_LT(rough.delta_e_mean, 11.0);
    // The level: sampling the sharp level instead of the prefiltered one moves the mean only to
    // 10.1 (the energy error dominates it), but shows the panorama's detail the integral blurs
    // away, and the 99th percentile jumps from 29 (measured) to 48. A bound of 35.
    EXPECT_LT(rough.delta_e_p99, 35.0);

    // At roughness 0 the lookup is exact but for the cube map's resolution (256 a face from a
    // 1024-wide panorama): measured 1.8.
    const Scene sharp = parse(s.dump(), {"objects.ball.material.roughness=0"});
    const TraceResult sharp_traced = traceImage(sharp, kW, kH, options);
    const ImageMetrics mirror =
        compareImages(displayImage(sharp_traced.radiance), render(sharp, kW, kH), on_sphere);
    std::printf("  roughness 0 gold: mean dE %.2f, p99 %.2f\n", mirror.delta_e_mean, mirror.delta_e_p99);
    EXPECT_LT(mirror.delta_e_mean, 3.0);
}

TEST(GroundTruth, DistanceDrivenBlurOfARoughFloorBeatsAUniformBlurOfTheSameAverage) {
    // A black floor mirror reflecting everything, with unlit things at several heights over it:
    // a ball resting on it, a tall board, a ball high up. The truth blurs each by its height.
    constexpr int kW = 240, kH = 160;
    json s = {{"camera", {{"position", {0, 1.1, 3.2}}, {"target", {0, 0.3, 0}}, {"fov_y", 50}}},
              {"environment", {{"color", {0.05, 0.05, 0.08}}}},
              {"lights", json::array()},
              {"render", {{"msaa", 4}}},
              {"objects", json::array()}};
    auto add = [&](json o) { s["objects"].push_back(std::move(o)); };
    add({{"name", "floor"}, {"shape", "quad"}, {"size", {8, 8}}, {"transform", {{"rotate", {-90, 0, 0}}}},
         {"material", unlit({0, 0, 0})},
         {"mirror", {{"reflectivity", 1.0}, {"method", "texture"}, {"roughness", 0.2}}}});
    add({{"name", "low"}, {"shape", "sphere"}, {"radius", 0.25}, {"transform", {{"translate", {-0.8, 0.25, 0.3}}}},
         {"material", unlit({0.9, 0.2, 0.1})}});
    add({{"name", "board"}, {"shape", "box"}, {"size", {0.6, 1.4, 0.05}}, {"transform", {{"translate", {0.2, 0.7, -0.4}}}},
         {"material", unlit({0.9, 0.9, 0.8})}});
    add({{"name", "high"}, {"shape", "sphere"}, {"radius", 0.2}, {"transform", {{"translate", {1.0, 0.9, 0.2}}}},
         {"material", unlit({0.2, 0.4, 0.9})}});
    for (float roughness : {0.1f, 0.25f, 0.4f}) {
        const std::string r = "objects.floor.mirror.roughness=" + std::to_string(roughness);
        const Scene scene = parse(s.dump(), {r});
        const Comparison c = reference(scene, kW, kH, 128);
        const Scored distance = score(c, scene);
        const Scored uniform = score(c, parse(s.dump(), {r, "objects.floor.mirror.blur=\"uniform\""}));
        std::printf("  roughness %.2f\n", roughness);
        print("distance-driven blur", distance);
        print("uniform blur, same mean", uniform);
        ASSERT_GT(distance.reflection.pixels, 3000);
        EXPECT_LT(distance.reflection.delta_e_mean, uniform.reflection.delta_e_mean) << "roughness " << roughness;
    }
}

}  // namespace
TEST(GroundTruth, SsrWithItsFallbackBeatsTheProbeAloneAndThePlanarMirrorBeatsBoth) {
    // A perfectly smooth metal floor (F = 1: it reflects exactly what the reference's one bounce
    // sees) with its probe at its own centre, and unlit things standing on it. The probe is right
    // only at that point: everywhere else its lookups are off by the parallax (the board and the
    // boxes fill the probe's lower hemisphere far too large). SSR finds what is on screen where
    // it is; the probe answers the rest. A planar mirror is exact wherever it is, so it must
    // score best.
    constexpr int kW = 240, kH = 160;
    json s = {{"camera", {{"position", {0, 1.4, 4.2}}, {"target", {0, 0.5, 0}}, {"fov_y", 50}}},
              {"environment", {{"color", {0.1, 0.1, 0.12}}}},
              {"lights", json::array()},
              {"render", {{"max_depth", 1}}},
              {"objects", json::array()}};
    auto add = [&](json o) { s["objects"].push_back(std::move(o)); };
    auto box = [&](const std::string& name, glm::vec3 at, glm::vec3 size, glm::vec3 color) {
        add({{"name", name}, {"shape", "box"}, {"size", vec(size)}, {"transform", {{"translate", vec(at)}}},
             {"material", unlit(color)}});
    };
    add({{"name", "floor"}, {"shape", "quad"}, {"size", {8, 8}}, {"transform", {{"rotate", {-90, 0, 0}}}},
         {"material", {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0}}},
         {"probe", {{"resolution", 128}}}});
    box("back_wall", {0, 1.5f, -3}, {8, 3, 0.1f}, {0.55f, 0.5f, 0.45f});
    box("left_wall", {-3, 1.5f, 0}, {0.1f, 3, 6}, {0.2f, 0.3f, 0.5f});
    box("board", {0.8f, 0.7f, -1.2f}, {1.0f, 1.4f, 0.06f}, {0.1f, 0.3f, 0.8f});
    box("block", {-0.9f, 0.3f, 0.4f}, {0.6f, 0.6f, 0.6f}, {0.1f, 0.6f, 0.2f});
    add(sphere("ball", {0.3f, 0.35f, 0.9f}, 0.35f, unlit({0.85f, 0.1f, 0.08f})));
    const Scene probe_only = parse(s.dump());
    const Comparison c = reference(probe_only, kW, kH, 16);
    const Scored probe = score(c, probe_only);
    const Scored ssr = score(c, parse(s.dump(), {"render.ssr=true"}));
    // The same floor as a stencil mirror reflecting everything: the same image in the reference.
    const Scored planar = score(c, parse(s.dump(), {"objects.floor.mirror={\"reflectivity\": 1}"}));
    print("probe alone", probe);
    print("SSR + probe", ssr);
    print("planar mirror", planar);
    ASSERT_GT(ssr.reflection.pixels, 5000) << "the floor must fill a good part of the image";
    EXPECT_LT(ssr.reflection.delta_e_mean, probe.reflection.delta_e_mean);
    EXPECT_GT(ssr.reflection.psnr, probe.reflection.psnr);
    EXPECT_LT(planar.reflection.delta_e_mean, ssr.reflection.delta_e_mean);
    EXPECT_GT(planar.reflection.psnr, ssr.reflection.psnr);
}

}  // namespace speculum::test
