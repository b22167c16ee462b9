// Normal maps in the rasterizer, against n·l worked out from the map's texels and the quad's UV
// layout (tests/unit/normal_map_card.hpp): the card seen directly, turned about its normal (a
// wrong tangent shows), and seen in a planar mirror (the reflection's det −1 must flip the
// bitangent's sign).
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "../unit/normal_map_card.hpp"
#include "../unit/test_dir.hpp"
#include "render/display.hpp"
#include "render_fixture.hpp"

namespace speculum::test {
namespace {

namespace card = normal_map_card;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kW = 160, kH = 120;
// Two 8-bit levels: llvmpipe's float precision and filtering of the 8-bit map.
constexpr int kTolerance = 2;

// The map written as a PNG, once per test program.
std::string mapPath() {
    static const std::string path = [] {
        const fs::path p = processTestDir() / "normal_map.png";
        writePng(card::map(), p.string());
        return p.string();
    }();
    return path;
}

struct Comparison {
    int compared = 0, wrong = 0, worst = 0;
    std::string first_wrong;
};

// Each pixel whose expected radiance `expected(x, y, out)` gives, against the render.
template <typename Expected>
Comparison compare(const Image& image, Expected expected) {
    Comparison c;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            float radiance = 0.0f;
            if (!expected(x, y, radiance)) continue;
            const glm::u8vec3 want = toDisplayBytes(glm::vec3(radiance));
            const int difference = maxChannelDifference(image.at(x, y), want);
            ++c.compared;
            c.worst = std::max(c.worst, difference);
            if (difference > kTolerance && c.wrong++ == 0)
                c.first_wrong = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): got " +
                                std::to_string(image.at(x, y).r) + ", expected " + std::to_string(want.r);
        }
    return c;
}

void expectShadedAsTheMapSays(float rotate_z_deg) {
    const Scene scene = parse(card::scene(mapPath(), rotate_z_deg).dump());
    ASSERT_GE(scene.objects.at(0).parts.at(0).material.normal_texture, 0);
    const Image image = render(scene, kW, kH);
    const Comparison c = compare(image, [&](int x, int y, float& out) {
        const Ray ray = pixelRay(scene.camera, kW, kH, x, y);
        return card::expectedAlong(ray.origin, ray.direction, rotate_z_deg, out);
    });
    EXPECT_GT(c.compared, 2000);
    EXPECT_EQ(c.wrong, 0) << "worst " << c.worst << " levels; first " << c.first_wrong;
}

TEST(NormalMap, AQuadShadesAsItsMapsNormalsSay) { expectShadedAsTheMapSays(0.0f); }

TEST(NormalMap, AQuadTurnedAboutItsNormalShadesAsItsMapSays) {
    // Turned 90°, the map's +X points along world +y: its tangent must turn with it.
    expectShadedAsTheMapSays(90.0f);
    expectShadedAsTheMapSays(-135.0f);
}

// The KHR_texture_transforms of the map that the transform tests apply: a turn with a uniform
// scale and an offset, and a turn with a mirroring scale (det < 0 flips the bitangent).
inline std::vector<card::MapTransform> mapTransforms() {
    return {{1.0f, glm::vec2(1.5f), {0.2f, -0.1f}}, {-2.3f, {-1.0f, 1.0f}, {0.0f, 0.3f}}};
}

TEST(NormalMap, ATransformedMapTurnsItsNormalsWithIt) {
    // KHR_texture_transform turns and scales the map on the card; its bumps turn with it, so the
    // frame the map is decoded in is ∂P/∂u', not the mesh's ∂P/∂u.
    for (const card::MapTransform& t : mapTransforms()) {
        Scene scene = parse(card::scene(mapPath()).dump());
        scene.objects.at(0).parts.at(0).material.normal_uv = TextureTransform{t.offset, t.rotation, t.scale};
        const Image image = render(scene, kW, kH);
        const Comparison c = compare(image, [&](int x, int y, float& out) {
            const Ray ray = pixelRay(scene.camera, kW, kH, x, y);
            return card::expectedAlong(ray.origin, ray.direction, 0.0f, out, 0.0f, t);
        });
        EXPECT_GT(c.compared, 1500) << "rotation " << t.rotation;
        EXPECT_EQ(c.wrong, 0) << "rotation " << t.rotation << ": worst " << c.worst << " levels; first " << c.first_wrong;
    }
}

TEST(NormalMap, NormalScrollMovesTheMapAcrossTheCard) {
    // Half a tile a second, after one second: the halves have changed places.
    json s = card::scene(mapPath());
    s["objects"][0]["animate"] = {{"normal_scroll", {0.5, 0}}};
    Scene scene = parse(s.dump());
    scene.animate(1.0);
    const Image image = render(scene, kW, kH);
    const Comparison c = compare(image, [&](int x, int y, float& out) {
        const Ray ray = pixelRay(scene.camera, kW, kH, x, y);
        return card::expectedAlong(ray.origin, ray.direction, 0.0f, out, 0.5f);
    });
    EXPECT_GT(c.compared, 2000);
    EXPECT_EQ(c.wrong, 0) << "worst " << c.worst << " levels; first " << c.first_wrong;
}

TEST(NormalMap, TheMapDoesSomething) {
    // The same card without its map: flat n·l everywhere, which differs from the mapped one by
    // far more than the tolerance on both halves (so the tests above cannot pass by accident).
    json flat = card::scene(mapPath());
    flat["objects"][0]["material"].erase("normal_texture");
    const Scene scene = parse(flat.dump());
    const Image image = render(scene, kW, kH);
    const Comparison c = compare(image, [&](int x, int y, float& out) {
        const Ray ray = pixelRay(scene.camera, kW, kH, x, y);
        return card::expectedAlong(ray.origin, ray.direction, 0.0f, out);
    });
    EXPECT_GT(c.wrong, c.compared * 9 / 10) << "worst " << c.worst;
    // normal_scale 0 leaves only the map's Z: the flat card again (glTF 2.0 §3.9.3).
    json unscaled = card::scene(mapPath());
    unscaled["objects"][0]["material"]["normal_scale"] = 0;
    EXPECT_LT(meanDifference(render(parse(unscaled.dump()), kW, kH), image), 0.05);
}

TEST(NormalMap, AQuadSeenInAPlanarMirrorShadesAsItsMapSays) {
    // A perfect mirror floor (reflectivity 1, black surface) under the card: each mirror pixel is
    // the card's radiance along the reflected ray, which only a bitangent whose sign follows the
    // reflection's det −1 gives (otherwise the half leaning up the image leans the wrong way).
    constexpr float kFloor = -1.3f;
    json s = card::scene(mapPath());
    s["camera"]["position"] = {0, 0.3, 4};
    s["camera"]["target"] = {0, -2.6, 0};
    s["objects"].push_back({{"name", "floor"},
                            {"shape", "quad"},
                            {"size", {6, 6}},
                            {"transform", {{"translate", {0, kFloor, 0}}, {"rotate", {-90, 0, 0}}}},
                            {"material", {{"color", {0, 0, 0}}, {"unlit", true}}},
                            {"mirror", {{"reflectivity", 1}}}});
    const Scene scene = parse(s.dump());
    const Image image = render(scene, kW, kH);
    const Comparison c = compare(image, [&](int x, int y, float& out) {
        const Ray ray = pixelRay(scene.camera, kW, kH, x, y);
        if (!(ray.direction.y < 0.0f)) return false;
        const float t_floor = (kFloor - ray.origin.y) / ray.direction.y;
        const glm::vec3 f = ray.origin + t_floor * ray.direction;
        if (std::abs(f.x) > 2.9f || std::abs(f.z) > 2.9f) return false;
        // Pixels that see the card itself before the floor are the direct view, not the mirror's.
        const float t_card = -ray.origin.z / ray.direction.z;
        const glm::vec3 p = ray.origin + t_card * ray.direction;
        if (t_card < t_floor && std::abs(p.x) < 1.05f && std::abs(p.y) < 1.05f) return false;
        const glm::vec3 r{ray.direction.x, -ray.direction.y, ray.direction.z};
        return card::expectedAlong(f, r, 0.0f, out);
    });
    EXPECT_GT(c.compared, 500);
    EXPECT_EQ(c.wrong, 0) << "worst " << c.worst << " levels; first " << c.first_wrong;
}

}  // namespace
}  // namespace speculum::test
