// Spot lights against KHR_lights_punctual's cone: a spot light h above a floor, pointing straight
// down, lights the disc of radius h·tan(outer) and, inside h·tan(inner), gives what a point light
// at the same place gives. Every pixel is classified by where its ray meets the floor, so the
// expectations come from the geometry, not from a stored image.
#include <cmath>

#include "mirror_scenes.hpp"
#include "speculum/trace.hpp"

namespace speculum::test {
namespace {

constexpr int kSide = 200;
constexpr float kHeight = 2.0f;             // the light above the floor
const glm::vec3 kLightAt{0.5f, kHeight, -0.3f};
constexpr float kCameraHeight = 6.0f;

// A camera straight above a white diffuse floor, a black background, one light.
json floorScene(const json& light) {
    json s = baseScene({0, kCameraHeight, 0}, {0, 0, 0});
    s["camera"]["up"] = {0, 0, -1};
    s["lights"] = json::array({light});
    s["objects"].push_back({{"name", "floor"}, {"shape", "quad"}, {"size", {10, 10}},
                            {"transform", {{"rotate", {-90, 0, 0}}}},
                            {"material", {{"color", {0.8, 0.8, 0.8}}, {"roughness", 1.0}}}});
    return s;
}

json spot(float inner_deg, float outer_deg) {
    return {{"type", "spot"}, {"position", vec(kLightAt)}, {"direction", {0, -1, 0}}, {"intensity", 20},
            {"inner_cone_deg", inner_deg}, {"outer_cone_deg", outer_deg}};
}

// Per pixel, the distance on the floor from the point under the light to where the pixel's ray
// lands.
std::vector<float> floorRadii(const Camera& camera) {
    std::vector<float> radii(std::size_t(kSide) * kSide);
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            const Ray ray = pixelRay(camera, kSide, kSide, x, y);
            const glm::vec3 hit = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
            radii[std::size_t(y) * kSide + x] = glm::length(glm::vec2(hit.x - kLightAt.x, hit.z - kLightAt.z));
        }
    return radii;
}

// One pixel's width on the floor, seen from straight above.
float pixelOnFloor(const Camera& camera) {
    return 2.0f * kCameraHeight * std::tan(glm::radians(camera.fov_y_deg) / 2.0f) / kSide;
}

int brightness(const Image& image, int x, int y) {
    const glm::u8vec4 p = image.at(x, y);
    return std::max({int(p.r), int(p.g), int(p.b)});
}

struct Edge {
    int lit_outside = 0;     // pixels lit more than 2 px beyond the outer radius
    int dark_inside = 0;     // pixels black more than 2 px within it
    float outermost = 0.0f;  // the largest radius of a lit pixel
};

Edge measureEdge(const Image& image, const std::vector<float>& radii, float outer_radius, float pixel) {
    Edge e;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            const float r = radii[std::size_t(y) * kSide + x];
            const bool lit = brightness(image, x, y) > 0;
            if (lit) e.outermost = std::max(e.outermost, r);
            if (lit && r > outer_radius + 2.0f * pixel) ++e.lit_outside;
            if (!lit && r < outer_radius - 2.0f * pixel) ++e.dark_inside;
        }
    return e;
}

void expectEdgeAt(const Image& image, const std::vector<float>& radii, float outer_radius, float pixel,
                  const char* what) {
    const Edge e = measureEdge(image, radii, outer_radius, pixel);
    EXPECT_EQ(e.lit_outside, 0) << what;
    EXPECT_EQ(e.dark_inside, 0) << what;
    EXPECT_LT(std::abs(e.outermost - outer_radius) / pixel, 2.0f)
        << what << ": the lit disc ends at " << e.outermost << ", the cone puts its edge at " << outer_radius;
}

TEST(SpotLight, LitDiscEndsWhereTheOuterConePutsIt) {
    // A short ramp (28° to 30°) makes a crisp edge: within half a pixel of the outer radius the
    // cone's share is still a few per cent, well above black.
    const Scene scene = parse(floorScene(spot(28, 30)).dump());
    const Image image = render(scene, kSide, kSide);
    const std::vector<float> radii = floorRadii(scene.camera);
    const float pixel = pixelOnFloor(scene.camera);
    const float outer_radius = kHeight * std::tan(glm::radians(30.0f));
    ASSERT_GT(outer_radius / pixel, 30.0f) << "the test needs a disc many pixels wide";
    expectEdgeAt(image, radii, outer_radius, pixel, "rasterizer");
}

TEST(SpotLight, InsideTheInnerConeItIsThePointLightItsPositionMakes) {
    const Scene scene = parse(floorScene(spot(20, 35)).dump());
    json point = spot(0, 45);
    point.erase("direction");
    point.erase("inner_cone_deg");
    point.erase("outer_cone_deg");
    point["type"] = "point";
    const Image spot_image = render(scene, kSide, kSide);
    const Image point_image = render(floorScene(point).dump(), kSide, kSide);
    const std::vector<float> radii = floorRadii(scene.camera);
    const float pixel = pixelOnFloor(scene.camera);
    const float inner_radius = kHeight * std::tan(glm::radians(20.0f));
    const float outer_radius = kHeight * std::tan(glm::radians(35.0f));
    int inside = 0, inside_differ = 0, ramp = 0, ramp_dimmer = 0;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            const float r = radii[std::size_t(y) * kSide + x];
            const int s = brightness(spot_image, x, y), p = brightness(point_image, x, y);
            if (r < inner_radius - 1.5f * pixel) {
                ++inside;
                if (std::abs(s - p) > 1) ++inside_differ;
            }
            // Between the cones, half way: the share is ((cos θ − cos outer) / (cos inner − cos outer))²,
            // strictly between 0 and 1.
            const float middle = kHeight * std::tan(glm::radians(27.5f));
            if (std::abs(r - middle) < pixel) {
                ++ramp;
                if (s < p - 5 && s > 0) ++ramp_dimmer;
            }
        }
    ASSERT_GT(inside, 1000);
    EXPECT_EQ(inside_differ, 0) << "inside the inner cone the spot light is at full intensity";
    ASSERT_GT(ramp, 50);
    EXPECT_EQ(ramp_dimmer, ramp) << "between the cones the light ramps down";
    expectEdgeAt(spot_image, radii, outer_radius, pixel, "wide ramp");
}

TEST(SpotLight, ReferenceTracerAgrees) {
    const Scene scene = parse(floorScene(spot(28, 30)).dump());
    TraceOptions options;
    options.samples_per_pixel = 1;  // one ray through each pixel's centre region, as the rasterizer samples
    const TraceResult traced = traceImage(scene, kSide, kSide, options);
    const Image reference = displayImage(traced.radiance);
    const std::vector<float> radii = floorRadii(scene.camera);
    const float pixel = pixelOnFloor(scene.camera);
    expectEdgeAt(reference, radii, kHeight * std::tan(glm::radians(30.0f)), pixel, "tracer");
    // Away from the edge, where one sample per pixel cannot fall either side of it, the two agree.
    const Image raster = render(scene, kSide, kSide);
    const float outer_radius = kHeight * std::tan(glm::radians(30.0f));
    std::vector<bool> away(radii.size());
    for (std::size_t i = 0; i < radii.size(); ++i) away[i] = std::abs(radii[i] - outer_radius) > 2.0f * pixel;
    EXPECT_LT(meanDifference(raster, reference, away), 1.0);
}

}  // namespace
}  // namespace speculum::test
