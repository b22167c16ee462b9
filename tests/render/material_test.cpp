// glTF material features on a generated quad (gltf_quad.hpp), each against what its definition
// predicts from the quad's UV layout and the texels written, in the rasterizer and, where the
// reference tracer shades the feature too, in the tracer.
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "../unit/test_dir.hpp"
#include "gltf_quad.hpp"
#include "render/display.hpp"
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
    return std::abs(p.x) < 1.0f && std::abs(p.y) < 1.0f;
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

}  // namespace
}  // namespace speculum::test
