// Normal maps without GL: generated tangents (unit, orthogonal to the normal, their handedness
// following the UVs, finite on degenerate input), the scene keys and their errors, the scroll of
// animate.normal_scroll, glTF's normalTexture, and the reference tracer shading the card of
// normal_map_card.hpp as its map says.
#include <gtest/gtest.h>

#include "test_dir.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "gltf_writer.hpp"
#include "normal_map_card.hpp"
#include "render/display.hpp"
#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"
#include "speculum/shapes.hpp"
#include "speculum/trace.hpp"

namespace speculum {
namespace {

namespace fs = std::filesystem;
namespace card = normal_map_card;

// A generated tangent: unit length, orthogonal to the normal, w = ±1, and its bitangent
// cross(n, t) · w along −∂p/∂v, with t along +∂p/∂u (glTF: +Y of the map is up the image).
void expectTangentFrame(const Vertex& v, glm::vec3 dp_du, glm::vec3 dp_dv, const std::string& where) {
    const glm::vec3 t(v.tangent);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-4f) << where;
    EXPECT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-4f) << where;
    EXPECT_EQ(std::abs(v.tangent.w), 1.0f) << where;
    EXPECT_GT(glm::dot(t, dp_du), 0.0f) << where;
    const glm::vec3 b = glm::cross(v.normal, t) * v.tangent.w;
    EXPECT_LT(glm::dot(b, dp_dv), 0.0f) << where;
}

TEST(Tangents, QuadTangentRunsAlongUAndBitangentUpTheImage) {
    const Mesh quad = makeQuad({3, 2});
    for (const Vertex& v : quad.vertices) {
        // u along +x, v along +y: t = +x, and up the image is −y, so w = −1 (n = +z).
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, -1.0f);
        expectTangentFrame(v, {1, 0, 0}, {0, 1, 0}, "quad");
    }
}

TEST(Tangents, MirroredUvsFlipTheHandedness) {
    Mesh quad = makeQuad({2, 2});
    for (Vertex& v : quad.vertices) v.uv.x = 1.0f - v.uv.x;  // u now runs along −x
    generateTangents(quad);
    for (const Vertex& v : quad.vertices) {
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, 1.0f);
        expectTangentFrame(v, {-1, 0, 0}, {0, 1, 0}, "mirrored quad");
    }
}

TEST(Tangents, SphereTangentsFollowItsUvs) {
    const Mesh sphere = makeSphere(1.0f, 16, 8);
    const int segments = 16, rings = 8;
    for (int r = 1; r < rings; ++r)  // the poles have no direction of u
        for (int s = 0; s <= segments; ++s) {
            const Vertex& v = sphere.vertices[std::size_t(r * (segments + 1) + s)];
            // ∂p/∂u: along the parallel (φ grows with u); ∂p/∂v: towards +y (v grows up).
            const float phi = 2.0f * 3.14159265f * float(s) / float(segments);
            const glm::vec3 dp_du{-std::sin(phi), 0.0f, -std::cos(phi)};
            const glm::vec3 dp_dv = glm::normalize(glm::vec3(0, 1, 0) - v.normal * v.normal.y);
            expectTangentFrame(v, dp_du, dp_dv, "ring " + std::to_string(r) + " segment " + std::to_string(s));
        }
}

TEST(Tangents, BoxFacesGetFramesFromTheirUvs) {
    const Mesh box = makeBox({1, 2, 3});
    for (std::size_t i = 0; i < box.vertices.size(); i += 4) {
        // addFace: uv (0, 0) at centre − u − v, (1, 0) at + u − v, (0, 1) at − u + v.
        const glm::vec3 dp_du = box.vertices[i + 1].position - box.vertices[i].position;
        const glm::vec3 dp_dv = box.vertices[i + 3].position - box.vertices[i].position;
        for (std::size_t k = 0; k < 4; ++k) expectTangentFrame(box.vertices[i + k], dp_du, dp_dv, "face " + std::to_string(i / 4));
    }
}

TEST(Tangents, DegenerateUvsAndNormalsGiveFiniteTangents) {
    Mesh mesh = makeQuad({2, 2});
    for (Vertex& v : mesh.vertices) v.uv = glm::vec2(0.5f);  // no UV area at all
    generateTangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
        EXPECT_EQ(std::abs(v.tangent.w), 1.0f);
    }
    for (Vertex& v : mesh.vertices) v.normal = glm::vec3(0.0f);  // and no normal
    mesh.vertices[1].uv = {1e30f, -1e30f};
    generateTangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_TRUE(std::isfinite(v.tangent.x) && std::isfinite(v.tangent.y) && std::isfinite(v.tangent.z));
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
    }
}

// ---- The scene's keys ---------------------------------------------------------------------------

class NormalMapFiles : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = speculum::test::freshTestDir("speculum_normal_map_");
        writePng(card::map(), (dir_ / "map.png").string());
    }

    void write(const std::string& name, const std::string& bytes) const {
        std::ofstream(dir_ / name, std::ios::binary) << bytes;
    }
    Scene parse(const std::string& material) const {
        return parseScene(R"({"objects": [{"name": "a", "shape": "box"}, {"name": "card", "shape": "quad", "material": )" +
                              material + "}]}",
                          "test.json", dir_.string());
    }
    // Parsing must fail naming `key` with every word of `words` in the reason.
    testing::AssertionResult failsWith(const std::string& material, const std::string& key,
                                       std::initializer_list<const char*> words) const {
        try {
            parse(material);
        } catch (const Error& e) {
            if (e.file() != "test.json" || e.key() != key)
                return testing::AssertionFailure() << "file '" << e.file() << "', key '" << e.key() << "' in: " << e.what();
            for (const char* word : words)
                if (e.reason().find(word) == std::string::npos)
                    return testing::AssertionFailure() << "reason lacks '" << word << "': " << e.what();
            return testing::AssertionSuccess();
        }
        return testing::AssertionFailure() << "parsed without error: " << material;
    }
    fs::path dir_;
};

TEST_F(NormalMapFiles, SceneMaterialReadsItsNormalMapAndScale) {
    const Scene scene = parse(R"({"normal_texture": "map.png", "normal_scale": 0.5})");
    const Material& m = scene.objects.at(1).parts.at(0).material;
    ASSERT_GE(m.normal_texture, 0);
    EXPECT_EQ(scene.textures.at(std::size_t(m.normal_texture)).width, card::kMapSize);
    EXPECT_FLOAT_EQ(m.normal_scale, 0.5f);
    EXPECT_EQ(scene.objects.at(0).parts.at(0).material.normal_texture, -1);  // none by default
    EXPECT_FLOAT_EQ(scene.objects.at(0).parts.at(0).material.normal_scale, 1.0f);
}

TEST_F(NormalMapFiles, BadNormalMapsAreRefusedNamingTheKey) {
    const std::string key = "objects[1].material.normal_texture";
    EXPECT_TRUE(failsWith(R"({"normal_texture": "missing.png"})", key, {"missing.png", "8-bit"}));
    write("not_an_image.png", "this is not a PNG");
    EXPECT_TRUE(failsWith(R"({"normal_texture": "not_an_image.png"})", key, {"not_an_image.png"}));
    // HDR and EXR are radiance: the wrong kind of image, refused by name even before reading.
    write("sky.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n\x80\x80\x80\x80");
    EXPECT_TRUE(failsWith(R"({"normal_texture": "sky.hdr"})", key, {"sky.hdr", "HDR", "8-bit"}));
    EXPECT_TRUE(failsWith(R"({"normal_texture": "sky.EXR"})", key, {"HDR", "8-bit"}));
    // An HDR file under a PNG's name is refused by its contents.
    write("sky_hdr.png", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n\x80\x80\x80\x80");
    EXPECT_TRUE(failsWith(R"({"normal_texture": "sky_hdr.png"})", key, {"Radiance HDR", "8-bit"}));
    EXPECT_TRUE(failsWith(R"({"normal_texture": ""})", key, {"empty"}));
    EXPECT_TRUE(failsWith(R"({"normal_texture": 3})", key, {"string"}));
}

TEST_F(NormalMapFiles, NormalScaleMustBeFrom0To10) {
    const std::string key = "objects[1].material.normal_scale";
    EXPECT_TRUE(failsWith(R"({"normal_scale": 11})", key, {"0", "10"}));
    EXPECT_TRUE(failsWith(R"({"normal_scale": -0.5})", key, {"0", "10"}));
    EXPECT_TRUE(failsWith(R"({"normal_scale": "big"})", key, {"number"}));
}

TEST_F(NormalMapFiles, LoadSceneFailsWithTheKeyInItsMessage) {
    std::ofstream(dir_ / "scene.json") << R"({"objects": [{"name": "w", "shape": "quad", "material": {"normal_texture": "gone.png"}}]})";
    try {
        loadScene((dir_ / "scene.json").string());
        ADD_FAILURE() << "loaded a scene whose normal map is missing";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "objects[0].material.normal_texture");
        EXPECT_NE(std::string(e.what()).find("objects[0].material.normal_texture"), std::string::npos) << e.what();
    }
}

TEST(NormalScroll, AnimateMovesTheMapsOffsetWrappedIntoOneTile) {
    Scene scene = parseScene(
        R"({"objects": [{"name": "water", "shape": "quad", "animate": {"normal_scroll": [0.25, -0.1]}}]})", "t.json", ".");
    ASSERT_TRUE(scene.objects.at(0).animation.has_value());
    scene.animate(3.0);
    EXPECT_NEAR(scene.objects[0].normal_offset.x, 0.75f, 1e-6f);
    EXPECT_NEAR(scene.objects[0].normal_offset.y, 0.7f, 1e-6f);  // −0.3 wrapped
    // Months later still as exact as the rates are (the float nearest −0.1 is not −0.1): the
    // time stays a double until the offset has been wrapped.
    const double t = 1e7 + 0.5;
    scene.animate(t);
    const auto wrapped = [t](float rate) {
        const double x = double(rate) * t;
        return float(x - std::floor(x));
    };
    EXPECT_NEAR(scene.objects[0].normal_offset.x, wrapped(0.25f), 1e-6f);
    EXPECT_NEAR(scene.objects[0].normal_offset.y, wrapped(-0.1f), 1e-6f);
    try {
        parseScene(R"({"objects": [{"name": "w", "shape": "quad", "animate": {"normal_scroll": [1]}}]})", "t.json", ".");
        ADD_FAILURE() << "a one-number normal_scroll loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "objects[0].animate.normal_scroll");
    }
}

// ---- glTF normalTexture --------------------------------------------------------------------------

// A one-triangle glTF (positions, normals, UVs and, where asked, tangents in an embedded buffer)
// whose material has `normal_texture` as its normalTexture.
std::string triangleGltf(const std::string& normal_texture, bool tangents) {
    // 3 positions, 3 normals (+z), 3 UVs, then 3 tangents (−y, w = 1), all float.
    std::vector<float> data = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1,
                               0, -1, 0, 1, 0, -1, 0, 1, 0, -1, 0, 1};
    std::vector<std::uint8_t> bytes(data.size() * 4);
    std::memcpy(bytes.data(), data.data(), bytes.size());
    const std::string encoded = test::base64(bytes);
    const std::string attributes = std::string(R"("POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2)") + (tangents ? R"(, "TANGENT": 3)" : "");
    return R"({"asset": {"version": "2.0"},
        "buffers": [{"byteLength": 144, "uri": "data:application/octet-stream;base64,)" + encoded + R"("}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 72, "byteLength": 24}, {"buffer": 0, "byteOffset": 96, "byteLength": 48}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
                      {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC4"}],
        "images": [{"uri": "map.png"}], "textures": [{"source": 0}],
        "materials": [{"normalTexture": )" + normal_texture + R"(}],
        "meshes": [{"primitives": [{"attributes": {)" + attributes + R"(}, "material": 0}]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
}

TEST_F(NormalMapFiles, GltfNormalTextureAndTangentsAreRead) {
    write("given.gltf", triangleGltf(R"({"index": 0, "scale": 0.7})", true));
    write("generated.gltf", triangleGltf(R"({"index": 0})", false));
    const auto load = [&](const std::string& model) {
        return parseScene(R"({"objects": [{"name": "m", "shape": "mesh", "model": ")" + model + R"("}]})", "test.json",
                          dir_.string());
    };
    const Scene given = load("given.gltf");
    const MeshPart& part = given.objects.at(0).parts.at(0);
    ASSERT_GE(part.material.normal_texture, 0);
    EXPECT_FLOAT_EQ(part.material.normal_scale, 0.7f);
    for (const Vertex& v : given.meshes.at(std::size_t(part.mesh)).vertices)
        EXPECT_EQ(v.tangent, glm::vec4(0, -1, 0, 1));  // the model's own
    const Scene generated = load("generated.gltf");
    EXPECT_FLOAT_EQ(generated.objects.at(0).parts.at(0).material.normal_scale, 1.0f);  // glTF's default
    for (const Vertex& v : generated.meshes.at(std::size_t(generated.objects.at(0).parts.at(0).mesh)).vertices) {
        // u along +x, v along +y here too: t = +x, w = −1.
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, -1.0f);
    }
    write("texcoord1.gltf", triangleGltf(R"({"index": 0, "texCoord": 1})", false));
    try {
        load("texcoord1.gltf");
        ADD_FAILURE() << "a normal map on TEXCOORD_1 loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("materials[0].normalTexture.texCoord"), std::string::npos) << e.what();
    }
}

// ---- The reference tracer -----------------------------------------------------------------------

// The card traced (64×48, 4 spp): pixels whose expected radiance `expected(d, out)` gives along
// the camera ray d, and how many of them differ by more than three levels (the pixel's samples
// spread about its centre).
struct TracedCard {
    int compared = 0, wrong = 0;
};
template <typename Expected>
TracedCard traceCard(const Scene& scene, Expected expected) {
    constexpr int kW = 64, kH = 48;
    TraceOptions options;
    options.samples_per_pixel = 4;
    const Image image = displayImage(traceImage(scene, kW, kH, options).radiance);
    const glm::mat4 inverse = glm::inverse(
        glm::perspective(glm::radians(scene.camera.fov_y_deg), float(kW) / float(kH), scene.camera.near, scene.camera.far) *
        glm::lookAt(scene.camera.position, scene.camera.target, scene.camera.up));
    TracedCard result;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            glm::vec4 far = inverse * glm::vec4((x + 0.5f) / kW * 2 - 1, 1 - (y + 0.5f) / kH * 2, 1, 1);
            const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - scene.camera.position);
            float radiance = 0.0f;
            if (!expected(d, radiance)) continue;
            ++result.compared;
            if (std::abs(int(image.at(x, y).r) - int(toDisplayBytes(glm::vec3(radiance)).r)) > 3) ++result.wrong;
        }
    return result;
}

TEST_F(NormalMapFiles, TheTracerShadesTheCardAsItsMapSays) {
    for (const float rotate : {0.0f, 90.0f}) {
        nlohmann::json s = card::scene("map.png", rotate);
        s["objects"][0]["animate"] = {{"normal_scroll", {0.25, 0}}};
        Scene scene = parseScene(s.dump(), "test.json", dir_.string());
        scene.animate(rotate == 0.0f ? 0.0 : 2.0);  // at 90°, the halves swapped by the scroll
        const TracedCard c = traceCard(scene, [&](glm::vec3 d, float& out) {
            return card::expectedAlong(scene.camera.position, d, rotate, out, scene.objects[0].normal_offset.x);
        });
        EXPECT_GT(c.compared, 300) << rotate;
        EXPECT_EQ(c.wrong, 0) << "rotated " << rotate << ": " << c.wrong << " of " << c.compared << " pixels off";
    }
}

TEST_F(NormalMapFiles, TheTracerTurnsATransformedMapsNormalsWithIt) {
    // As tests/render/normal_map_test.cpp's ATransformedMapTurnsItsNormalsWithIt.
    const card::MapTransform transforms[] = {{1.0f, glm::vec2(1.5f), {0.2f, -0.1f}}, {-2.3f, {-1.0f, 1.0f}, {0.0f, 0.3f}}};
    for (const card::MapTransform& t : transforms) {
        Scene scene = parseScene(card::scene("map.png").dump(), "test.json", dir_.string());
        scene.objects.at(0).parts.at(0).material.normal_uv = TextureTransform{t.offset, t.rotation, t.scale};
        const TracedCard c = traceCard(scene, [&](glm::vec3 d, float& out) {
            return card::expectedAlong(scene.camera.position, d, 0.0f, out, 0.0f, t);
        });
        EXPECT_GT(c.compared, 200) << t.rotation;
        EXPECT_EQ(c.wrong, 0) << "rotation " << t.rotation << ": " << c.wrong << " of " << c.compared << " pixels off";
    }
}

}  // namespace
}  // namespace speculum
