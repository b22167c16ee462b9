// A model as the scene, rendered: a glTF camera gives exactly the view its parameters define,
// and every model the repository ships shows itself and its reflection in the floor mirror. The
// expectations come from the glTF's numbers and from rays against the model's bounds.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "../unit/gltf_writer.hpp"
#include "../unit/test_dir.hpp"
#include "render_fixture.hpp"

namespace speculum::test {
namespace {

using nlohmann::json;

// The centroid of red, weighted by how red each pixel is: with MSAA, an edge pixel counts by
// its coverage, so the centroid is found to a fraction of a pixel.
glm::vec2 redCentroid(const Image& image, double* total_weight) {
    double sum = 0.0, sx = 0.0, sy = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::u8vec4 p = image.at(x, y);
            if (p.g > 8 || p.b > 8) continue;
            const double w = p.r / 255.0;
            sum += w;
            sx += w * (x + 0.5);
            sy += w * (y + 0.5);
        }
    *total_weight = sum;
    return sum > 0.0 ? glm::vec2(float(sx / sum), float(sy / sum)) : glm::vec2(-1.0f);
}

TEST(GltfCamera, MarkerLandsWhereTheCamerasProjectionPutsIt) {
    constexpr int kW = 200, kH = 150;
    constexpr double kYfov = 0.8, kZnear = 0.1, kZfar = 50.0;
    // The camera: a child node under a rotated, moved parent (world = parent · child, §3.5.3).
    const glm::quat parent_r = glm::angleAxis(glm::radians(35.0f), glm::normalize(glm::vec3(0.2f, 1, 0)));
    const glm::vec3 parent_t{-1.0f, 0.5f, 2.0f};
    const glm::quat child_r = glm::angleAxis(glm::radians(-20.0f), glm::vec3(1, 0, 0));
    const glm::vec3 child_t{0.3f, 1.5f, 4.0f};
    const glm::mat4 camera_world = glm::translate(glm::mat4(1.0f), parent_t) * glm::mat4_cast(parent_r) *
                                   glm::translate(glm::mat4(1.0f), child_t) * glm::mat4_cast(child_r);
    // The marker: a square facing the camera (its rotation the camera's), off the view's centre.
    const glm::vec3 marker = glm::vec3(camera_world * glm::vec4(0.5f, -0.3f, -3.0f, 1.0f));

    json doc = squareGltf();
    addNode(doc, {{"mesh", 0}, {"translation", vec3Json(marker)}, {"rotation", rotationJson(parent_r * child_r)},
                  {"scale", {0.3, 0.3, 0.3}}});
    const int parent = addNode(doc, {{"translation", vec3Json(parent_t)}, {"rotation", rotationJson(parent_r)}});
    const int child = addNode(doc, {{"camera", 0}, {"translation", vec3Json(child_t)}, {"rotation", rotationJson(child_r)}},
                              false);
    doc["nodes"][parent]["children"] = {child};
    // An aspect ratio unlike the image's: the image's aspect wins (docs/scene-format.md).
    doc["cameras"] = {{{"type", "perspective"},
                       {"perspective", {{"yfov", kYfov}, {"znear", kZnear}, {"zfar", kZfar}, {"aspectRatio", 2.5}}}}};
    const std::string path = (freshTestDir("gltf_camera") / "marker.gltf").string();
    writeText(path, doc.dump());

    const Scene scene = loadModelScene(path, {.floor = FloorKind::None},
                                       {"environment={\"color\": [0, 0, 0]}", "render.msaa=4"});
    const Image image = render(scene, kW, kH);

    // glTF 2.0 §3.10.2's perspective matrix with the image's aspect, and the node's inverse.
    const glm::mat4 projection = glm::perspective(float(kYfov), float(kW) / kH, float(kZnear), float(kZfar));
    const glm::vec4 clip = projection * glm::inverse(camera_world) * glm::vec4(marker, 1.0f);
    const glm::vec2 expected{(clip.x / clip.w + 1.0f) / 2.0f * kW, (1.0f - clip.y / clip.w) / 2.0f * kH};
    double weight = 0.0;
    const glm::vec2 found = redCentroid(image, &weight);
    ASSERT_GT(weight, 100.0) << "the marker should cover many pixels";
    EXPECT_LT(glm::distance(found, expected), 0.5f)
        << "marker at " << found.x << "," << found.y << ", the camera puts it at " << expected.x << "," << expected.y;
}

// Ray against an axis-aligned box (slabs); the distance or a negative number.
float hitBox(glm::vec3 o, glm::vec3 d, const Aabb& box) {
    float near = 0.0f, far = 1e30f;
    for (int i = 0; i < 3; ++i) {
        const float inv = 1.0f / d[i];
        float t0 = (box.min[i] - o[i]) * inv, t1 = (box.max[i] - o[i]) * inv;
        if (t0 > t1) std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
    }
    return near <= far ? near : -1.0f;
}

std::vector<bool> dilate(const std::vector<bool>& mask, int w, int h, int radius) {
    std::vector<bool> out(mask.size(), false);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!mask[std::size_t(y) * w + x]) continue;
            for (int dy = -radius; dy <= radius; ++dy)
                for (int dx = -radius; dx <= radius; ++dx) {
                    const int X = x + dx, Y = y + dy;
                    if (X >= 0 && Y >= 0 && X < w && Y < h) out[std::size_t(Y) * w + X] = true;
                }
        }
    return out;
}

class ModelAsScene : public testing::TestWithParam<const char*> {};

// The model rendered, and rendered again moved out of sight (behind the camera, past the far
// plane): the pixels that differ are the model, its mirror image and its shadow. Where a pixel's ray meets
// the model's bounds, or meets the floor and, reflected, the bounds, some must differ; nowhere
// else may any (2 px of edge and MSAA allowed).
TEST_P(ModelAsScene, ShowsTheModelAndItsReflectionInTheFloor) {
    constexpr int kW = 240, kH = 180;
    const std::string path = std::string(SPECULUM_ASSET_DIR) + "/models/" + GetParam();
    const Scene scene = loadModelScene(path);
    const Camera& camera = scene.camera;
    const glm::vec3 away = camera.position + glm::normalize(camera.position - camera.target) * (2.0f * camera.far);
    const Scene hidden = loadModelScene(path, {}, {"objects.model.transform.translate=[" + std::to_string(away.x) + "," +
                                                       std::to_string(away.y) + "," + std::to_string(away.z) + "]"});
    const Image with = render(scene, kW, kH);
    const Image without = render(hidden, kW, kH);

    const Object& model = *scene.find("model");
    const Object& floor = *scene.find("floor");
    ASSERT_TRUE(floor.mirror.has_value());
    const Aabb bounds = scene.objectBounds(model);  // the model's transform is the identity
    const Aabb floor_local = scene.objectBounds(floor);
    const glm::vec3 floor_centre = floor.transform.translate;
    const float floor_half = 0.5f * (floor_local.max.x - floor_local.min.x);
    std::vector<bool> direct(std::size_t(kW) * kH), reflected(direct.size()), shadowed(direct.size());
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Ray r = pixelRay(camera, kW, kH, x, y);
            const std::size_t i = std::size_t(y) * kW + x;
            direct[i] = hitBox(r.origin, r.direction, bounds) >= 0.0f;
            if (r.direction.y >= 0.0f) continue;
            const glm::vec3 on_floor = r.origin + r.direction * ((floor_centre.y - r.origin.y) / r.direction.y);
            if (std::abs(on_floor.x - floor_centre.x) > floor_half || std::abs(on_floor.z - floor_centre.z) > floor_half)
                continue;
            const glm::vec3 bounced{r.direction.x, -r.direction.y, r.direction.z};
            reflected[i] = hitBox(on_floor, bounced, bounds) >= 0.0f;
            // The model's shadow on the floor: the floor points whose way to a light meets it.
            for (const Light& light : scene.lights)
                if (light.cast_shadows &&
                    hitBox(on_floor, light.positional() ? light.position - on_floor : -light.direction, bounds) >= 0.0f)
                    shadowed[i] = true;
        }
    std::vector<bool> either(direct.size());
    for (std::size_t i = 0; i < either.size(); ++i) either[i] = direct[i] || reflected[i] || shadowed[i];
    const std::vector<bool> may_differ = dilate(either, kW, kH, 2);

    int model_pixels = 0, reflection_pixels = 0, elsewhere = 0, reflection_area = 0;
    for (std::size_t i = 0; i < direct.size(); ++i) {
        const int x = int(i % kW), y = int(i / kW);
        const bool differs = with.at(x, y) != without.at(x, y);
        if (direct[i] && differs) ++model_pixels;
        if (reflected[i] && !direct[i]) {
            ++reflection_area;
            if (differs) ++reflection_pixels;
        }
        if (!may_differ[i] && differs) ++elsewhere;
    }
    EXPECT_GT(model_pixels, 200) << "the model should be visible";
    ASSERT_GT(reflection_area, 100) << "the floor should show the model's reflection from this camera";
    EXPECT_GT(reflection_pixels, reflection_area / 4) << "the reflection should be visible in the floor";
    EXPECT_EQ(elsewhere, 0) << "pixels away from the model and its reflection changed";
}

INSTANTIATE_TEST_SUITE_P(Assets, ModelAsScene,
                         testing::Values("Box.glb", "BoxTextured.glb", "NegativeScaleTest.glb", "OrientationTest.glb",
                                         "Suzanne/Suzanne.gltf", "teapot.obj"),
                         [](const testing::TestParamInfo<const char*>& info) {
                             std::string name = info.param;
                             name = name.substr(name.find_last_of('/') + 1);
                             std::replace(name.begin(), name.end(), '.', '_');
                             return name;
                         });

}  // namespace
}  // namespace speculum::test
