// glTF material features on a generated quad (gltf_quad.hpp), each against what its definition
// predicts from the quad's UV layout and the texels written, in the rasterizer and, where the
// reference tracer shades the feature too, in the tracer.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "../unit/test_dir.hpp"
#include "gltf_quad.hpp"
#include "render/display.hpp"
#include "render/draw_context.hpp"
#include "render/gpu_scene.hpp"
#include "render_fixture.hpp"

namespace speculum::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using gltf_quad::makeImage;
using gltf_quad::quadGltf;

constexpr int kW = 160, kH = 120;
constexpr int kTolerance = 2;  // 8-bit levels: llvmpipe's float precision and filtering

// The camera on +z looking at the quad, the environment `environment` (a display colour).
json quadScene(const std::string& model, glm::vec3 environment = glm::vec3(0.0f), const json& lights = json::array()) {
    return {{"camera", {{"position", {0, 0, 3}}, {"target", {0, 0, 0}}, {"fov_y", 50}, {"near", 0.1}, {"far", 100}}},
            {"environment", {{"color", {environment.r, environment.g, environment.b}}}},
            {"lights", lights},
            {"objects", json::array({{{"name", "quad"}, {"shape", "mesh"}, {"model", model}}})},
            {"render", {{"msaa", 1}}}};
}

// Where pixel (x, y)'s ray meets the quad's plane z = 0, as the quad's (x, y); false off the quad.
bool quadPoint(const Camera& camera, int x, int y, glm::vec2& xy) {
    const Ray ray = pixelRay(camera, kW, kH, x, y);
    if (!(ray.direction.z < 0.0f)) return false;
    const glm::vec3 p = ray.origin + ray.direction * (-ray.origin.z / ray.direction.z);
    xy = {p.x, p.y};
    // Off the edges by a little: the tracer's samples spread about the pixel's centre.
    return std::abs(p.x) < 0.96f && std::abs(p.y) < 0.96f;
}

// A texture of four uniform quadrants (16 × 16 texels), and whether a uv lies more than a texel
// from every quadrant boundary and edge, where bilinear filtering returns the quadrant's texel.
constexpr int kQuadrantSize = 16;
int quadrantOf(glm::vec2 uv) { return (uv.x < 0.5f ? 0 : 1) + (uv.y < 0.5f ? 0 : 2); }
bool insideQuadrant(glm::vec2 uv) {
    const float margin = 1.5f / kQuadrantSize;
    for (float c : {uv.x, uv.y})
        if (c < margin || c > 1.0f - margin || std::abs(c - 0.5f) < margin) return false;
    return true;
}
Image quadrants(const glm::u8vec4 (&colours)[4]) {
    return makeImage(kQuadrantSize, [&](int x, int y) {
        return colours[(x < kQuadrantSize / 2 ? 0 : 1) + (y < kQuadrantSize / 2 ? 0 : 2)];
    });
}

float srgbDecode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float srgbEncode(float c) { return c < 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }
glm::vec3 srgbDecode(glm::u8vec4 c) {
    return {srgbDecode(c.r / 255.0f), srgbDecode(c.g / 255.0f), srgbDecode(c.b / 255.0f)};
}

struct Comparison {
    int compared = 0, wrong = 0, worst = 0;
    std::string first_wrong;
};

// Each pixel where `expected(xy, radiance)` says what the quad's radiance there must be.
template <typename Expected>
Comparison compare(const Image& image, const Camera& camera, Expected expected, int tolerance = kTolerance) {
    Comparison c;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            glm::vec2 xy;
            glm::vec3 radiance;
            if (!quadPoint(camera, x, y, xy) || !expected(xy, radiance)) continue;
            const glm::u8vec3 want = toDisplayBytes(radiance);
            const int difference = maxChannelDifference(image.at(x, y), want);
            ++c.compared;
            c.worst = std::max(c.worst, difference);
            if (difference > tolerance && c.wrong++ == 0) {
                const glm::u8vec4 got = image.at(x, y);
                c.first_wrong = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): got " +
                                std::to_string(got.r) + " " + std::to_string(got.g) + " " + std::to_string(got.b) +
                                ", expected " + std::to_string(want.r) + " " + std::to_string(want.g) + " " +
                                std::to_string(want.b);
            }
        }
    return c;
}

Image traced(const Scene& scene) {
    TraceOptions options;
    options.samples_per_pixel = 2;
    return displayImage(traceImage(scene, kW, kH, options).radiance);
}

class Materials : public ::testing::Test {
protected:
    void SetUp() override { dir_ = freshTestDir("speculum_materials_"); }
    std::string write(const std::string& name, const std::string& text) {
        gltf_quad::writeText(dir_ / name, text);
        return (dir_ / name).string();
    }
    std::string writeImage(const std::string& name, const Image& image) {
        writePng(image, (dir_ / name).string());
        return name;
    }
    fs::path dir_;
};

// ---- unlit --------------------------------------------------------------------------------------

TEST_F(Materials, UnlitTextureDisplaysItsTexelsScaledByTheLinearFactor) {
    // KHR_materials_unlit: the colour is baseColorFactor × the texel, both linear (the texel
    // sRGB-decoded), written without lighting or tone mapping, so the display shows
    // sRGB(factor · decode(texel)): under a white factor, the texel exactly as stored.
    const glm::u8vec4 colours[4] = {{255, 40, 0, 255}, {0, 200, 90, 255}, {30, 60, 255, 255}, {128, 128, 128, 255}};
    const std::string image = writeImage("unlit.png", quadrants(colours));
    for (const glm::vec3 factor : {glm::vec3(1.0f), glm::vec3(0.5f, 1.0f, 0.25f)}) {
        const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {factor.r, factor.g, factor.b, 1}},
                                                         {"baseColorTexture", {{"index", 0}}}}},
                               {"extensions", {{"KHR_materials_unlit", json::object()}}}};
        const std::string model =
            write("unlit.gltf", quadGltf(material, {image}, {}, {{"extensionsUsed", {"KHR_materials_unlit"}}}));
        const Scene scene = parse(quadScene(model).dump());
        ASSERT_TRUE(scene.objects.at(0).parts.at(0).material.unlit);
        const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
            const glm::vec2 uv = gltf_quad::uvAt(xy);
            if (!insideQuadrant(uv)) return false;
            const glm::vec3 linear = factor * srgbDecode(colours[quadrantOf(uv)]);
            glm::vec3 display;
            for (int i = 0; i < 3; ++i) display[i] = srgbEncode(linear[i]);
            out = fromDisplay(display);
            return true;
        };
        for (const bool tracer : {false, true}) {
            const Comparison r = compare(tracer ? traced(scene) : render(scene, kW, kH), scene.camera, expected);
            EXPECT_GT(r.compared, 2000);
            EXPECT_EQ(r.wrong, 0) << "factor " << factor.r << " " << factor.g << " " << factor.b
                                  << (tracer ? " (tracer)" : "") << ": worst " << r.worst << "; first " << r.first_wrong;
        }
    }
}

// ---- emissive ------------------------------------------------------------------------------------

TEST_F(Materials, EmissiveTextureShowsItsTexelsTimesFactorAndStrength) {
    // A black, rough, dielectric quad in black surroundings without lights: what it shows is its
    // emission alone, emissiveFactor × the texel (sRGB-decoded) × emissiveStrength (glTF 2.0
    // §3.9.5, KHR_materials_emissive_strength).
    const glm::u8vec4 colours[4] = {{255, 40, 0, 255}, {0, 200, 90, 255}, {30, 60, 255, 255}, {128, 128, 128, 255}};
    const std::string image = writeImage("emissive.png", quadrants(colours));
    const glm::vec3 factor{0.5f, 0.25f, 0.4f};
    const float strength = 2.0f;
    const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}},
                           {"emissiveFactor", {factor.r, factor.g, factor.b}},
                           {"emissiveTexture", {{"index", 0}}},
                           {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", strength}}}}}};
    const std::string model = write("emissive.gltf", quadGltf(material, {image}, {}, {{"extensionsUsed", {"KHR_materials_emissive_strength"}}}));
    const Scene scene = parse(quadScene(model).dump());
    ASSERT_GE(scene.objects.at(0).parts.at(0).material.emissive_texture, 0);
    const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
        const glm::vec2 uv = gltf_quad::uvAt(xy);
        if (!insideQuadrant(uv)) return false;
        out = factor * strength * srgbDecode(colours[quadrantOf(uv)]);
        return true;
    };
    const Comparison raster = compare(render(scene, kW, kH), scene.camera, expected);
    EXPECT_GT(raster.compared, 2000);
    EXPECT_EQ(raster.wrong, 0) << "worst " << raster.worst << " levels; first " << raster.first_wrong;
    const Comparison trace = compare(traced(scene), scene.camera, expected, 3);
    EXPECT_GT(trace.compared, 2000);
    EXPECT_EQ(trace.wrong, 0) << "tracer: worst " << trace.worst << " levels; first " << trace.first_wrong;
}

// ---- occlusion -----------------------------------------------------------------------------------

struct OcclusionCase {
    static constexpr std::uint8_t kLeft = 64, kRight = 255;  // the map's R on each half
    static constexpr float kStrength = 0.6f;
    static constexpr float kBase = 0.5f;
    // glTF 2.0 §3.9.4: 1 + strength · (ao − 1).
    static float ao(glm::vec2 uv) { return 1.0f + kStrength * ((uv.x < 0.5f ? kLeft : kRight) / 255.0f - 1.0f); }
};

TEST_F(Materials, OcclusionMapDarkensTheAmbientTermOnly) {
    using C = OcclusionCase;
    // R carries the occlusion; G and B hold values that would show if the wrong channel were read.
    const Image map = makeImage(kQuadrantSize, [](int x, int) {
        return x < kQuadrantSize / 2 ? glm::u8vec4(C::kLeft, 255, 0, 255) : glm::u8vec4(C::kRight, 0, 255, 255);
    });
    const std::string image = writeImage("occlusion.png", map);
    const json pbr = {{"baseColorFactor", {C::kBase, C::kBase, C::kBase, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}};
    const std::string occluded =
        write("occluded.gltf", quadGltf({{"pbrMetallicRoughness", pbr}, {"occlusionTexture", {{"index", 0}, {"strength", C::kStrength}}}}, {image}));
    const std::string plain = write("plain.gltf", quadGltf({{"pbrMetallicRoughness", pbr}}, {image}));

    // Ambient only: a uniform environment L. mesh.frag's environment term for metallic 0,
    // roughness 1: f_env = f0 + (max(1 − r, f0) − f0)(1 − n·v)⁵ = 0.04, so the quad gives
    // ((1 − 0.04) · base + 0.04) · L, times the occlusion.
    const glm::vec3 ambient_colour{0.6f, 0.5f, 0.4f};
    const glm::vec3 L = fromDisplay(ambient_colour);
    const Scene ambient = parse(quadScene(occluded, ambient_colour).dump());
    ASSERT_GE(ambient.objects.at(0).parts.at(0).material.occlusion_texture, 0);
    const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
        const glm::vec2 uv = gltf_quad::uvAt(xy);
        if (uv.x < 0.1f || uv.x > 0.9f || std::abs(uv.x - 0.5f) < 0.1f) return false;
        out = (0.96f * C::kBase + 0.04f) * L * C::ao(uv);
        return true;
    };
    const Comparison c = compare(render(ambient, kW, kH), ambient.camera, expected);
    EXPECT_GT(c.compared, 2000);
    EXPECT_EQ(c.wrong, 0) << "worst " << c.worst << " levels; first " << c.first_wrong;

    // Light only (a black environment, one directional light): the map changes nothing.
    const json light = json::array({{{"type", "directional"}, {"direction", {-0.3, -0.4, -1}}, {"intensity", 3}}});
    const Scene lit_occluded = parse(quadScene(occluded, glm::vec3(0.0f), light).dump());
    const Scene lit_plain = parse(quadScene(plain, glm::vec3(0.0f), light).dump());
    const Image a = render(lit_occluded, kW, kH), b = render(lit_plain, kW, kH);
    int lit = 0, differ = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (a.at(x, y).r > 20) ++lit;
            if (maxChannelDifference(a.at(x, y), glm::u8vec3(b.at(x, y))) > 1) ++differ;
        }
    EXPECT_GT(lit, 2000);
    EXPECT_EQ(differ, 0);

    // The tracer: the same factor on its environment terms (diffuse and the traced specular,
    // drawn from the same numbers with and without the map), none on the light.
    const Scene ambient_plain = parse(quadScene(plain, ambient_colour).dump());
    TraceOptions options;
    options.samples_per_pixel = 2;
    const HdrImage with = traceImage(ambient, kW, kH, options).radiance;
    const HdrImage without = traceImage(ambient_plain, kW, kH, options).radiance;
    const HdrImage lit_with = traceImage(lit_occluded, kW, kH, options).radiance;
    const HdrImage lit_without = traceImage(lit_plain, kW, kH, options).radiance;
    int checked = 0, traced_wrong = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            glm::vec2 xy;
            if (!quadPoint(ambient.camera, x, y, xy)) continue;
            const glm::vec2 uv = gltf_quad::uvAt(xy);
            // Away from the seam and the edges: a pixel's samples spread about its centre.
            if (std::abs(uv.x - 0.5f) < 0.1f || uv.x < 0.1f || uv.x > 0.9f || uv.y < 0.05f || uv.y > 0.95f) continue;
            const std::size_t i = std::size_t(y * kW + x) * 3;
            ++checked;
            if (std::abs(with.rgb[i] - C::ao(uv) * without.rgb[i]) > 1e-4f * (1.0f + without.rgb[i]) ||
                std::abs(lit_with.rgb[i] - lit_without.rgb[i]) > 1e-6f)
                ++traced_wrong;
        }
    EXPECT_GT(checked, 2000);
    EXPECT_EQ(traced_wrong, 0);
}

// ---- KHR_texture_transform and TEXCOORD_1 -----------------------------------------------------

// A rough dielectric (metallic 0, roughness 1) under one directional light in black
// surroundings, the light loop's terms (which the tracer computes as mesh.frag does): GGX with
// α = 1 (D = 1/π), Smith-Schlick k = (1 + 1)² / 8, Schlick's F with f0 = 0.04, diffuse
// (1 − F) · base / π, all times E · n·l.
const json kRoughDielectric = {{"metallicFactor", 0}, {"roughnessFactor", 1}};
const glm::vec3 kToLight = glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f));
constexpr float kLightIntensity = 2.5f;
const json kLight = json::array({{{"type", "directional"}, {"direction", {-kToLight.x, -kToLight.y, -kToLight.z}}, {"intensity", kLightIntensity}}});
glm::vec3 directLit(glm::vec3 base, glm::vec2 xy) {
    const float pi = 3.14159265358979f;
    const glm::vec3 n{0, 0, 1}, l = kToLight, v = glm::normalize(glm::vec3(0, 0, 3) - glm::vec3(xy, 0));
    const float n_dot_l = glm::dot(n, l), n_dot_v = glm::dot(n, v);
    const glm::vec3 h = glm::normalize(l + v);
    const float f = 0.04f + 0.96f * std::pow(1.0f - glm::dot(h, v), 5.0f);
    const float k = 0.5f;
    const float g = (n_dot_v / (n_dot_v * (1 - k) + k)) * (n_dot_l / (n_dot_l * (1 - k) + k));
    const float specular = (1.0f / pi) * g * f / (4.0f * n_dot_v * n_dot_l);
    return ((1.0f - f) * base / pi + specular) * kLightIntensity * n_dot_l;
}

// KHR_texture_transform's matrices as its specification writes them, row by row, applied by hand.
glm::vec2 transformed(glm::vec2 uv, glm::vec2 offset, float rotation, glm::vec2 scale) {
    const glm::vec2 s = uv * scale;
    const float c = std::cos(rotation), n = std::sin(rotation);
    const glm::vec2 r{c * s.x + n * s.y, -n * s.x + c * s.y};
    return r + offset;
}

// The quadrant texture repeated: the quadrant a uv reads, and whether it lies a texel and a half
// from every quadrant boundary (in texture space, after the transform).
bool repeatedQuadrant(glm::vec2 uv, int& quadrant) {
    const glm::vec2 f = uv - glm::floor(uv);
    if (!insideQuadrant(f)) return false;
    quadrant = quadrantOf(f);
    return true;
}

TEST_F(Materials, TextureTransformMovesTheTextureByItsOffsetRotationAndScale) {
    const glm::u8vec4 colours[4] = {{230, 30, 30, 255}, {30, 200, 40, 255}, {40, 60, 220, 255}, {240, 240, 240, 255}};
    const std::string image = writeImage("checker.png", quadrants(colours));
    const glm::vec2 offset{0.3f, -0.2f}, scale{1.5f, 0.75f};
    const float rotation = 0.6f;  // radians
    const json transform = {{"offset", {offset.x, offset.y}}, {"rotation", rotation}, {"scale", {scale.x, scale.y}}};
    // TEXCOORD_1 is TEXCOORD_0 mirrored left to right; the emissive texture reads it through the
    // extension's texCoord (which replaces the textureInfo's 0), untransformed otherwise.
    const gltf_quad::Attribute uv1{"TEXCOORD_1", "VEC2", 5126, {1, 1, 0, 1, 0, 0, 1, 0}};
    json pbr = kRoughDielectric;
    pbr["baseColorTexture"] = {{"index", 0}, {"extensions", {{"KHR_texture_transform", transform}}}};
    const json lit = {{"pbrMetallicRoughness", pbr}};
    const json emissive = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}},
                           {"emissiveFactor", {1, 1, 1}},
                           {"emissiveTexture", {{"index", 0}, {"texCoord", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}}}};
    const json used = {{"extensionsUsed", {"KHR_texture_transform"}}};
    const Scene base_scene = parse(quadScene(write("lit.gltf", quadGltf(lit, {image}, {uv1}, used)), glm::vec3(0.0f), kLight).dump());
    const Scene emissive_scene = parse(quadScene(write("emissive.gltf", quadGltf(emissive, {image}, {uv1}, used))).dump());
    {
        const Material& m = base_scene.objects.at(0).parts.at(0).material;
        EXPECT_EQ(m.base_color_uv.offset, offset);
        EXPECT_FLOAT_EQ(m.base_color_uv.rotation, rotation);
        EXPECT_EQ(m.base_color_uv.scale, scale);
        EXPECT_EQ(emissive_scene.objects.at(0).parts.at(0).material.emissive_uv.tex_coord, 1);
    }
    const auto base_expected = [&](glm::vec2 xy, glm::vec3& out) {
        int q = 0;
        if (!repeatedQuadrant(transformed(gltf_quad::uvAt(xy), offset, rotation, scale), q)) return false;
        out = directLit(srgbDecode(colours[q]), xy);
        return true;
    };
    const auto emissive_expected = [&](glm::vec2 xy, glm::vec3& out) {
        const glm::vec2 uv = gltf_quad::uvAt(xy);
        int q = 0;
        if (!repeatedQuadrant({1.0f - uv.x, uv.y}, q)) return false;
        out = srgbDecode(colours[q]);
        return true;
    };
    for (const bool tracer : {false, true}) {
        const char* who = tracer ? "tracer" : "rasterizer";
        const Comparison b = compare(tracer ? traced(base_scene) : render(base_scene, kW, kH), base_scene.camera, base_expected,
                                     tracer ? 3 : kTolerance);
        EXPECT_GT(b.compared, 1500) << who;
        EXPECT_EQ(b.wrong, 0) << who << ": worst " << b.worst << " levels; first " << b.first_wrong;
        const Comparison e = compare(tracer ? traced(emissive_scene) : render(emissive_scene, kW, kH), emissive_scene.camera,
                                     emissive_expected, tracer ? 3 : kTolerance);
        EXPECT_GT(e.compared, 1500) << who;
        EXPECT_EQ(e.wrong, 0) << who << ": worst " << e.worst << " levels; first " << e.first_wrong;
    }
}

TEST_F(Materials, EveryTextureOfAMaterialReadsItsTransformAndSet) {
    const std::string image = writeImage("t.png", quadrants({{255, 255, 255, 255}, {0, 0, 0, 255}, {0, 0, 0, 255}, {255, 255, 255, 255}}));
    const auto info = [](int tex_coord, float offset) {
        return json{{"index", 0}, {"texCoord", tex_coord}, {"extensions", {{"KHR_texture_transform", {{"offset", {offset, 0}}}}}}};
    };
    const json material = {{"pbrMetallicRoughness", {{"baseColorTexture", info(1, 0.1f)}, {"metallicRoughnessTexture", info(0, 0.2f)}}},
                           {"normalTexture", info(0, 0.3f)},
                           {"emissiveTexture", info(1, 0.4f)},
                           {"occlusionTexture", info(1, 0.5f)}};
    const gltf_quad::Attribute uv1{"TEXCOORD_1", "VEC2", 5126, {0, 0, 1, 0, 1, 1, 0, 1}};
    const Scene scene = parse(quadScene(write("all.gltf", quadGltf(material, {image}, {uv1}))).dump());
    const Material& m = scene.objects.at(0).parts.at(0).material;
    const TextureTransform* uv[] = {&m.base_color_uv, &m.metallic_roughness_uv, &m.normal_uv, &m.emissive_uv, &m.occlusion_uv};
    const int sets[] = {1, 0, 0, 1, 1};
    for (int i = 0; i < 5; ++i) {
        EXPECT_FLOAT_EQ(uv[i]->offset.x, 0.1f * float(i + 1)) << i;
        EXPECT_EQ(uv[i]->tex_coord, sets[i]) << i;
    }
    const Mesh& mesh = scene.meshes.at(std::size_t(scene.objects[0].parts[0].mesh));
    ASSERT_EQ(mesh.vertices.size(), 4u);
    EXPECT_EQ(mesh.vertices[2].uv1, glm::vec2(1, 1));
    EXPECT_EQ(mesh.vertices[3].uv1, glm::vec2(0, 1));
}

// Khronos' TextureTransformTest (Debian's assimp-testmodels, where installed): six panels whose
// base colour textures are offset, rotated and scaled. Its image must be the one where each
// transform is applied to the vertices' texture coordinates by hand (the spec's matrices above;
// an affine map commutes with the rasterizer's linear interpolation), and far from the image
// that ignores the transforms (where the panels' arrows point at its "error" markers).
TEST(RealFiles, TextureTransformTestLooksAsItsTransformsSay) {
    const std::string path = "/usr/share/assimp/models/glTF2/textureTransform/TextureTransformTest.gltf";
    if (!fs::exists(path)) GTEST_SKIP() << path << " not installed (Debian package assimp-testmodels)";
    json s = quadScene(path, glm::vec3(0.9f));
    s["camera"]["position"] = {0, 0, 3.2};
    const Scene scene = parse(s.dump());
    int transformed_parts = 0;
    Scene baked = scene, ignored = scene;
    for (std::size_t p = 0; p < scene.objects[0].parts.size(); ++p) {
        const TextureTransform t = scene.objects[0].parts[p].material.base_color_uv;
        if (t == TextureTransform{}) continue;
        ++transformed_parts;
        for (Scene* target : {&baked, &ignored}) {
            MeshPart& part = target->objects[0].parts[p];
            Mesh mesh = target->meshes.at(std::size_t(part.mesh));
            if (target == &baked)
                for (Vertex& v : mesh.vertices) v.uv = transformed(v.uv, t.offset, t.rotation, t.scale);
            target->meshes.push_back(std::move(mesh));
            part.mesh = int(target->meshes.size()) - 1;
            part.material.base_color_uv = {};
        }
    }
    EXPECT_EQ(transformed_parts, 6);  // Offset U, V, UV; Rotation, Scale, All
    constexpr int w = 320, h = 240;
    const Image image = render(scene, w, h);
    EXPECT_LT(meanDifference(image, render(baked, w, h)), 0.5);
    EXPECT_GT(meanDifference(image, render(ignored, w, h)), 5.0);
}

// ---- vertex colours ------------------------------------------------------------------------------

// Barycentric interpolation of per-corner values over the quad's two triangles (0, 1, 2) and
// (0, 2, 3), corners (−1,−1), (1,−1), (1,1), (−1,1); false near the diagonal and the edges.
bool interpolate(glm::vec2 p, const glm::vec4 (&corner)[4], glm::vec4& out) {
    const glm::vec2 c[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    if (std::abs(p.x - p.y) < 0.05f || std::abs(p.x) > 0.97f || std::abs(p.y) > 0.97f) return false;
    const int t[3] = {0, p.y < p.x ? 1 : 2, p.y < p.x ? 2 : 3};
    const glm::vec2 a = c[t[0]], b = c[t[1]], d = c[t[2]];
    const float area = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
    const float wb = ((p.x - a.x) * (d.y - a.y) - (d.x - a.x) * (p.y - a.y)) / area;
    const float wd = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / area;
    out = (1.0f - wb - wd) * corner[t[0]] + wb * corner[t[1]] + wd * corner[t[2]];
    return true;
}

TEST_F(Materials, VertexColoursMultiplyTheBaseColour) {
    // Linear colours per corner, not too dark (the sRGB curve is steep there, where 8 bits a
    // channel would show), as floats, normalised bytes and normalised shorts.
    const glm::vec4 corner[4] = {{0.9f, 0.3f, 0.25f, 1}, {0.3f, 0.8f, 0.35f, 1}, {0.25f, 0.4f, 0.95f, 1}, {0.8f, 0.8f, 0.3f, 1}};
    const glm::vec3 factor{0.9f, 0.7f, 1.0f};
    json pbr = kRoughDielectric;
    pbr["baseColorFactor"] = {factor.r, factor.g, factor.b, 1};
    const json material = {{"pbrMetallicRoughness", pbr}};
    struct Case {
        const char* name;
        gltf_quad::Attribute attribute;
    };
    std::vector<Case> cases = {{"VEC4 float", {"COLOR_0", "VEC4", 5126, {}}},
                               {"VEC3 unsigned byte", {"COLOR_0", "VEC3", 5121, {}}},
                               {"VEC4 unsigned short", {"COLOR_0", "VEC4", 5123, {}}}};
    for (Case& c : cases) {
        const int components = c.attribute.type == "VEC3" ? 3 : 4;
        const double top = c.attribute.component_type == 5126 ? 1.0 : c.attribute.component_type == 5121 ? 255.0 : 65535.0;
        for (const glm::vec4& v : corner)
            for (int k = 0; k < components; ++k) c.attribute.values.push_back(top == 1.0 ? double(v[k]) : std::round(v[k] * top));
        const Scene scene = parse(quadScene(write("colour.gltf", quadGltf(material, {}, {c.attribute})), glm::vec3(0.0f), kLight).dump());
        const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
            glm::vec4 colour;
            if (!interpolate(xy, corner, colour)) return false;
            out = directLit(factor * glm::vec3(colour), xy);
            return true;
        };
        for (const bool tracer : {false, true}) {
            const Comparison r = compare(tracer ? traced(scene) : render(scene, kW, kH), scene.camera, expected, tracer ? 3 : kTolerance);
            EXPECT_GT(r.compared, 2000) << c.name;
            EXPECT_EQ(r.wrong, 0) << c.name << (tracer ? " (tracer)" : "") << ": worst " << r.worst << "; first " << r.first_wrong;
        }
    }

    // An OBJ's `v x y z r g b` colours multiply its Kd the same way.
    std::string obj = "mtllib quad.mtl\nusemtl m\n";
    const glm::vec2 c[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; ++i)
        obj += "v " + std::to_string(c[i].x) + " " + std::to_string(c[i].y) + " 0 " + std::to_string(corner[i].r) + " " +
               std::to_string(corner[i].g) + " " + std::to_string(corner[i].b) + "\n";
    obj += "vn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";
    write("quad.obj", obj);
    write("quad.mtl", "newmtl m\nKd " + std::to_string(factor.r) + " " + std::to_string(factor.g) + " " + std::to_string(factor.b) +
                          "\nPr 1\nPm 0\n");
    const json s = quadScene((dir_ / "quad.obj").string(), glm::vec3(0.0f), kLight);
    const Scene scene = parse(s.dump());
    const Comparison r = compare(render(scene, kW, kH), scene.camera, [&](glm::vec2 xy, glm::vec3& out) {
        glm::vec4 colour;
        if (!interpolate(xy, corner, colour)) return false;
        out = directLit(factor * glm::vec3(colour), xy);
        return true;
    });
    EXPECT_GT(r.compared, 2000);
    EXPECT_EQ(r.wrong, 0) << "OBJ: worst " << r.worst << "; first " << r.first_wrong;
}

// The scene pass sets a part's material only where it differs from the last part's or the
// program changed (render/draw_context.cpp): two quads with one material, the second's mesh
// with vertex colours and so another program, must each show the material's colour (the
// second's times its vertices', 0.5 stored as 128 / 255, in linear: glTF's COLOR_0 rule).
TEST_F(Materials, OneMaterialOnTwoProgramsIsSetOnEach) {
    write("white.obj",
          "v -1 -1 0 .5 .5 .5\nv 1 -1 0 .5 .5 .5\nv 1 1 0 .5 .5 .5\nv -1 1 0 .5 .5 .5\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n");
    const json material = {{"color", {0.8, 0.3, 0.1}}, {"unlit", true}};
    json s = quadScene((dir_ / "white.obj").string());
    s["objects"] = json::array({{{"name", "plain"}, {"shape", "quad"}, {"size", {0.9, 0.9}},
                                 {"transform", {{"translate", {-0.6, 0, 0}}}}, {"material", material}},
                                {{"name", "coloured"}, {"shape", "mesh"}, {"model", (dir_ / "white.obj").string()},
                                 {"transform", {{"translate", {0.6, 0, 0}}, {"scale", 0.45}}}, {"material", material}}});
    const Scene scene = parse(s.dump());
    ASSERT_EQ(scene.objects.at(0).parts.at(0).material, scene.objects.at(1).parts.at(0).material);
    const Image image = render(scene, kW, kH);
    // Unlit: the colour is a display value, written as it is; the vertex colour scales it in
    // linear (IEC 61966-2-1's curve both ways).
    const glm::vec3 colour{0.8f, 0.3f, 0.1f};
    glm::u8vec3 plain, coloured;
    for (int c = 0; c < 3; ++c) {
        plain[c] = static_cast<unsigned char>(std::lround(colour[c] * 255.0f));
        coloured[c] = static_cast<unsigned char>(std::lround(srgbEncode(srgbDecode(colour[c]) * 128.0f / 255.0f) * 255.0f));
    }
    const struct {
        glm::vec3 centre;
        glm::u8vec3 expected;
    } quads[] = {{{-0.6f, 0, 0}, plain}, {{0.6f, 0, 0}, coloured}};
    for (const auto& q : quads) {
        const glm::u8vec4 got = pixelAt(image, project(scene.camera, kW, kH, q.centre));
        EXPECT_LE(maxChannelDifference(got, q.expected), 1)
            << "at x = " << q.centre.x << ": " << int(got.r) << " " << int(got.g) << " " << int(got.b) << ", expected "
            << int(q.expected.r) << " " << int(q.expected.g) << " " << int(q.expected.b);
    }
}

// ---- alphaMode ---------------------------------------------------------------------------------

// Bilinear (GL_LINEAR, repeat) of one channel of an image's stored bytes, from its definition.
float bilinearByte(const Image& image, glm::vec2 uv, int channel) {
    const float x = uv.x * float(image.width) - 0.5f, y = uv.y * float(image.height) - 0.5f;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const float ax = x - float(x0), ay = y - float(y0);
    const auto at = [&](int tx, int ty) {
        tx = (tx % image.width + image.width) % image.width;
        ty = (ty % image.height + image.height) % image.height;
        return float(image.rgba[std::size_t(ty * image.width + tx) * 4 + std::size_t(channel)]) / 255.0f;
    };
    return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), ax), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), ax), ay);
}

TEST_F(Materials, MaskCutsTheQuadWhereAlphaFallsBelowTheCutoff) {
    // Alpha rises along the texture's diagonal; × baseColorFactor's 0.9 × COLOR_0's 0.8, cut at
    // 0.35: the silhouette is the line where that product crosses the cutoff (glTF 2.0 §3.9.4).
    const Image map = makeImage(kQuadrantSize, [](int x, int y) {
        return glm::u8vec4(255, 255, 255, std::uint8_t(std::lround(255.0 * (x + y) / 30.0)));
    });
    const std::string image = writeImage("alpha.png", map);
    const float factor = 0.9f, vertex = 0.8f, cutoff = 0.35f;
    const glm::vec3 emission{0.9f, 0.6f, 0.3f};
    const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, factor}}, {"metallicFactor", 0}, {"roughnessFactor", 1},
                                                     {"baseColorTexture", {{"index", 0}}}}},
                           {"emissiveFactor", {emission.r, emission.g, emission.b}},
                           {"alphaMode", "MASK"},
                           {"alphaCutoff", cutoff}};
    const gltf_quad::Attribute colour{"COLOR_0", "VEC4", 5126, {1, 1, 1, vertex, 1, 1, 1, vertex, 1, 1, 1, vertex, 1, 1, 1, vertex}};
    const Scene scene = parse(quadScene(write("mask.gltf", quadGltf(material, {image}, {colour}))).dump());
    ASSERT_EQ(scene.objects.at(0).parts.at(0).material.alpha_mode, AlphaMode::Mask);
    for (const bool tracer : {false, true}) {
        // The tracer's samples spread over its pixel: pixels whose alpha is near the cutoff are left out.
        const float band = tracer ? 0.06f : 0.004f;
        int kept = 0, cut = 0;
        const Comparison c = compare(tracer ? traced(scene) : render(scene, kW, kH), scene.camera, [&](glm::vec2 xy, glm::vec3& out) {
            const glm::vec2 uv = gltf_quad::uvAt(xy);
            if (uv.x < 0.05f || uv.y < 0.05f || uv.x > 0.95f || uv.y > 0.95f) return false;
            const float alpha = factor * vertex * bilinearByte(map, uv, 3);
            if (std::abs(alpha - cutoff) < band) return false;
            (alpha >= cutoff ? kept : cut) += 1;
            out = alpha >= cutoff ? emission : glm::vec3(0.0f);
            return true;
        });
        EXPECT_GT(kept, 1000);
        EXPECT_GT(cut, 1000);
        EXPECT_EQ(c.wrong, 0) << (tracer ? "tracer" : "rasterizer") << ": worst " << c.worst << "; first " << c.first_wrong;
    }
}

// Two double-sided emissive BLEND quads, one in front of the other, before a wall mirror
// (reflectivity 1, black surface): each pixel's colour composited front to back along its ray,
// from the definitions (straight alpha: c = a · c_front + (1 − a) · c_behind), the ray reflected
// at the mirror, where the quad nearer the mirror comes first.
struct BlendRect {
    glm::vec3 centre;
    glm::vec2 half;
    glm::vec3 emission;
    float alpha;
};
constexpr float kMirrorZ = -0.6f;

glm::vec3 composite(glm::vec3 o, glm::vec3 d, const std::vector<BlendRect>& rects, bool with_mirror, int bounces = 1) {
    struct Layer {
        float t;
        int rect;
    };
    std::vector<Layer> layers;
    for (std::size_t i = 0; i < rects.size(); ++i) {
        const BlendRect& r = rects[i];
        const float t = (r.centre.z - o.z) / d.z;
        const glm::vec3 p = o + t * d;
        if (t > 1e-4f && std::abs(p.x - r.centre.x) < r.half.x && std::abs(p.y - r.centre.y) < r.half.y) layers.push_back({t, int(i)});
    }
    std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) { return a.t < b.t; });
    const float t_mirror = with_mirror ? (kMirrorZ - o.z) / d.z : -1.0f;
    glm::vec3 colour(0.0f);
    float transmittance = 1.0f;
    for (const Layer& l : layers) {
        if (t_mirror > 1e-4f && l.t > t_mirror) break;
        colour += transmittance * rects[std::size_t(l.rect)].alpha * rects[std::size_t(l.rect)].emission;
        transmittance *= 1.0f - rects[std::size_t(l.rect)].alpha;
    }
    if (t_mirror > 1e-4f && bounces > 0) {
        const glm::vec3 p = o + t_mirror * d;
        colour += transmittance * composite(p, {d.x, d.y, -d.z}, rects, false, bounces - 1);
    }
    return colour;
}

TEST_F(Materials, BlendedQuadsCompositeBackToFrontAlsoInAMirror) {
    // Unlit (radiance fromDisplay(colour), in the tracer too: a lit quad's traced specular term
    // would see the other quads, the rasterizer's only the environment).
    const glm::vec3 display[2] = {{0.95f, 0.3f, 0.2f}, {0.2f, 0.9f, 0.35f}};
    const std::vector<BlendRect> rects = {{{-0.25f, 0.0f, 0.8f}, {0.5f, 0.45f}, fromDisplay(display[0]), 0.55f},
                                          {{0.25f, 0.15f, 0.1f}, {0.5f, 0.45f}, fromDisplay(display[1]), 0.45f}};
    json s = quadScene("", glm::vec3(0.0f));
    s["objects"] = json::array();
    for (std::size_t i = 0; i < rects.size(); ++i) {
        const BlendRect& r = rects[i];
        // glTF's factor is linear: the one that displays as display[i].
        const glm::vec3 f{srgbDecode(display[i].r), srgbDecode(display[i].g), srgbDecode(display[i].b)};
        const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {f.r, f.g, f.b, r.alpha}}}},
                               {"extensions", {{"KHR_materials_unlit", json::object()}}},
                               {"alphaMode", "BLEND"},
                               {"doubleSided", true}};
        const std::string model = write("blend" + std::to_string(i) + ".gltf", quadGltf(material));
        // Listed front first: drawing in the scene's order would composite them wrongly.
        s["objects"].push_back({{"name", "quad" + std::to_string(i)}, {"shape", "mesh"}, {"model", model},
                                {"transform", {{"translate", {r.centre.x, r.centre.y, r.centre.z}}, {"scale", {r.half.x, r.half.y, 1}}}}});
    }
    s["objects"].push_back({{"name", "wall"}, {"shape", "quad"}, {"size", {8, 8}},
                            {"transform", {{"translate", {0, 0, kMirrorZ}}}},
                            {"material", {{"color", {0, 0, 0}}, {"unlit", true}}},
                            {"mirror", {{"reflectivity", 1}}}});
    s["camera"] = {{"position", {1.2, 0.5, 4}}, {"target", {0, 0, 0}}, {"fov_y", 45}, {"near", 0.1}, {"far", 100}};
    const Scene scene = parse(s.dump());
    const glm::mat4 inverse = glm::inverse(
        glm::perspective(glm::radians(scene.camera.fov_y_deg), float(kW) / float(kH), scene.camera.near, scene.camera.far) *
        glm::lookAt(scene.camera.position, scene.camera.target, scene.camera.up));
    const auto colourAt = [&](float px, float py) {
        const glm::vec4 far = inverse * glm::vec4(px / kW * 2 - 1, 1 - py / kH * 2, 1, 1);
        const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - scene.camera.position);
        return composite(scene.camera.position, d, rects, true);
    };
    for (const bool tracer : {false, true}) {
        const Image image = tracer ? traced(scene) : render(scene, kW, kH);
        int compared = 0, wrong = 0;
        std::string first;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const glm::u8vec3 want = toDisplayBytes(colourAt(x + 0.5f, y + 0.5f));
                // Away from every edge: the same colour over the whole pixel.
                bool uniform = true;
                // (The tracer's samples spread past it: a wider square.)
                const float lo = tracer ? -0.6f : 0.02f, hi = tracer ? 1.6f : 0.98f;
                for (const glm::vec2 o : {glm::vec2(lo, lo), glm::vec2(hi, lo), glm::vec2(lo, hi), glm::vec2(hi, hi)})
                    uniform = uniform && toDisplayBytes(colourAt(x + o.x, y + o.y)) == want;
                if (!uniform) continue;
                ++compared;
                if (maxChannelDifference(image.at(x, y), want) > (tracer ? 3 : kTolerance) && wrong++ == 0)
                    first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): got " + std::to_string(image.at(x, y).r) + " " +
                            std::to_string(image.at(x, y).g) + ", expected " + std::to_string(want.r) + " " + std::to_string(want.g);
            }
        EXPECT_GT(compared, 5000);
        EXPECT_EQ(wrong, 0) << (tracer ? "tracer" : "rasterizer") << ": " << first;
    }
}

// ---- KHR_materials_ior and KHR_materials_specular ------------------------------------------------

// The light loop's radiance for any F0, F90 and roughness (metallic 0): GGX D = α² / (π d²),
// d = (n·h)²(α² − 1) + 1, α = r²; Smith-Schlick k = (r + 1)² / 8; F = F0 + (F90 − F0)(1 − v·h)⁵;
// diffuse (1 − F) · base / π.
glm::vec3 directLitWith(glm::vec3 base, glm::vec2 xy, glm::vec3 f0, glm::vec3 f90, float roughness) {
    const float pi = 3.14159265358979f;
    const glm::vec3 n{0, 0, 1}, l = kToLight, v = glm::normalize(glm::vec3(0, 0, 3) - glm::vec3(xy, 0));
    const float n_dot_l = glm::dot(n, l), n_dot_v = glm::dot(n, v);
    const glm::vec3 h = glm::normalize(l + v);
    const glm::vec3 f = f0 + (f90 - f0) * std::pow(1.0f - glm::dot(h, v), 5.0f);
    const float a = roughness * roughness, a2 = a * a;
    const float dd = glm::dot(n, h) * glm::dot(n, h) * (a2 - 1.0f) + 1.0f;
    const float d = a2 / (pi * dd * dd);
    const float k = (roughness + 1) * (roughness + 1) / 8.0f;
    const float g = (n_dot_v / (n_dot_v * (1 - k) + k)) * (n_dot_l / (n_dot_l * (1 - k) + k));
    const glm::vec3 specular = d * g * f / (4.0f * n_dot_v * n_dot_l);
    return ((1.0f - f) * base / pi + specular) * kLightIntensity * n_dot_l;
}

TEST_F(Materials, IorAndSpecularSetTheFresnelReflectance) {
    struct Case {
        const char* name;
        json extensions;
        glm::vec3 f0, f90;  // KHR_materials_specular's definitions, worked out by hand
    };
    const float r2 = (2.0f - 1.0f) * (2.0f - 1.0f) / ((2.0f + 1.0f) * (2.0f + 1.0f));  // ior 2
    const std::vector<Case> cases = {
        {"default", json::object(), glm::vec3(0.04f), glm::vec3(1.0f)},
        {"ior 1", {{"KHR_materials_ior", {{"ior", 1.0}}}}, glm::vec3(0.0f), glm::vec3(1.0f)},
        {"specular 0", {{"KHR_materials_specular", {{"specularFactor", 0.0}}}}, glm::vec3(0.0f), glm::vec3(0.0f)},
        {"ior 2, tinted", {{"KHR_materials_ior", {{"ior", 2.0}}}, {"KHR_materials_specular", {{"specularFactor", 0.8}, {"specularColorFactor", {1, 0.5, 0.25}}}}},
         glm::vec3(r2, r2 * 0.5f, r2 * 0.25f) * 0.8f, glm::vec3(0.8f)},
    };
    const glm::vec3 base{0.3f, 0.35f, 0.4f};
    constexpr float roughness = 0.35f;
    for (const Case& c : cases) {
        json pbr = {{"baseColorFactor", {base.r, base.g, base.b, 1}}, {"metallicFactor", 0}, {"roughnessFactor", roughness}};
        json material = {{"pbrMetallicRoughness", pbr}};
        if (!c.extensions.empty()) material["extensions"] = c.extensions;
        const Scene scene = parse(quadScene(write("fresnel.gltf", quadGltf(material)), glm::vec3(0.0f), kLight).dump());
        const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
            out = directLitWith(base, xy, c.f0, c.f90, roughness);
            return true;
        };
        for (const bool tracer : {false, true}) {
            const Comparison r = compare(tracer ? traced(scene) : render(scene, kW, kH), scene.camera, expected, tracer ? 3 : kTolerance);
            EXPECT_GT(r.compared, 4000) << c.name;
            EXPECT_EQ(r.wrong, 0) << c.name << (tracer ? " (tracer)" : "") << ": worst " << r.worst << "; first " << r.first_wrong;
        }
    }
    // The highlight is the Fresnel term's: where the light's mirror direction meets the camera,
    // specular 0 leaves the diffuse alone, well below the default's.
    const glm::vec2 centre = 3.0f * glm::vec2(kToLight) / kToLight.z;  // v = (−l.x, −l.y, l.z) there: h = n
    EXPECT_GT(toDisplayBytes(directLitWith(base, centre, glm::vec3(0.04f), glm::vec3(1.0f), roughness)).g,
              toDisplayBytes(directLitWith(base, centre, glm::vec3(0.0f), glm::vec3(0.0f), roughness)).g + 20);
}

TEST_F(Materials, SpecularTexturesScaleTheSpecularAndItsColour) {
    // KHR_materials_specular's textures: specular = specularFactor × specularTexture's A,
    // specularColor = specularColorFactor × specularColorTexture's RGB (sRGB-decoded), then
    // F0 = min(((ior − 1) / (ior + 1))² · specularColor, 1) · specular and F90 = specular, under
    // one light (the same light loop as IorAndSpecularSetTheFresnelReflectance's).
    const glm::u8vec4 strength[4] = {{0, 0, 0, 255}, {0, 0, 0, 128}, {0, 0, 0, 0}, {0, 0, 0, 200}};
    const glm::u8vec4 tint[4] = {{255, 255, 255, 255}, {255, 128, 64, 255}, {0, 255, 0, 255}, {128, 128, 255, 255}};
    const glm::vec3 colour_factor{1.0f, 0.8f, 0.6f};
    constexpr float kSpecularFactor = 0.9f, kIor = 2.0f, roughness = 0.35f;
    const glm::vec3 base{0.3f, 0.35f, 0.4f};
    const json material = {
        {"pbrMetallicRoughness", {{"baseColorFactor", {base.r, base.g, base.b, 1}}, {"metallicFactor", 0}, {"roughnessFactor", roughness}}},
        {"extensions",
         {{"KHR_materials_ior", {{"ior", kIor}}},
          {"KHR_materials_specular", {{"specularFactor", kSpecularFactor},
                                      {"specularColorFactor", {colour_factor.r, colour_factor.g, colour_factor.b}},
                                      {"specularTexture", {{"index", 0}}},
                                      {"specularColorTexture", {{"index", 1}}}}}}}};
    const std::string model = write("specular-maps.gltf", quadGltf(material, {writeImage("strength.png", quadrants(strength)),
                                                                             writeImage("tint.png", quadrants(tint))}));
    const Scene scene = parse(quadScene(model, glm::vec3(0.0f), kLight).dump());
    ASSERT_GE(scene.objects.at(0).parts.at(0).material.specular_texture, 0);
    ASSERT_GE(scene.objects.at(0).parts.at(0).material.specular_color_texture, 0);
    const float r = (kIor - 1.0f) / (kIor + 1.0f);
    const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
        const glm::vec2 uv = gltf_quad::uvAt(xy);
        if (!insideQuadrant(uv)) return false;
        const int q = quadrantOf(uv);
        const float specular = kSpecularFactor * strength[q].a / 255.0f;
        const glm::vec3 f0 = glm::min(glm::vec3(r * r) * colour_factor * srgbDecode(tint[q]), glm::vec3(1.0f)) * specular;
        out = directLitWith(base, xy, f0, glm::vec3(specular), roughness);
        return true;
    };
    for (const bool tracer : {false, true}) {
        const Comparison c = compare(tracer ? traced(scene) : render(scene, kW, kH), scene.camera, expected, tracer ? 3 : kTolerance);
        EXPECT_GT(c.compared, 2000);
        EXPECT_EQ(c.wrong, 0) << (tracer ? "tracer" : "rasterizer") << ": worst " << c.worst << "; first " << c.first_wrong;
    }
}

// ---- KHR_materials_clearcoat --------------------------------------------------------------------

TEST_F(Materials, ClearcoatAddsTheCoatsFresnelReflectionOverTheBase) {
    // A base without a specular lobe of its own (specularFactor 0: F0 = F90 = 0), so that what
    // reflects is the coat alone: base · (1 − c · Fc) + c · coat, Fc = 0.04 + 0.96 (1 − n·v)⁵
    // (KHR_materials_clearcoat's fresnel_coat with the coat's F0 0.04).
    const glm::vec3 base{0.5f, 0.3f, 0.2f};
    constexpr float coat = 0.8f;
    const auto quad = [&](float coat_roughness, glm::vec3 base) {
        const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {base.r, base.g, base.b, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}},
                               {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0}}},
                                               {"KHR_materials_clearcoat", {{"clearcoatFactor", coat}, {"clearcoatRoughnessFactor", coat_roughness}}}}}};
        return write("coat.gltf", quadGltf(material));
    };
    const auto fresnelCoat = [](glm::vec2 xy) {
        const float n_dot_v = glm::normalize(glm::vec3(0, 0, 3) - glm::vec3(xy, 0)).z;
        return 0.04f + 0.96f * std::pow(1.0f - n_dot_v, 5.0f);
    };
    // A uniform environment L, a sharp coat: the coat reflects L with the split-sum's Fresnel,
    // which for roughness 0 is Fc itself; the base gives base · L. A dark base, so that the
    // coat's few per cent are most of the pixel.
    const glm::vec3 ambient{0.8f, 0.8f, 0.85f};
    const glm::vec3 L = fromDisplay(ambient);
    const glm::vec3 dark{0.03f, 0.02f, 0.01f};
    const Scene sharp = parse(quadScene(quad(0.0f, dark), ambient).dump());
    ASSERT_FLOAT_EQ(sharp.objects.at(0).parts.at(0).material.clearcoat, coat);
    const auto sharp_expected = [&](glm::vec2 xy, glm::vec3& out) {
        const float fc = fresnelCoat(xy);
        out = dark * L * (1.0f - coat * fc) + coat * fc * L;
        return true;
    };
    // One light, a black environment, a rougher coat: the coat's GGX highlight over the diffuse.
    const Scene lit = parse(quadScene(quad(0.3f, base), glm::vec3(0.0f), kLight).dump());
    const auto lit_expected = [&](glm::vec2 xy, glm::vec3& out) {
        const float fc = fresnelCoat(xy);
        out = directLitWith(base, xy, glm::vec3(0.0f), glm::vec3(0.0f), 1.0f) * (1.0f - coat * fc) +
              coat * directLitWith(glm::vec3(0.0f), xy, glm::vec3(0.04f), glm::vec3(1.0f), 0.3f);
        return true;
    };
    for (const bool tracer : {false, true}) {
        for (const auto& [scene, expected] : {std::pair{&sharp, std::function<bool(glm::vec2, glm::vec3&)>(sharp_expected)},
                                              std::pair{&lit, std::function<bool(glm::vec2, glm::vec3&)>(lit_expected)}}) {
            const Comparison r = compare(tracer ? traced(*scene) : render(*scene, kW, kH), scene->camera, expected, tracer ? 3 : kTolerance);
            EXPECT_GT(r.compared, 4000);
            EXPECT_EQ(r.wrong, 0) << (scene == &sharp ? "environment" : "light") << (tracer ? " (tracer)" : "") << ": worst "
                                  << r.worst << "; first " << r.first_wrong;
        }
    }
}

TEST_F(Materials, ClearcoatTexturesScaleTheCoatAndItsRoughnessAndTiltItsNormal) {
    // The coat alone over a black base without a specular lobe (specularFactor 0), in a uniform
    // environment L, seen at a grazing angle so that the Fresnel term varies: the pixel is
    // c · F_env(n_c·v, r_c) · L, F_env = 0.04 + (max(1 − r_c, 0.04) − 0.04)(1 − n_c·v)⁵ (the
    // split sum's roughness-aware Schlick; at r_c = 0, Fc itself). KHR_materials_clearcoat:
    // c = clearcoatFactor × clearcoatTexture's R, r_c = clearcoatRoughnessFactor ×
    // clearcoatRoughnessTexture's G, n_c the clearcoatNormalTexture's normal in the quad's frame
    // (tangent +x, bitangent +y: the quad's v runs down the image, glTF's bitangent up it).
    const glm::vec3 ambient{0.8f, 0.8f, 0.85f};
    const glm::vec3 L = fromDisplay(ambient);
    const auto fEnv = [](glm::vec3 n, glm::vec3 v, float roughness) {
        const float n_dot_v = std::max(glm::dot(n, v), 1e-4f);
        return 0.04f + (std::max(1.0f - roughness, 0.04f) - 0.04f) * std::pow(1.0f - n_dot_v, 5.0f);
    };
    const glm::vec3 eye{0.0f, -2.6f, 1.1f};
    const auto sceneWith = [&](const json& coat, const std::string& image) {
        const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}},
                               {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0}}}, {"KHR_materials_clearcoat", coat}}}};
        json s = quadScene(write("coat-maps.gltf", quadGltf(material, {image}, {},
                                                            {{"extensionsUsed", {"KHR_materials_specular", "KHR_materials_clearcoat"}}})),
                           ambient);
        s["camera"] = {{"position", {eye.x, eye.y, eye.z}}, {"target", {0, 0, 0}}, {"fov_y", 50}, {"near", 0.1}, {"far", 100}};
        return parse(s.dump());
    };
    const auto check = [&](const char* what, const Scene& scene, const std::function<void(glm::u8vec4, glm::vec3&, float&, float&)>& texel,
                           const glm::u8vec4 (&colours)[4], bool tracer) {
        const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
            const glm::vec2 uv = gltf_quad::uvAt(xy);
            if (!insideQuadrant(uv)) return false;
            glm::vec3 n{0, 0, 1};
            float coat = 1.0f, roughness = 0.0f;
            texel(colours[quadrantOf(uv)], n, coat, roughness);
            out = coat * fEnv(n, glm::normalize(eye - glm::vec3(xy, 0.0f)), roughness) * L;
            return true;
        };
        const Comparison r = compare(tracer ? traced(scene) : render(scene, kW, kH), scene.camera, expected, tracer ? 3 : kTolerance);
        EXPECT_GT(r.compared, 1500) << what;
        EXPECT_EQ(r.wrong, 0) << what << (tracer ? " (tracer)" : "") << ": worst " << r.worst << "; first " << r.first_wrong;
    };
    // clearcoatTexture: R scales the factor (0.9 here).
    {
        const glm::u8vec4 colours[4] = {{255, 0, 0, 255}, {128, 255, 255, 255}, {0, 255, 255, 255}, {64, 0, 0, 255}};
        const Scene scene = sceneWith({{"clearcoatFactor", 0.9}, {"clearcoatTexture", {{"index", 0}}}},
                                      writeImage("coat.png", quadrants(colours)));
        ASSERT_GE(scene.objects.at(0).parts.at(0).material.clearcoat_texture, 0);
        for (const bool tracer : {false, true})
            check("clearcoatTexture", scene, [](glm::u8vec4 c, glm::vec3&, float& coat, float&) { coat = 0.9f * c.r / 255.0f; },
                  colours, tracer);
    }
    // clearcoatRoughnessTexture: G scales the factor (1 here). The rasterizer only: at a rough
    // coat the reference integrates the GGX lobe, which the split sum approximates.
    {
        const glm::u8vec4 colours[4] = {{255, 0, 0, 255}, {0, 96, 255, 255}, {0, 255, 0, 255}, {255, 192, 0, 255}};
        const Scene scene = sceneWith({{"clearcoatFactor", 1}, {"clearcoatRoughnessFactor", 1}, {"clearcoatRoughnessTexture", {{"index", 0}}}},
                                      writeImage("coat-roughness.png", quadrants(colours)));
        ASSERT_GE(scene.objects.at(0).parts.at(0).material.clearcoat_roughness_texture, 0);
        check("clearcoatRoughnessTexture", scene, [](glm::u8vec4 c, glm::vec3&, float&, float& roughness) { roughness = c.g / 255.0f; },
              colours, false);
    }
    // clearcoatNormalTexture: the coat's normal, (2c − 1) with X and Y scaled by its scale.
    {
        const glm::u8vec4 colours[4] = {{128, 128, 255, 255}, {128, 40, 200, 255}, {200, 128, 220, 255}, {90, 180, 230, 255}};
        constexpr float kScale = 0.8f;
        const Scene scene = sceneWith({{"clearcoatFactor", 1}, {"clearcoatNormalTexture", {{"index", 0}, {"scale", kScale}}}},
                                      writeImage("coat-normal.png", quadrants(colours)));
        ASSERT_GE(scene.objects.at(0).parts.at(0).material.clearcoat_normal_texture, 0);
        const auto normal = [&](glm::u8vec4 c, glm::vec3& n, float&, float&) {
            const glm::vec3 m = glm::vec3(c) / 255.0f * 2.0f - 1.0f;
            n = glm::normalize(glm::vec3(m.x * kScale, m.y * kScale, m.z));
        };
        for (const bool tracer : {false, true}) check("clearcoatNormalTexture", scene, normal, colours, tracer);
    }
}

// Khronos' ClearCoatTest (assimp-testmodels): its coated spheres and labels load with their
// factors, and under a bright sky a coat adds its reflection on top: each coated part, drawn
// with its coat removed, is darker.
TEST(RealFiles, ClearCoatTestsCoatsReflect) {
    const std::string path = "/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf";
    if (!fs::exists(path)) GTEST_SKIP() << path << " not installed (Debian package assimp-testmodels)";
    json s = quadScene(path, glm::vec3(0.9f));
    s["camera"] = {{"position", {0, 0, 14}}, {"target", {0, 0, 0}}, {"fov_y", 45}, {"near", 0.1}, {"far", 100}};
    const Scene scene = parse(s.dump());
    Scene uncoated = scene;
    int coated = 0;
    for (MeshPart& part : uncoated.objects[0].parts)
        if (part.material.clearcoat > 0.0f) {
            ++coated;
            part.material.clearcoat = 0.0f;
        }
    EXPECT_GE(coated, 6);
    constexpr int w = 320, h = 240;
    const Image with = render(scene, w, h), without = render(uncoated, w, h);
    long brighter = 0, darker = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int d = int(with.at(x, y).g) - int(without.at(x, y).g);
            if (d > 2) ++brighter;
            if (d < -2) ++darker;
        }
    EXPECT_GT(brighter, 500);
    EXPECT_LT(darker, brighter / 20);
}

// ---- the scene format's keys -------------------------------------------------------------------

TEST(SceneMaterials, AlphaIorAndClearcoatKeysReachTheMaterial) {
    // An unlit blended quad half over an unlit one: where they overlap, 0.4 · front + 0.6 · back
    // in radiance (straight alpha), elsewhere each alone.
    const glm::vec3 front{0.9f, 0.2f, 0.1f}, back{0.1f, 0.3f, 0.9f};
    const json s = {{"camera", {{"position", {0, 0, 3}}, {"target", {0, 0, 0}}, {"fov_y", 50}}},
                    {"environment", {{"color", {0, 0, 0}}}},
                    {"objects", {{{"name", "front"}, {"shape", "quad"}, {"size", {1, 1}}, {"transform", {{"translate", {-0.3, 0, 0.5}}}},
                                  {"material", {{"color", {front.r, front.g, front.b}}, {"unlit", true}, {"alpha", 0.4},
                                                {"alpha_mode", "blend"}, {"ior", 1.4}, {"clearcoat", 0.5}, {"clearcoat_roughness", 0.2},
                                                {"alpha_cutoff", 0.3}}}},
                                 {{"name", "back"}, {"shape", "quad"}, {"size", {1, 1}}, {"transform", {{"translate", {0.3, 0, 0}}}},
                                  {"material", {{"color", {back.r, back.g, back.b}}, {"unlit", true}}}}}},
                    {"render", {{"msaa", 1}}}};
    const Scene scene = parse(s.dump());
    const Material& m = scene.objects.at(0).parts.at(0).material;
    EXPECT_EQ(m.alpha_mode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(m.alpha, 0.4f);
    EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.3f);
    EXPECT_FLOAT_EQ(m.ior, 1.4f);
    EXPECT_FLOAT_EQ(m.clearcoat, 0.5f);
    EXPECT_FLOAT_EQ(m.clearcoat_roughness, 0.2f);
    json unlit_front = s;
    unlit_front["objects"][0]["material"].erase("clearcoat");  // unlit ignores it anyway
    const Scene blend = parse(unlit_front.dump());
    const Image image = render(blend, kW, kH);
    const glm::vec2 overlap = project(blend.camera, kW, kH, {0.0f, 0.0f, 0.5f});
    const glm::vec2 front_only = project(blend.camera, kW, kH, {-0.65f, 0.0f, 0.5f});
    const glm::vec3 rf = fromDisplay(front), rb = fromDisplay(back);
    // Behind the front quad at (0, 0, 0.5) the ray meets the back quad at x ≈ 0 · 3 / 2.5 = 0: inside it.
    EXPECT_LE(maxChannelDifference(pixelAt(image, overlap), toDisplayBytes(0.4f * rf + 0.6f * rb)), kTolerance);
    EXPECT_LE(maxChannelDifference(pixelAt(image, front_only), toDisplayBytes(0.4f * rf)), kTolerance);
    json bad = s;
    bad["objects"][0]["material"]["alpha_mode"] = "glass";
    try {
        parse(bad.dump());
        ADD_FAILURE() << "alpha_mode 'glass' loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "objects[0].material.alpha_mode");
    }
}

// ---- samplers ------------------------------------------------------------------------------------

// glTF 2.0 §3.8.4: a 2 × 2 emissive texture read at uv 0..2 (TEXCOORD_1 = 2 · TEXCOORD_0) through
// each wrap mode, the expected texel worked out here per mode for two texels: REPEAT runs 0 1 0 1,
// CLAMP_TO_EDGE 0 1 1 1, MIRRORED_REPEAT 0 1 1 0 over the four half-units of uv.
constexpr int kRepeat = 10497, kClamp = 33071, kMirrored = 33648, kNearest = 9728, kLinear = 9729;
int twoTexelIndex(int i, int wrap) {
    const int m = ((i % 4) + 4) % 4;
    if (wrap == kClamp) return std::clamp(i, 0, 1);
    if (wrap == kMirrored) return m == 0 || m == 3 ? 0 : 1;
    return m % 2;
}
// One axis of the lookup: texels and the second one's weight (GL_NEAREST: the texel the
// coordinate lies in; GL_LINEAR: the two whose centres, at (i + ½) / 2, lie around it).
struct AxisTaps {
    int i0, i1;
    float a;
};
AxisTaps axisTaps(float s, int wrap, int filter) {
    if (filter == kNearest) {
        const int i = twoTexelIndex(int(std::floor(2.0f * s)), wrap);
        return {i, i, 0.0f};
    }
    const float u = 2.0f * s - 0.5f, f = std::floor(u);
    return {twoTexelIndex(int(f), wrap), twoTexelIndex(int(f) + 1, wrap), u - f};
}
// Distance of a coordinate from the nearest texel boundary (multiples of ½), in uv.
float boundaryDistance(float s) { return std::abs(s * 2.0f - std::round(s * 2.0f)) * 0.5f; }

TEST_F(Materials, SamplerWrapAndMagnificationFilterPickTheTexels) {
    const glm::u8vec4 texels[2][2] = {{{230, 40, 40, 255}, {40, 220, 60, 255}},    // row 0: (0, 0), (1, 0)
                                      {{50, 60, 230, 255}, {210, 200, 60, 255}}};  // row 1
    const Image image = makeImage(2, [&](int x, int y) { return texels[y][x]; });
    const std::string file = writeImage("two.png", image);
    // Corner order (−1,−1), (1,−1), (1,1), (−1,1): uv = 2 · ((x + 1) / 2, (1 − y) / 2).
    const gltf_quad::Attribute uv1{"TEXCOORD_1", "VEC2", 5126, {0, 2, 2, 2, 2, 0, 0, 0}};
    struct Case {
        const char* name;
        int wrap_s, wrap_t, mag, min;
    };
    const Case cases[] = {{"repeat, nearest", kRepeat, kRepeat, kNearest, kNearest},
                          {"clamp, nearest", kClamp, kClamp, kNearest, kNearest},
                          {"mirrored, nearest", kMirrored, kMirrored, kNearest, 9984},
                          {"repeat, linear", kRepeat, kRepeat, kLinear, kLinear},
                          {"clamp s, mirrored t, linear", kClamp, kMirrored, kLinear, 9987}};
    for (const Case& c : cases) {
        const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}},
                               {"emissiveFactor", {1, 1, 1}},
                               {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}}};
        const json top = {{"samplers", {{{"wrapS", c.wrap_s}, {"wrapT", c.wrap_t}, {"magFilter", c.mag}, {"minFilter", c.min}}}},
                          {"textures", {{{"source", 0}, {"sampler", 0}}}}};
        const Scene scene = parse(quadScene(write("sampled.gltf", quadGltf(material, {file}, {uv1}, top))).dump());
        bool tracing = false;
        const auto expected = [&](glm::vec2 xy, glm::vec3& out) {
            const glm::vec2 uv = 2.0f * gltf_quad::uvAt(xy);
            // Nearest: away from texel boundaries, where a pixel's (or a traced sample's) texel is certain.
            if (c.mag == kNearest && std::min(boundaryDistance(uv.x), boundaryDistance(uv.y)) < 0.06f) return false;
            // Linear, traced: away from the texel centres too, where the bilinear ramp bends and the
            // mean over a pixel's samples is not its centre's value (a pixel is 0.023 in uv).
            if (c.mag == kLinear && tracing && std::min(boundaryDistance(uv.x + 0.25f), boundaryDistance(uv.y + 0.25f)) < 0.03f)
                return false;
            const AxisTaps s = axisTaps(uv.x, c.wrap_s, c.mag), t = axisTaps(uv.y, c.wrap_t, c.mag);
            const auto texel = [&](int x, int y) { return srgbDecode(texels[y][x]); };  // sRGB, decoded before filtering
            out = glm::mix(glm::mix(texel(s.i0, t.i0), texel(s.i1, t.i0), s.a), glm::mix(texel(s.i0, t.i1), texel(s.i1, t.i1), s.a), t.a);
            return true;
        };
        // The linear cases change by some 9 levels a pixel: the tracer's samples, stratified over
        // the pixel, must average to its centre's value closely, so it takes 16.
        TraceOptions options;
        options.samples_per_pixel = 16;
        for (const bool tracer : {false, true}) {
            tracing = tracer;
            const Image image = tracer ? displayImage(traceImage(scene, kW, kH, options).radiance) : render(scene, kW, kH);
            const Comparison r = compare(image, scene.camera, expected, tracer ? 3 : kTolerance);
            EXPECT_GT(r.compared, 1500) << c.name;
            EXPECT_EQ(r.wrong, 0) << c.name << (tracer ? " (tracer)" : "") << ": worst " << r.worst << "; first " << r.first_wrong;
        }
    }
}

TEST_F(Materials, MinificationReadsMipmapsOnlyWhereTheMinFilterSaysSo) {
    // A one-texel black and white checker, 64 × 64, repeated 16 times across the quad: a dozen
    // texels a pixel. NEAREST reads level 0 (each pixel black or white, texels aliased);
    // LINEAR_MIPMAP_LINEAR reads levels where the checker has averaged to grey.
    const Image checker = makeImage(64, [](int x, int y) {
        const std::uint8_t v = (x + y) % 2 ? 255 : 0;
        return glm::u8vec4(v, v, v, 255);
    });
    const std::string file = writeImage("checker.png", checker);
    const gltf_quad::Attribute uv1{"TEXCOORD_1", "VEC2", 5126, {0, 16, 16, 16, 16, 0, 0, 0}};
    const glm::u8vec3 black = toDisplayBytes(glm::vec3(0.0f)), white = toDisplayBytes(glm::vec3(1.0f));
    for (const int min : {kNearest, 9987}) {
        const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}},
                               {"emissiveFactor", {1, 1, 1}},
                               {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}}};
        const json top = {{"samplers", {{{"magFilter", kNearest}, {"minFilter", min}}}}, {"textures", {{{"source", 0}, {"sampler", 0}}}}};
        const Scene scene = parse(quadScene(write("checker.gltf", quadGltf(material, {file}, {uv1}, top))).dump());
        EXPECT_EQ(textureLevels(scene.sampler(0), 64, 64), min == kNearest ? 1 : 7);
        const Image image = render(scene, kW, kH);
        int pixels = 0, binary = 0, blacks = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                glm::vec2 xy;
                if (!quadPoint(scene.camera, x, y, xy)) continue;
                ++pixels;
                const bool is_black = maxChannelDifference(image.at(x, y), black) <= kTolerance;
                binary += is_black || maxChannelDifference(image.at(x, y), white) <= kTolerance;
                blacks += is_black;
            }
        ASSERT_GT(pixels, 2000);
        if (min == kNearest) {
            EXPECT_EQ(binary, pixels) << "level 0 only: every pixel one texel's colour";
            EXPECT_GT(blacks, pixels / 4);
            EXPECT_LT(blacks, pixels * 3 / 4);
        } else {
            EXPECT_EQ(binary, 0) << "mipmapped: the checker averages to grey";
        }
    }
}

TEST(Samplers, GltfSamplersReachTheScenesTexturesAndAnImageWithTwoSamplersIsHeldTwice) {
    const fs::path dir = freshTestDir("speculum_samplers_");
    writePng(gltf_quad::makeImage(2, [](int, int) { return glm::u8vec4(255); }), (dir / "w.png").string());
    // Base colour and emissive textures on one image with different samplers; occlusion shares the first.
    const json material = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                           {"emissiveTexture", {{"index", 1}}},
                           {"occlusionTexture", {{"index", 2}}}};
    const json top = {{"samplers", {{{"wrapS", kClamp}, {"wrapT", kMirrored}, {"magFilter", kNearest}, {"minFilter", 9985}},
                                    {{"minFilter", kLinear}}}},
                      {"textures", {{{"source", 0}, {"sampler", 0}}, {{"source", 0}, {"sampler", 1}}, {{"source", 0}, {"sampler", 0}}}}};
    gltf_quad::writeText(dir / "m.gltf", quadGltf(material, {"w.png"}, {}, top));
    const Scene scene = parse(R"({"objects": [{"name": "m", "shape": "mesh", "model": ")" + (dir / "m.gltf").string() + R"("}]})");
    const Material& m = scene.objects.at(0).parts.at(0).material;
    ASSERT_EQ(scene.textures.size(), 2u);
    EXPECT_EQ(m.occlusion_texture, m.base_color_texture);
    EXPECT_NE(m.emissive_texture, m.base_color_texture);
    const TextureSampler a = scene.sampler(m.base_color_texture), b = scene.sampler(m.emissive_texture);
    EXPECT_EQ(a.wrap_s, TextureWrap::ClampToEdge);
    EXPECT_EQ(a.wrap_t, TextureWrap::MirroredRepeat);
    EXPECT_EQ(a.mag_filter, TextureFilter::Nearest);
    EXPECT_EQ(a.min_filter, TextureFilter::Linear);
    EXPECT_TRUE(a.mipmaps);
    EXPECT_EQ(a.mipmap_filter, TextureFilter::Nearest);  // 9985 LINEAR_MIPMAP_NEAREST
    EXPECT_EQ(b.wrap_s, TextureWrap::Repeat);            // glTF's default
    EXPECT_EQ(b.mag_filter, TextureFilter::Linear);       // undefined: linear
    EXPECT_FALSE(b.mipmaps);                              // LINEAR: level 0 alone
}

// Meshes of few triangles take their material's constants flat from their vertices
// (FLAT_MATERIAL), dense ones as uniforms: the same materials must shade the same pixels either
// way, in the camera's view, in a mirror's reflection and surface, and in a layered probe's faces.
// The mirrors' blends (tint, reflectivity, Fresnel) come flat too; with one light so do the eye
// and the light for every surface (FLAT_VIEW), with two for all but the mirrors' (common.glsl).
TEST(FlatMaterials, MaterialsShadeTheSameFlatFromTheVerticesAsFromUniforms) {
    const std::string point_light = R"({"type": "point", "position": [1.5, 3, 2], "intensity": 12})";
    const std::string sun = R"({"type": "directional", "direction": [-0.3, -1, -0.5], "intensity": 0.8})";
    for (const std::string& lights : {point_light, point_light + ", " + sun}) {
        SCOPED_TRACE("lights: " + lights);
        const std::string scene_json = R"({
          "camera": {"position": [0, 1.6, 4.5], "target": [0, 0.4, 0], "fov_y": 45},
          "environment": {"color": [0.25, 0.3, 0.4]},
          "lights": [)" + lights + R"(],
          "objects": [
            {"name": "ball", "shape": "sphere", "radius": 0.6, "transform": {"translate": [-0.5, 0.7, 0]},
             "material": {"color": [0.8, 0.35, 0.2], "metallic": 0.3, "roughness": 0.45, "emissive": [0.05, 0.02, 0.0]}},
            {"name": "chrome", "shape": "box", "size": [0.5, 0.5, 0.5], "transform": {"translate": [0.8, 0.35, 0.3]},
             "material": {"color": [0.9, 0.9, 0.9], "metallic": 1, "roughness": 0.1},
             "probe": {"resolution": 32, "update": "every_frame"}},
            {"name": "floor", "shape": "quad", "size": [6, 6], "transform": {"rotate": [-90, 0, 0]},
             "material": {"color": [0.3, 0.3, 0.35], "roughness": 0.6},
             "mirror": {"reflectivity": 0.6, "tint": [0.9, 0.75, 1.0], "fresnel": true}},
            {"name": "wall", "shape": "quad", "size": [4, 1.2], "transform": {"translate": [0, 0.9, -1.5]},
             "material": {"color": [0.2, 0.25, 0.2], "roughness": 0.3},
             "mirror": {"method": "texture", "reflectivity": 0.5, "tint": [1.0, 0.85, 0.7]}}
          ],
          "render": {"msaa": 1, "probe_mode": "layered"}
        })";
        const Scene flat = parse(scene_json);
        // Every mesh's triangles repeated past the limit: each copy draws the same depths, so LESS
        // keeps the first, and the materials arrive as uniforms.
        Scene uniforms = flat;
        for (Mesh& mesh : uniforms.meshes) {
            const std::vector<std::uint32_t> once = mesh.indices;
            const std::size_t triangles = once.size() / 3;
            ASSERT_LE(triangles, static_cast<std::size_t>(kFlatMaterialMaxTriangles)) << "the scene's meshes must be flat ones";
            while (mesh.indices.size() / 3 <= static_cast<std::size_t>(kFlatMaterialMaxTriangles))
                mesh.indices.insert(mesh.indices.end(), once.begin(), once.end());
        }
        constexpr int w = 240, h = 160;
        render(flat, w, h);  // the probe's first capture, as the second render's
        const Image a = render(flat, w, h);
        render(uniforms, w, h);
        const Image b = render(uniforms, w, h);
        // Something to compare: the ball, the box and the reflections differ from the sky.
        const glm::u8vec3 sky = toDisplayBytes(fromDisplay(glm::vec3(0.25f, 0.3f, 0.4f)));
        EXPECT_GT(w * h - findColor(a, sky, 8).count, w * h / 4);
        int differing = 0;
        for (std::size_t p = 0; p < a.rgba.size(); p += 4)
            differing += !std::equal(a.rgba.begin() + p, a.rgba.begin() + p + 4, b.rgba.begin() + p);
        EXPECT_EQ(differing, 0);
    }
}

}  // namespace
}  // namespace speculum::test
