// One EGL context for the whole render-test program, and geometric helpers.
#include "render_fixture.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

namespace speculum::test {

namespace {

struct GlEnvironment : ::testing::Environment {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    void SetUp() override {
        context = std::make_unique<HeadlessContext>();
        renderer = std::make_unique<Renderer>();
        // Any GL error in a render test fails it, naming the pass (KHR_debug).
        renderer->setGlDebug(true);
        std::printf("render tests on %s\n", context->renderer().c_str());
    }
    void TearDown() override {
        renderer.reset();
        context.reset();
    }
};

GlEnvironment* environment = nullptr;

}  // namespace

Scene parse(const std::string& scene_json, const std::vector<std::string>& overrides) {
    return parseScene(scene_json, "test-scene", SPECULUM_ASSET_DIR, overrides);
}

Image render(const Scene& scene, int width, int height) { return renderFrame(scene, width, height).image; }

RenderedFrame renderFrame(const Scene& scene, int width, int height) {
    Renderer& r = *environment->renderer;
    r.upload(scene);
    const FrameStats stats = r.render(scene, width, height);
    Image image = r.readImage();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    // SPECULUM_TEST_IMAGES=DIR keeps every render for a look: DIR/<test>-<n>.png.
    if (const char* dir = std::getenv("SPECULUM_TEST_IMAGES")) {
        static int counter = 0;
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        // Parameterised tests are named "Prefix/Suite.Test/Param": one file name, not directories.
        std::string name = std::string(info->test_suite_name()) + "." + info->name();
        std::replace(name.begin(), name.end(), '/', '_');
        writePng(image, std::string(dir) + "/" + name + "-" + std::to_string(counter++) + ".png");
    }
    return {stats, std::move(image)};
}

Image render(const std::string& scene_json, int width, int height, const std::vector<std::string>& overrides) {
    return render(parse(scene_json, overrides), width, height);
}

glm::vec2 project(const Camera& c, int width, int height, glm::vec3 world) {
    const glm::mat4 vp = glm::perspective(glm::radians(c.fov_y_deg), float(width) / float(height), c.near, c.far) *
                         glm::lookAt(c.position, c.target, c.up);
    const glm::vec4 clip = vp * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * width, (0.5f - ndc.y * 0.5f) * height};
}

Renderer& sharedRenderer() { return *environment->renderer; }

Ray pixelRay(const Camera& c, int width, int height, int x, int y) {
    const glm::mat4 inv = glm::inverse(
        glm::perspective(glm::radians(c.fov_y_deg), float(width) / float(height), c.near, c.far) *
        glm::lookAt(c.position, c.target, c.up));
    const glm::vec2 ndc{(x + 0.5f) / width * 2.0f - 1.0f, 1.0f - (y + 0.5f) / height * 2.0f};
    glm::vec4 far_point = inv * glm::vec4(ndc, 1.0f, 1.0f);
    far_point /= far_point.w;
    return {c.position, glm::normalize(glm::vec3(far_point) - c.position)};
}

double meanDifference(const Image& a, const Image& b, const std::vector<bool>& mask) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t p = 0; p < std::size_t(a.width) * a.height; ++p) {
        if (!mask.empty() && !mask[p]) continue;
        for (int c = 0; c < 3; ++c) sum += std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
        count += 3;
    }
    return count ? sum / double(count) : 0.0;
}

glm::vec3 mirrorPoint(glm::vec3 x, glm::vec3 p, glm::vec3 n) {
    n = glm::normalize(n);
    return x - 2.0f * glm::dot(x - p, n) * n;
}

Blob findColor(const Image& image, glm::u8vec3 rgb, int tolerance, glm::vec2 centre, float radius) {
    Blob b;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec2 pos{x + 0.5f, y + 0.5f};
            if (centre.x >= 0 && glm::distance(pos, centre) > radius) continue;
            if (maxChannelDifference(image.at(x, y), rgb) > tolerance) continue;
            b.count += 1;
            b.centroid += pos;
        }
    if (b.count) b.centroid /= float(b.count);
    return b;
}

float insideDistance(const std::vector<glm::vec2>& poly, glm::vec2 pt) {
    // Signed distance to each edge line; the polygon's orientation decides the sign.
    float area = 0.0f;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        area += a.x * b.y - b.x * a.y;
    }
    float d = 1e9f;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const glm::vec2 e = glm::normalize(b - a);
        const float cross = e.x * (pt.y - a.y) - e.y * (pt.x - a.x);
        d = std::min(d, area > 0 ? cross : -cross);
    }
    return d;
}

glm::u8vec4 pixelAt(const Image& image, glm::vec2 p) {
    const int x = std::clamp(int(std::floor(p.x)), 0, image.width - 1);
    const int y = std::clamp(int(std::floor(p.y)), 0, image.height - 1);
    return image.at(x, y);
}

int maxChannelDifference(glm::u8vec4 a, glm::u8vec3 b) {
    return std::max({std::abs(int(a.r) - int(b.r)), std::abs(int(a.g) - int(b.g)), std::abs(int(a.b) - int(b.b))});
}

}  // namespace speculum::test

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    speculum::test::environment = new speculum::test::GlEnvironment;
    ::testing::AddGlobalTestEnvironment(speculum::test::environment);
    return RUN_ALL_TESTS();
}
