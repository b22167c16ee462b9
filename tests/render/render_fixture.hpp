// Render tests share one headless EGL context and one renderer (llvmpipe in CI). Helpers here
// compute where things must land from the geometry alone: the camera's lookAt and perspective.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "speculum/speculum.hpp"

namespace speculum::test {

// Renders scene JSON (parsed with overrides) at width × height. Checks for GL errors.
Image render(const std::string& scene_json, int width, int height, const std::vector<std::string>& overrides = {});
Scene parse(const std::string& scene_json, const std::vector<std::string>& overrides = {});
Image render(const Scene& scene, int width, int height);
// The same with the frame's counters (and pass times, where the shared renderer times them).
struct RenderedFrame {
    FrameStats stats;
    Image image;
};
RenderedFrame renderFrame(const Scene& scene, int width, int height);

// Pixel position (x right, y down, pixel centres at .5) of a world point seen by the camera.
glm::vec2 project(const Camera& camera, int width, int height, glm::vec3 world);

// The point reflected in the plane through `p` with normal `n`, computed directly.
glm::vec3 mirrorPoint(glm::vec3 x, glm::vec3 p, glm::vec3 n);

struct Blob {
    int count = 0;
    glm::vec2 centroid{0.0f};
};
// Pixels whose colour is within `tolerance` (per channel) of `rgb`, optionally within a disc.
Blob findColor(const Image& image, glm::u8vec3 rgb, int tolerance, glm::vec2 centre = {-1, -1}, float radius = 1e9f);

// Distance in pixels from `pt` to the nearest edge of a convex polygon (positive inside).
float insideDistance(const std::vector<glm::vec2>& polygon, glm::vec2 pt);

// The pixel colour at a position given by project().
glm::u8vec4 pixelAt(const Image& image, glm::vec2 position);

int maxChannelDifference(glm::u8vec4 a, glm::u8vec3 b);

// The renderer shared by the render tests, for sequences of frames with state kept between them.
Renderer& sharedRenderer();

// The world-space ray through the centre of pixel (x, y) (y down).
struct Ray {
    glm::vec3 origin, direction;
};
Ray pixelRay(const Camera& camera, int width, int height, int x, int y);

// Mean absolute difference per channel over the pixels where `mask` is true (all when empty).
double meanDifference(const Image& a, const Image& b, const std::vector<bool>& mask = {});

}  // namespace speculum::test
