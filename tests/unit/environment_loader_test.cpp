// Scene files with environment maps, probes and animations: what loads, and what is refused.
#include <gtest/gtest.h>

#include "test_dir.hpp"

#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "speculum/error.hpp"
#include "speculum/image.hpp"
#include "speculum/scene_loader.hpp"

namespace speculum {
namespace {

namespace fs = std::filesystem;

const std::string kAssets = SPECULUM_ASSET_DIR;

class EnvironmentLoader : public testing::Test {
protected:
    void SetUp() override {
        dir_ = speculum::test::freshTestDir("speculum_env_");
    }

    // A solid square PNG of `size` pixels (or width × height).
    std::string png(const std::string& name, int width, int height, glm::u8vec3 c) const {
        Image image{width, height, {}};
        for (int i = 0; i < width * height; ++i) image.rgba.insert(image.rgba.end(), {c.r, c.g, c.b, 255});
        const std::string path = (dir_ / name).string();
        writePng(image, path);
        return path;
    }
    std::string cubemapScene(const std::vector<std::string>& faces) const {
        std::string list;
        for (const std::string& f : faces) list += (list.empty() ? "\"" : ", \"") + f + "\"";
        return R"({"objects": [], "environment": {"cubemap": [)" + list + "]}}";
    }
    Scene parse(const std::string& text, const std::vector<std::string>& overrides = {}) const {
        return parseScene(text, "env.json", dir_.string(), overrides);
    }
    // The error's key, with its reason checked for `words`.
    std::string errorKey(const std::string& text, const std::string& words) const {
        try {
            parse(text);
        } catch (const Error& e) {
            EXPECT_NE(e.reason().find(words), std::string::npos) << e.what();
            EXPECT_EQ(e.file(), "env.json");
            return e.key();
        }
        ADD_FAILURE() << "parsed without error: " << text;
        return {};
    }
    fs::path dir_;
};

TEST_F(EnvironmentLoader, SixFacesInOpenGLOrder) {
    const glm::u8vec3 colours[6] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
    std::vector<std::string> faces;
    for (int i = 0; i < 6; ++i) faces.push_back("f" + std::to_string(i) + ".png"), png(faces.back(), 8, 8, colours[i]);
    const Scene scene = parse(cubemapScene(faces));
    ASSERT_EQ(scene.environment.kind, EnvironmentKind::Cubemap);
    ASSERT_EQ(scene.environment.faces.size(), 6u);
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(scene.environment.faces[i].width, 8);
        EXPECT_EQ(scene.environment.faces[i].rgba[0], colours[i].r);
        EXPECT_EQ(scene.environment.faces[i].rgba[1], colours[i].g);
    }
}

TEST_F(EnvironmentLoader, BadFacesAreRefused) {
    std::vector<std::string> faces;
    for (int i = 0; i < 6; ++i) faces.push_back("f" + std::to_string(i) + ".png"), png(faces.back(), 8, 8, {9, 9, 9});
    png("wide.png", 8, 4, {1, 2, 3});
    png("big.png", 16, 16, {1, 2, 3});
    auto with = [&](int index, const std::string& name) {
        std::vector<std::string> f = faces;
        f[static_cast<std::size_t>(index)] = name;
        return cubemapScene(f);
    };
    EXPECT_EQ(errorKey(with(2, "missing.png"), "cannot open"), "environment.cubemap[2]");
    EXPECT_EQ(errorKey(with(3, "wide.png"), "must be square"), "environment.cubemap[3]");
    EXPECT_EQ(errorKey(with(5, "big.png"), "of one size"), "environment.cubemap[5]");
    std::ofstream(dir_ / "garbage.png") << "not an image";
    EXPECT_EQ(errorKey(with(0, "garbage.png"), "is not a PNG, JPEG, BMP or TGA image"), "environment.cubemap[0]");
    faces.pop_back();
    EXPECT_EQ(errorKey(cubemapScene(faces), "6 image files"), "environment.cubemap");
}

TEST_F(EnvironmentLoader, EquirectMustBeRadianceHdr) {
    const Scene scene = parse(R"({"objects": [], "environment": {"equirect": ")" + kAssets +
                              R"(/environments/venice_sunset_1k.hdr"}})");
    ASSERT_EQ(scene.environment.kind, EnvironmentKind::Equirect);
    EXPECT_EQ(scene.environment.equirect.width, 1024);
    EXPECT_EQ(scene.environment.equirect.height, 512);
    png("fake.hdr", 8, 8, {1, 1, 1});
    EXPECT_EQ(errorKey(R"({"objects": [], "environment": {"equirect": "fake.hdr"}})", "not a Radiance HDR"),
              "environment.equirect");
    EXPECT_EQ(errorKey(R"({"objects": [], "environment": {"equirect": "none.hdr"}})", "cannot open"),
              "environment.equirect");
}

TEST_F(EnvironmentLoader, ProbeSettingsAndLimits) {
    const std::string ball = R"({"name": "ball", "shape": "sphere", "transform": {"translate": [1, 2, 3]}, "probe": )";
    auto scene = [&](const std::string& probe) { return R"({"objects": [)" + ball + probe + "}]}"; };
    const Scene s = parse(scene(R"({"resolution": 64, "update": "round_robin", "near": 0.2, "far": 30,
                                    "box_projection": {"min": [-5, 0, -5], "max": [5, 4, 5]}})"));
    const Probe& p = *s.objects[0].probe;
    EXPECT_EQ(p.resolution, 64);
    EXPECT_EQ(p.update, ProbeUpdate::RoundRobin);
    EXPECT_FLOAT_EQ(p.near, 0.2f);
    EXPECT_TRUE(p.box_projection);
    EXPECT_EQ(p.box.max, glm::vec3(5, 4, 5));
    EXPECT_EQ(parse(scene("{}")).objects[0].probe->update, ProbeUpdate::EveryFrame);

    EXPECT_EQ(errorKey(scene(R"({"resolution": 0})"), "from 4 to 2048"), "objects[0].probe.resolution");
    EXPECT_EQ(errorKey(scene(R"({"resolution": 100000})"), "from 4 to 2048"), "objects[0].probe.resolution");
    EXPECT_EQ(errorKey(scene(R"({"update": "sometimes"})"), "unknown update mode"), "objects[0].probe.update");
    EXPECT_EQ(errorKey(scene(R"({"near": 2, "far": 1})"), "greater than near"), "objects[0].probe.far");
    // The ball's centre (1, 2, 3) is outside this box.
    EXPECT_EQ(errorKey(scene(R"({"box_projection": {"min": [-1, -1, -1], "max": [1, 1, 1]}})"), "does not contain"),
              "objects[0].probe.box_projection");
    EXPECT_EQ(errorKey(scene(R"({"box_projection": {"min": [0, 0, 0]}})"), "both"), "objects[0].probe.box_projection");
}

TEST_F(EnvironmentLoader, RenderSwitchesForEnvironmentReflections) {
    const Scene s = parse(R"({"objects": [], "render": {"probes": false, "probe_mode": "layered", "fresnel": false}})");
    EXPECT_FALSE(s.render.probes);
    EXPECT_EQ(s.render.probe_mode, ProbeMode::Layered);
    EXPECT_FALSE(s.render.fresnel);
    EXPECT_EQ(errorKey(R"({"objects": [], "render": {"probe_mode": "fast"}})", "unknown probe mode"),
              "render.probe_mode");
}

TEST_F(EnvironmentLoader, AnimationsMoveObjectsFromTheirRestPose) {
    Scene s = parse(R"({"objects": [{"name": "moon", "shape": "sphere",
        "transform": {"translate": [2, 1, 0], "rotate": [0, 10, 0]},
        "animate": {"rotate_deg_per_s": [0, 30, 0], "orbit": {"center": [0, 1, 0], "axis": [0, 1, 0], "deg_per_s": 90}}}]})");
    s.animate(1.0);
    const Transform& t = s.objects[0].transform;
    // A quarter turn about +y takes (2, 0, 0) from the centre to (0, 0, -2).
    EXPECT_NEAR(t.translate.x, 0.0f, 1e-5f);
    EXPECT_NEAR(t.translate.y, 1.0f, 1e-5f);
    EXPECT_NEAR(t.translate.z, -2.0f, 1e-5f);
    EXPECT_NEAR(t.rotate_deg.y, 40.0f, 1e-4f);
    s.animate(0.0);
    EXPECT_NEAR(s.objects[0].transform.translate.x, 2.0f, 1e-6f);
    EXPECT_EQ(errorKey(R"({"objects": [{"name": "m", "shape": "box", "animate": {"orbit": {"axis": [0, 0, 0]}}}]})",
                       "zero vector"),
              "objects[0].animate.orbit.axis");
}

TEST_F(EnvironmentLoader, TruncatedOrLyingEnvironmentFilesNameTheirKey) {
    // A panorama cut in half: the decoder used to spin forever on it.
    std::ifstream in(kAssets + "/environments/venice_sunset_1k.hdr", std::ios::binary);
    const std::string whole{std::istreambuf_iterator<char>(in), {}};
    std::ofstream(dir_ / "half.hdr", std::ios::binary) << whole.substr(0, whole.size() / 2);
    EXPECT_EQ(errorKey(R"({"objects": [], "environment": {"equirect": "half.hdr"}})", "truncated: scanline"),
              "environment.equirect");
    // A face whose PNG header claims 20000 x 20000 pixels.
    std::vector<std::string> faces;
    for (int i = 0; i < 6; ++i) faces.push_back("f" + std::to_string(i) + ".png"), png(faces.back(), 8, 8, {9, 9, 9});
    std::fstream face(dir_ / "f4.png", std::ios::binary | std::ios::in | std::ios::out);
    face.seekp(16);
    face.write("\0\0\x4e\x20\0\0\x4e\x20", 8);  // IHDR width and height, big-endian
    face.close();
    EXPECT_EQ(errorKey(cubemapScene(faces), "20000x20000, larger than the limit of 16384 pixels a side"),
              "environment.cubemap[4]");
}

}  // namespace
}  // namespace speculum
