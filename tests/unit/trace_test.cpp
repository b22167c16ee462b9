// The reference tracer (speculum::traceImage), checked against numbers computed here from the
// geometry and the formulas: where a sphere and its mirror image land, how many nested images two
// facing mirrors give, white-furnace values of perfect and rough metal, exact display of unlit
// colours and the background, determinism whatever the threads, and OpenEXR round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "speculum/error.hpp"
#include "speculum/image.hpp"
#include "speculum/scene_loader.hpp"
#include "speculum/shapes.hpp"
#include "speculum/trace.hpp"
#include "trace/environment.hpp"
#include "test_dir.hpp"
#include "trace/shading.hpp"

namespace speculum {
namespace {

using nlohmann::json;

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }
json unlit(glm::vec3 c) { return {{"color", vec(c)}, {"unlit", true}}; }

json baseScene(glm::vec3 eye, glm::vec3 target, glm::vec3 background = {0, 0, 0}) {
    return {{"camera", {{"position", vec(eye)}, {"target", vec(target)}, {"fov_y", 50}, {"near", 0.1}, {"far", 100}}},
            {"environment", {{"color", vec(background)}}},
            {"lights", json::array()},
            {"objects", json::array()}};
}

json sphere(const std::string& name, glm::vec3 at, float radius, const json& material) {
    return {{"name", name}, {"shape", "sphere"}, {"radius", radius},
            {"transform", {{"translate", vec(at)}}}, {"material", material}};
}

json mirrorQuad(const std::string& name, glm::vec3 at, glm::vec3 rotate, glm::vec2 size, float reflectivity,
                glm::vec3 surface) {
    return {{"name", name}, {"shape", "quad"}, {"size", {size.x, size.y}},
            {"transform", {{"translate", vec(at)}, {"rotate", vec(rotate)}}},
            {"material", unlit(surface)},
            {"mirror", {{"reflectivity", reflectivity}}}};
}

Scene parse(const json& scene, const std::vector<std::string>& overrides = {}) {
    return parseScene(scene.dump(), "trace_test", ".", overrides);
}

// Where a world point lands in an image with row 0 at the top, in pixel units (pixel (i, j)
// covers [i, i+1] × [j, j+1]): the camera's lookAt and perspective, computed here.
glm::vec2 projectToImage(const Camera& c, int w, int h, glm::vec3 p) {
    const glm::mat4 view = glm::lookAt(c.position, c.target, c.up);
    const glm::mat4 proj = glm::perspective(glm::radians(c.fov_y_deg), float(w) / float(h), c.near, c.far);
    const glm::vec3 window = glm::project(p, view, proj, glm::vec4(0, 0, w, h));
    return {window.x, float(h) - window.y};
}

glm::vec3 reflectPoint(glm::vec3 p, const Plane& plane) { return p - 2.0f * plane.signedDistance(p) * plane.normal; }

// The centroid of the pixels within `radius` of `around` that `select` accepts, and their count.
template <typename Select>
std::pair<glm::vec2, int> centroid(const Image& img, glm::vec2 around, float radius, Select select) {
    glm::vec2 sum(0.0f);
    int count = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const glm::vec2 centre{x + 0.5f, y + 0.5f};
            if (glm::distance(centre, around) > radius || !select(img.at(x, y))) continue;
            sum += centre;
            ++count;
        }
    return {count ? sum / float(count) : glm::vec2(-1e6f), count};
}

TraceOptions samples(int spp, int threads = 0, std::uint64_t seed = 0) {
    TraceOptions o;
    o.samples_per_pixel = spp;
    o.threads = threads;
    o.seed = seed;
    return o;
}

// directLight and ggxSampleWeight fold mesh.frag's formulas for speed (cancelled factors, h never
// formed): over random geometry they must equal the textbook forms they were derived from,
// D G F / (4 (n·v)(n·l)) + (1 − F)(1 − m) base / π for a light, and F(v·h) G(l, v) / G1(v) with
// Smith-Schlick G at k = α / 2 and the exact G1 for a visible-normal sample.
TEST(Trace, TheFoldedShadingTermsEqualTheTextbookFormulas) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), positive(0.0f, 1.0f);
    const auto direction = [&] {
        glm::vec3 d;
        do d = {unit(random), unit(random), unit(random)};
        while (glm::dot(d, d) < 1e-3f || glm::dot(d, d) > 1.0f);
        return glm::normalize(d);
    };
    int compared = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 n = direction(), v = direction(), l = direction();
        const float nv = glm::dot(n, v), nl = glm::dot(n, l);
        if (nv < 0.05f || nl < 0.05f) continue;  // both above the surface, away from the horizon
        const float roughness = 0.05f + 0.95f * positive(random), metallic = positive(random);
        const glm::vec3 base{positive(random), positive(random), positive(random)};
        const trace::SurfaceTerms terms(n, v, base, metallic, roughness);
        const glm::vec3 h = glm::normalize(l + v);
        const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base, metallic);
        const glm::vec3 f = trace::fresnelSchlick(f0, glm::dot(h, v));
        const float alpha = roughness * roughness, k_light = (roughness + 1.0f) * (roughness + 1.0f) / 8.0f;
        const glm::vec3 textbook_light =
            (trace::distributionGgx(glm::dot(n, h), alpha) * trace::geometrySmithK(nv, nl, k_light) * f / (4.0f * nv * nl) +
             (1.0f - f) * (1.0f - metallic) * base / trace::kPi) * nl;
        const glm::vec3 folded_light = trace::directLight(terms, l, /*falloff=*/1.0f, glm::vec3(1.0f));
        const glm::vec3 textbook_sample =
            f * (trace::geometrySmithK(nv, nl, alpha / 2.0f) / trace::smithG1Ggx(nv, alpha));
        const glm::vec3 folded_sample = trace::ggxSampleWeight(n, v, h, l, f0, glm::vec3(1.0f), alpha);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(folded_light[c], textbook_light[c], 1e-4f + 1e-4f * textbook_light[c]) << "light, case " << i;
            EXPECT_NEAR(folded_sample[c], textbook_sample[c], 1e-5f + 1e-4f * textbook_sample[c]) << "sample, case " << i;
        }
        ++compared;
    }
    EXPECT_GT(compared, 300);
}

TEST(Trace, SphereAppearsAtItsCentreAndAtItsMirroredCentre) {
    constexpr int kW = 200, kH = 150;
    json s = baseScene({0, 0, 4}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {10, 30, 0}, {2, 2}, 0.5f, {0, 0, 1}));
    const glm::vec3 centre{0.6f, 0.3f, 0.8f};
    s["objects"].push_back(sphere("ball", centre, 0.12f, unlit({1, 0, 0})));
    const Scene scene = parse(s);
    const Image img = displayImage(traceImage(scene, kW, kH, samples(16)).radiance);

    const glm::vec2 direct = projectToImage(scene.camera, kW, kH, centre);
    const glm::vec2 mirrored =
        projectToImage(scene.camera, kW, kH, reflectPoint(centre, scene.find("mirror")->worldMirrorPlane()));
    ASSERT_GT(glm::distance(direct, mirrored), 20.0f) << "the test needs the two images apart";
    // Red over black or the blue mirror (neither has red): pixels at least half covered count.
    // In the mirror the red is halved by the blend.
    const auto [seen, n_seen] = centroid(img, direct, 12.0f, [](glm::u8vec4 p) { return p.r > 128; });
    const auto [image, n_image] = centroid(img, mirrored, 12.0f, [](glm::u8vec4 p) { return p.r > 64; });
    EXPECT_GT(n_seen, 30);
    EXPECT_GT(n_image, 20);
    EXPECT_LT(glm::distance(seen, direct), 1.0f) << seen.x << "," << seen.y << " vs " << direct.x << "," << direct.y;
    EXPECT_LT(glm::distance(image, mirrored), 1.0f) << image.x << "," << image.y << " vs " << mirrored.x << ","
                                                    << mirrored.y;
}

TEST(Trace, FacingMirrorsNestExactlyMaxDepthImages) {
    constexpr int kW = 200, kH = 150;
    // Mirrors at x = ±2 facing each other, black surfaces, reflectivity 0.8; a red ball at x = 0.5.
    json s = baseScene({1.8f, 0.3f, 2.5f}, {-2, 0, 0});
    s["objects"].push_back(mirrorQuad("left", {-2, 0, 0}, {0, 90, 0}, {6, 3}, 0.8f, {0, 0, 0}));
    s["objects"].push_back(mirrorQuad("right", {2, 0, 0}, {0, -90, 0}, {6, 3}, 0.8f, {0, 0, 0}));
    const glm::vec3 ball{0.5f, 0, 0};
    s["objects"].push_back(sphere("ball", ball, 0.25f, unlit({1, 0, 0})));
    for (int depth : {1, 3}) {
        const Scene scene = parse(s, {"render.max_depth=" + std::to_string(depth)});
        const Plane left = scene.find("left")->worldMirrorPlane(), right = scene.find("right")->worldMirrorPlane();
        const Image img = displayImage(traceImage(scene, kW, kH, samples(4)).radiance);
        // Image k of the ball: k reflections alternating between the mirrors, the last one in the
        // left mirror (the one the camera looks at): L(ball), L(R(ball)), L(R(L(ball))), ...
        // left_chain ends in L, right_chain in R; each grows from the other.
        glm::vec3 left_chain = ball, right_chain = ball;
        for (int level = 1; level <= 4; ++level) {
            const glm::vec3 next_left = reflectPoint(right_chain, left), next_right = reflectPoint(left_chain, right);
            left_chain = next_left;
            right_chain = next_right;
            const glm::vec2 at = projectToImage(scene.camera, kW, kH, left_chain);
            const glm::u8vec4 px = img.at(int(at.x), int(at.y));
            if (level <= depth) {
                // Linear blend: 0.8^k of the ball's radiance through a black surface.
                const float expected = 255.0f * std::pow(0.8f, float(level));
                EXPECT_GT(px.r, 40) << "max_depth " << depth << ", image " << level << " (expected about "
                                    << expected << " before the display transform)";
                EXPECT_LE(px.g + px.b, 2) << "max_depth " << depth << ", image " << level;
            } else {
                EXPECT_LE(px.r, 2) << "max_depth " << depth << " must not show image " << level;
            }
        }
    }
}

// The images' brightness follows reflectivity^k in linear radiance: the blend is physical.
TEST(Trace, NestedImagesDimByReflectivityInLinearRadiance) {
    constexpr int kW = 200, kH = 150;
    json s = baseScene({1.8f, 0.3f, 2.5f}, {-2, 0, 0});
    s["objects"].push_back(mirrorQuad("left", {-2, 0, 0}, {0, 90, 0}, {6, 3}, 0.8f, {0, 0, 0}));
    s["objects"].push_back(mirrorQuad("right", {2, 0, 0}, {0, -90, 0}, {6, 3}, 0.8f, {0, 0, 0}));
    s["objects"].push_back(sphere("ball", {0.5f, 0, 0}, 0.25f, unlit({1, 0, 0})));
    const Scene scene = parse(s, {"render.max_depth=2"});
    const Plane left = scene.find("left")->worldMirrorPlane(), right = scene.find("right")->worldMirrorPlane();
    const HdrImage hdr = traceImage(scene, kW, kH, samples(1)).radiance;
    const auto radianceAt = [&](glm::vec3 p) {
        const glm::vec2 at = projectToImage(scene.camera, kW, kH, p);
        return hdr.rgb[(std::size_t(at.y) * kW + std::size_t(at.x)) * 3];
    };
    const float ball = radianceAt({0.5f, 0, 0});
    const glm::vec3 first = reflectPoint({0.5f, 0, 0}, left);
    const glm::vec3 second = reflectPoint(reflectPoint({0.5f, 0, 0}, right), left);
    // fromDisplay(1) = the positive root of 2.43x² + 0.59x + 0.14 = 2.51x² + 0.03x.
    const float white = (0.56f + std::sqrt(0.56f * 0.56f + 4.0f * 0.08f * 0.14f)) / (2.0f * 0.08f);
    EXPECT_NEAR(ball, white, 1e-3f * white);
    EXPECT_NEAR(radianceAt(first), 0.8f * white, 1e-3f * white);
    EXPECT_NEAR(radianceAt(second), 0.64f * white, 1e-3f * white);
}

TEST(Trace, PerfectMirrorSphereUnderAUniformEnvironmentShowsTheEnvironment) {
    json s = baseScene({0, 0, 3}, {0, 0, 0}, {0.2f, 0.5f, 0.8f});
    s["objects"].push_back(sphere("ball", {0, 0, 0}, 1.0f, {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0}}));
    const Scene scene = parse(s);
    const Image img = displayImage(traceImage(scene, 48, 32, samples(4)).radiance);
    const glm::ivec3 expected{51, 128, 204};  // 0.2, 0.5, 0.8 of 255, rounded
    int worst = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(img.at(x, y)[c]) - expected[c]));
    EXPECT_LE(worst, 1);
}

// ∫ D G (v = n) / (4 (n·v)(n·l)) (n·l) dl over the hemisphere, F = 1, Smith-Schlick k = α / 2:
// the single-scattering albedo of a white GGX metal seen head-on, by a midpoint rule here.
double ggxAlbedoHeadOn(double roughness) {
    const double alpha = roughness * roughness, a2 = alpha * alpha, k = alpha / 2.0, pi = 3.14159265358979;
    const int n = 2000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double theta = (i + 0.5) / n * (pi / 2.0);
        const double n_dot_l = std::cos(theta);
        const double n_dot_h = std::cos(theta / 2.0);  // h halfway between l and v = n
        const double d = a2 / (pi * std::pow(n_dot_h * n_dot_h * (a2 - 1.0) + 1.0, 2.0));
        const double g = (1.0 / (1.0 - k + k)) * (n_dot_l / (n_dot_l * (1.0 - k) + k));
        sum += d * g / (4.0 * n_dot_l) * n_dot_l * std::sin(theta) * (pi / 2.0 / n) * 2.0 * pi;
    }
    return sum;
}

TEST(Trace, RoughMetalUnderAUniformEnvironmentReturnsItsGgxAlbedo) {
    // A narrow view of the sphere's middle: the middle pixel of an odd size looks at it head-on.
    json s = baseScene({0, 0, 3}, {0, 0, 0}, {0.5f, 0.5f, 0.5f});
    s["camera"]["fov_y"] = 4;
    s["objects"].push_back(sphere("ball", {0, 0, 0}, 1.0f, {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0.5}}));
    constexpr int kW = 5, kH = 5;
    const TraceResult r = traceImage(parse(s), kW, kH, samples(16384));
    const float centre = r.radiance.rgb[(std::size_t(kH / 2) * kW + kW / 2) * 3];
    s["objects"] = json::array();  // the environment's radiance: the background alone
    const float env = traceImage(parse(s), 1, 1, samples(1)).radiance.rgb[0];
    const double albedo = ggxAlbedoHeadOn(0.5);
    ASSERT_GT(albedo, 0.5);
    ASSERT_LT(albedo, 1.0);
    EXPECT_LE(centre, env * 1.01f);
    EXPECT_GT(centre, 0.5f * env);
    EXPECT_NEAR(centre / env, albedo, 0.01) << "albedo by quadrature " << albedo;
    EXPECT_GT(r.reflection[std::size_t(kH / 2) * kW + kW / 2], 0.99f);  // the environment is all it shows
}

// The same albedo seen at an angle, by a midpoint rule over the hemisphere of l (θ, φ), v in the
// xz plane at cos θ_v = n_dot_v: ∫ D(h) G(l, v) / (4 (n·v)(n·l)) (n·l) dl.
double ggxAlbedo(double roughness, double n_dot_v) {
    const double alpha = roughness * roughness, a2 = alpha * alpha, k = alpha / 2.0, pi = 3.14159265358979;
    const glm::dvec3 v{std::sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v};
    const int n_theta = 600, n_phi = 1200;
    const double d_theta = pi / 2.0 / n_theta, d_phi = 2.0 * pi / n_phi;
    double sum = 0.0;
    for (int i = 0; i < n_theta; ++i) {
        const double theta = (i + 0.5) * d_theta;
        for (int j = 0; j < n_phi; ++j) {
            const double phi = (j + 0.5) * d_phi;
            const glm::dvec3 l{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
            const glm::dvec3 h = glm::normalize(l + v);
            const double n_dot_h = h.z, n_dot_l = l.z;
            const double d = a2 / (pi * std::pow(n_dot_h * n_dot_h * (a2 - 1.0) + 1.0, 2.0));
            const double g = (n_dot_v / (n_dot_v * (1.0 - k) + k)) * (n_dot_l / (n_dot_l * (1.0 - k) + k));
            sum += d * g / (4.0 * n_dot_v * n_dot_l) * n_dot_l * std::sin(theta) * d_theta * d_phi;
        }
    }
    return sum;
}

TEST(Trace, RoughMetalSeenAtAnAngleReturnsItsGgxAlbedo) {
    // A white rough metal quad seen at 60° from its normal through a narrow view: every
    // reflected ray leaves the plane for the uniform environment E, so radiance = E · albedo.
    const float theta = glm::radians(60.0f);
    const glm::vec3 at{std::sin(theta) * 2.0f, 0, -std::cos(theta) * 2.0f};
    json s = baseScene({0, 0, 0}, at, {0.5f, 0.5f, 0.5f});
    s["camera"]["fov_y"] = 1;
    s["objects"].push_back({{"name", "plate"}, {"shape", "quad"}, {"size", {2, 2}},
                            {"transform", {{"translate", vec(at)}}},
                            {"material", {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0.5}}}});
    const TraceResult r = traceImage(parse(s), 3, 3, samples(65536));
    const float centre = r.radiance.rgb[(1 * 3 + 1) * 3];
    s["objects"] = json::array();
    const float env = traceImage(parse(s), 1, 1, samples(1)).radiance.rgb[0];
    const double albedo = ggxAlbedo(0.5, 0.5);
    EXPECT_NEAR(ggxAlbedo(0.5, 1.0), ggxAlbedoHeadOn(0.5), 1e-3);  // the two quadratures agree
    EXPECT_NEAR(centre / env, albedo, 0.01) << "albedo by quadrature " << albedo;
}

// The diffuse term reads the environment alone (the shading model has no interreflection): from
// the centre of a closed, double-sided, grey (base b) dielectric box at roughness 0 under a
// uniform environment E, the centre pixel looks head-on at a wall. Its specular ray goes
// straight back and forth between opposite walls, each head-on (f_env = f0 = 0.04), so level k
// shows W_k = 0.04 W_{k+1} + 0.96 b E, and the last level (k = max_depth) reads E for its
// specular: W_D = 0.04 E + 0.96 b E. Diffuse rays into the room would make it much brighter.
TEST(Trace, AClosedDiffuseRoomIsLitByTheEnvironmentAloneWithoutInterreflection) {
    const float b = 0.5f;
    json s = baseScene({0, 0, 0}, {0, 0, -1}, {0.6f, 0.6f, 0.6f});
    s["camera"]["fov_y"] = 1;
    s["objects"].push_back({{"name", "room"}, {"shape", "box"}, {"size", {4, 4, 4}},
                            {"material", {{"color", {b, b, b}}, {"metallic", 0}, {"roughness", 0},
                                          {"double_sided", true}}}});
    const Scene scene = parse(s);
    constexpr int kDepth = 3;
    TraceOptions o = samples(4096);  // deeper levels are under roulette: unbiased, a little noisy
    o.max_depth = kDepth;
    const TraceResult r = traceImage(scene, 3, 3, o);
    const float e = trace::EnvironmentLookup(scene.environment).uniformRadiance().r;
    float w = 0.04f * e + 0.96f * b * e;  // W_D
    for (int k = kDepth - 1; k >= 0; --k) w = 0.04f * w + 0.96f * b * e;
    const float centre = r.radiance.rgb[(1 * 3 + 1) * 3];
    EXPECT_NEAR(centre, w, 5e-4f * w) << "environment radiance " << e;
    // Sanity of the hand value: about b·E, far below the white-furnace E of b / (1 − b) bounces.
    EXPECT_LT(w, 0.55f * e);
}

// The mask counts reflections, not the diffuse environment term: a white diffuse sphere lit by a
// bright light from the camera under a dim uniform environment has a large diffuse environment
// term (~20 % of its radiance) and a specular one under 1 %: not a reflection. The same sphere
// as a polished metal without the light is one.
TEST(Trace, TheReflectionMaskIgnoresTheDiffuseEnvironmentTerm) {
    json s = baseScene({0, 0, 3}, {0, 0, 0}, {0.4f, 0.4f, 0.4f});
    s["camera"]["fov_y"] = 4;
    s["lights"].push_back({{"type", "directional"}, {"direction", {0, 0, -1}}, {"intensity", 1.5}});
    s["objects"].push_back(sphere("ball", {0, 0, 0}, 1.0f, {{"color", {1, 1, 1}}, {"metallic", 0}, {"roughness", 1}}));
    constexpr int kW = 5, kH = 5;
    const std::size_t centre = std::size_t(kH / 2) * kW + kW / 2;
    EXPECT_EQ(traceImage(parse(s), kW, kH, samples(64)).reflection[centre], 0.0f);
    s["lights"] = json::array();
    s["objects"][0]["material"] = {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0.2}};
    EXPECT_EQ(traceImage(parse(s), kW, kH, samples(64)).reflection[centre], 1.0f);
}

TEST(Trace, BackgroundAndUnlitColoursDisplayExactlyAsGiven) {
    const glm::vec3 background{51 / 255.0f, 102 / 255.0f, 153 / 255.0f};
    const glm::vec3 colour{230 / 255.0f, 77 / 255.0f, 26 / 255.0f};
    json s = baseScene({0, 0, 3}, {0, 0, 0}, background);
    s["objects"].push_back(sphere("ball", {0, 0, 0}, 0.5f, unlit(colour)));
    const Image img = displayImage(traceImage(parse(s), 64, 48, samples(4)).radiance);
    EXPECT_EQ(img.at(0, 0), glm::u8vec4(51, 102, 153, 255));
    EXPECT_EQ(img.at(63, 47), glm::u8vec4(51, 102, 153, 255));
    EXPECT_EQ(img.at(32, 24), glm::u8vec4(230, 77, 26, 255));
}

TEST(Trace, BackFacesOfSingleSidedSurfacesAreInvisible) {
    // A quad facing away from the camera (its front is +z rotated to −z): culled unless double-sided.
    json s = baseScene({0, 0, 3}, {0, 0, 0});
    json quad = {{"name", "card"}, {"shape", "quad"}, {"size", {2, 2}},
                 {"transform", {{"rotate", {0, 180, 0}}}}, {"material", unlit({1, 1, 1})}};
    s["objects"].push_back(quad);
    EXPECT_EQ(displayImage(traceImage(parse(s), 16, 16, samples(1)).radiance).at(8, 8), glm::u8vec4(0, 0, 0, 255));
    s["objects"][0]["material"]["double_sided"] = true;
    EXPECT_EQ(displayImage(traceImage(parse(s), 16, 16, samples(1)).radiance).at(8, 8), glm::u8vec4(255, 255, 255, 255));
}

// The OpenGL specification's face selection (4.5 core, table 8.19) read backwards, as
// common.glsl's cubeFaceDirection does: the lookup must land on the face and texel it came from.
glm::vec3 glCubeFaceDirection(int face, glm::vec2 st) {
    const glm::vec2 c = 2.0f * st - 1.0f;
    switch (face) {
        case 0: return {1.0f, -c.y, -c.x};
        case 1: return {-1.0f, -c.y, c.x};
        case 2: return {c.x, 1.0f, c.y};
        case 3: return {c.x, -1.0f, -c.y};
        case 4: return {c.x, -c.y, 1.0f};
        default: return {-c.x, -c.y, -1.0f};
    }
}

TEST(Trace, NegativeScaleKeepsTheFrontFaceVisible) {
    // x mirrored (det < 0): the world-space winding flips, but the face whose object-space front
    // looks at the camera is drawn by the rasterizer (it turns its front face to clockwise).
    json s = baseScene({0, 0, 3}, {0, 0, 0});
    s["objects"].push_back({{"name", "card"}, {"shape", "quad"}, {"size", {2, 2}},
                            {"transform", {{"scale", {-1, 1, 1}}}}, {"material", unlit({1, 1, 1})}});
    EXPECT_EQ(displayImage(traceImage(parse(s), 16, 16, samples(1)).radiance).at(8, 8), glm::u8vec4(255, 255, 255, 255));
    s["objects"][0]["transform"]["rotate"] = {0, 180, 0};  // now its back faces the camera
    EXPECT_EQ(displayImage(traceImage(parse(s), 16, 16, samples(1)).radiance).at(8, 8), glm::u8vec4(0, 0, 0, 255));
}

TEST(Trace, CubeFaceLookupInvertsTheGlFaceTable) {
    for (int face = 0; face < 6; ++face)
        for (glm::vec2 st : {glm::vec2(0.5f), glm::vec2(0.1f, 0.8f), glm::vec2(0.9f, 0.3f), glm::vec2(0.02f, 0.97f)}) {
            glm::vec2 back;
            EXPECT_EQ(trace::cubeFace(glm::normalize(glCubeFaceDirection(face, st)) * 3.0f, back), face);
            EXPECT_NEAR(back.x, st.x, 1e-5f) << "face " << face;
            EXPECT_NEAR(back.y, st.y, 1e-5f) << "face " << face;
        }
}

TEST(Trace, EquirectBackgroundReadsThePanoramaWhereCubeConvertDoes) {
    // Each texel holds its own (u, v) centre, so a bilinear lookup returns the uv it was asked
    // for. cube_convert.frag: u = 0.5 + atan(x, −z) / 2π, v = acos(y) / π.
    Scene scene;
    scene.environment.kind = EnvironmentKind::Equirect;
    HdrImage& pano = scene.environment.equirect;
    pano.width = 16;
    pano.height = 8;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 16; ++i) pano.rgb.insert(pano.rgb.end(), {(i + 0.5f) / 16.0f, (j + 0.5f) / 8.0f, 0.0f});
    const trace::EnvironmentLookup env(scene.environment);
    EXPECT_NEAR(env.radiance({0, 0, -1}).r, 0.5f, 1e-5f);   // −z: the centre column
    EXPECT_NEAR(env.radiance({1, 0, 0}).r, 0.75f, 1e-5f);   // +x: a quarter turn on
    EXPECT_NEAR(env.radiance({0, 0.38268343f, -0.9238795f}).g, 0.375f, 1e-5f);  // 22.5° up: v = 3/8
    // Looking along −z through an odd image's middle pixel: the panorama's centre.
    scene.camera.position = {0, 0, 0};
    scene.camera.target = {0, 0, -1};
    const HdrImage img = traceImage(scene, 9, 9, samples(16)).radiance;
    EXPECT_NEAR(img.rgb[(4 * 9 + 4) * 3], 0.5f, 2e-3f);
    EXPECT_NEAR(img.rgb[(4 * 9 + 4) * 3 + 1], 0.5f, 2e-3f);
    // The top row looks up: v below a half.
    EXPECT_LT(img.rgb[(0 * 9 + 4) * 3 + 1], 0.45f);
}

TEST(Trace, BaseColourTexturesAreSrgbWithVZeroAtRowZero) {
    // A 2×2 texture, row 0 mid-grey red, row 1 green, on an unlit white quad facing the camera:
    // the quad's v runs up from its bottom edge and v = 0 is row 0 (gpu_scene.cpp uploads rows
    // as they are), so the lower half shows row 0. The sampler decodes sRGB before the shader
    // and the unlit display encodes it again: a texel of 128 displays as 128 (undecoded, it
    // would show as sRGB(128 / 255) = 188).
    Scene scene;
    scene.environment.color = glm::vec3(0.0f);
    scene.camera.position = {0, 0, 3};
    scene.camera.target = {0, 0, 0};
    Image texture;
    texture.width = texture.height = 2;
    texture.rgba = {128, 0, 0, 255, 128, 0, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255};
    scene.textures.push_back(texture);
    // Nearest texels: the display's encoding turns a little of the other row, mixed in by
    // bilinear filtering near black, into some 25 levels.
    TextureSampler nearest;
    nearest.mag_filter = nearest.min_filter = TextureFilter::Nearest;
    scene.samplers.push_back(nearest);
    Material material;
    material.color = glm::vec3(1.0f);
    material.unlit = true;
    material.base_color_texture = 0;
    addObject(scene, "card", makeQuad({2, 2}), material);
    const Image img = displayImage(traceImage(scene, 64, 64, samples(4)).radiance);
    const glm::vec2 lower = projectToImage(scene.camera, 64, 64, {0, -0.5f, 0});
    const glm::vec2 upper = projectToImage(scene.camera, 64, 64, {0, 0.5f, 0});
    // Within 3: the sampling of the 8-bit texture and the display's rounding.
    const auto near = [](glm::u8vec4 got, glm::ivec3 want) {
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(got[c]) - want[c]) > 3) return false;
        return true;
    };
    const glm::u8vec4 low = img.at(int(lower.x), int(lower.y)), high = img.at(int(upper.x), int(upper.y));
    EXPECT_TRUE(near(low, {128, 0, 0})) << int(low.r) << " " << int(low.g) << " " << int(low.b);
    EXPECT_TRUE(near(high, {0, 255, 0})) << int(high.r) << " " << int(high.g) << " " << int(high.b);
}

TEST(Trace, MirrorFresnelAndTwoSidedMeanWhatTheyMeanForTheRasterizer) {
    // A black unlit mirror quad in the z = 0 plane seen at 60° from its normal, the eye's
    // reflected ray reaching only the uniform environment E: radiance = w·E, where w is the
    // reflectivity, or Schlick's w + (1 − w)(1 − cos θ)⁵ with fresnel (mesh.frag).
    const glm::vec3 background{0.6f, 0.6f, 0.6f};
    const glm::vec3 eye{0, 0, 0};
    const float theta = glm::radians(60.0f);
    const glm::vec3 at{std::sin(theta) * 2.0f, 0, -std::cos(theta) * 2.0f};  // the eye 2 units from the quad's centre
    json s = baseScene(eye, at, background);
    s["camera"]["fov_y"] = 2;  // a narrow view: every sample sees the quad at close to 60°
    s["objects"].push_back({{"name", "mirror"}, {"shape", "quad"}, {"size", {3, 3}},
                            {"transform", {{"translate", vec(at)}}}, {"material", unlit({0, 0, 0})},
                            {"mirror", {{"reflectivity", 0.5}}}});
    const auto centre = [&](const json& scene) {
        const HdrImage img = traceImage(parse(scene), 9, 9, samples(1)).radiance;
        return img.rgb[(4 * 9 + 4) * 3];
    };
    const float env = centre(baseScene(eye, at, background));
    // Seen from the front: the quad's front (+z) faces the eye.
    EXPECT_NEAR(centre(s), 0.5f * env, 1e-3f * env);
    s["objects"][0]["mirror"]["fresnel"] = true;
    const float schlick = 0.5f + 0.5f * std::pow(1.0f - std::cos(theta), 5.0f);
    EXPECT_NEAR(centre(s), schlick * env, 2e-3f * env);
    // Turned round, seen from behind: one-sided shows the base material (black); two-sided reflects.
    s["objects"][0]["transform"]["rotate"] = {0, 180, 0};
    s["objects"][0]["mirror"]["fresnel"] = false;
    EXPECT_EQ(centre(s), 0.0f);
    s["objects"][0]["mirror"]["two_sided"] = true;
    EXPECT_NEAR(centre(s), 0.5f * env, 1e-3f * env);
}

TEST(Trace, TheSameSeedGivesTheSameImageWhateverTheThreads) {
    const Scene scene = loadDefaultScene();
    const TraceResult one = traceImage(scene, 64, 36, samples(3, 1, 7));
    const TraceResult two = traceImage(scene, 64, 36, samples(3, 2, 7));
    EXPECT_EQ(one.radiance.rgb, two.radiance.rgb);
    EXPECT_EQ(one.reflection, two.reflection);
    EXPECT_EQ(one.rays, two.rays);
    EXPECT_GT(one.rays, 64 * 36 * 3);
    const TraceResult other = traceImage(scene, 64, 36, samples(3, 2, 8));
    EXPECT_NE(one.radiance.rgb, other.radiance.rgb);
}

TEST(Trace, BadOptionsAreRefusedNamingThem) {
    const Scene scene = loadDefaultScene();
    const auto message = [&](int w, int h, TraceOptions o) {
        try {
            traceImage(scene, w, h, o);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(0, 10, samples(1)).find("size"), std::string::npos);
    EXPECT_NE(message(10, 10, samples(0)).find("samples_per_pixel"), std::string::npos);
    EXPECT_NE(message(10, 10, samples(kMaxTraceSamples + 1)).find("samples_per_pixel"), std::string::npos);
    EXPECT_NE(message(10, 10, samples(1, -1)).find("threads"), std::string::npos);
    // Far more pixels than any machine holds in memory.
    EXPECT_NE(message(1 << 30, 1 << 20, samples(1)).find("memory"), std::string::npos);
}

TEST(Trace, ExrRoundTripsWithinHalfPrecisionAndExactlyAsFloat) {
    HdrImage image;
    image.width = 7;
    image.height = 5;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> value(0.0f, 20.0f);
    for (int i = 0; i < 7 * 5 * 3; ++i) image.rgb.push_back(value(rng));
    image.rgb[0] = 0.0f;
    image.rgb[4] = 1.0f / 3.0f;
    const std::filesystem::path dir = test::freshTestDir("speculum_trace_");
    const std::string half_path = (dir / "half.exr").string(), float_path = (dir / "float.exr").string();
    writeExr(image, half_path, /*half=*/true);
    writeExr(image, float_path, /*half=*/false);
    const HdrImage half = readExr(half_path), full = readExr(float_path);
    ASSERT_EQ(half.width, 7);
    ASSERT_EQ(half.height, 5);
    ASSERT_EQ(half.rgb.size(), image.rgb.size());
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        EXPECT_NEAR(half.rgb[i], image.rgb[i], image.rgb[i] * (1.0f / 1024.0f)) << i;  // 10-bit mantissa
    EXPECT_EQ(full.rgb, image.rgb);
    EXPECT_GT(std::filesystem::file_size(float_path), std::filesystem::file_size(half_path));
    EXPECT_THROW(checkExrOutput((dir / "x.png").string()), Error);
    EXPECT_THROW(checkExrOutput((dir / "no" / "such" / "x.exr").string()), Error);
}

}  // namespace
}  // namespace speculum
