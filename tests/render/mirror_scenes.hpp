// Scenes and expectations shared by the planar mirror tests (stencil and texture methods):
// unlit objects over a black background, so that every pixel's colour follows from geometry.
#pragma once

#include <nlohmann/json.hpp>

#include "render/display.hpp"
#include "render_fixture.hpp"

namespace speculum::test {

using nlohmann::json;

constexpr int kW = 200, kH = 150;

inline json unlit(glm::vec3 c) { return {{"color", {c.r, c.g, c.b}}, {"unlit", true}}; }
inline json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

// Camera at `eye` looking at `target`; black background; pixel-exact switches (no MSAA).
inline json baseScene(glm::vec3 eye, glm::vec3 target) {
    return {{"camera", {{"position", vec(eye)}, {"target", vec(target)}, {"fov_y", 50}, {"near", 0.1}, {"far", 100}}},
            {"environment", {{"color", {0, 0, 0}}}},
            {"lights", json::array()},
            {"objects", json::array()},
            {"render", {{"msaa", 1}}}};
}

inline json sphere(const std::string& name, glm::vec3 at, float radius, glm::vec3 color) {
    return {{"name", name}, {"shape", "sphere"}, {"radius", radius},
            {"transform", {{"translate", vec(at)}}}, {"material", unlit(color)}};
}

// A 2×2 mirror quad: unlit blue surface, half reflective, rotated by `rotate` (degrees).
inline json mirrorQuad(const std::string& name, glm::vec3 at, glm::vec3 rotate, glm::vec2 size = {2, 2},
                float reflectivity = 0.5f, bool two_sided = false) {
    return {{"name", name}, {"shape", "quad"}, {"size", {size.x, size.y}},
            {"transform", {{"translate", vec(at)}, {"rotate", vec(rotate)}}},
            {"material", unlit({0, 0, 1})},
            {"mirror", {{"reflectivity", reflectivity}, {"two_sided", two_sided}}}};
}

// The mirror's corners and normal in world space, from the loaded scene.
struct MirrorGeometry {
    std::vector<glm::vec3> corners;
    glm::vec3 point, normal;
};
inline MirrorGeometry mirrorGeometry(const Scene& scene, const std::string& name) {
    const Object& o = *scene.find(name);
    const Mesh& mesh = scene.meshes.at(o.parts.at(0).mesh);
    MirrorGeometry g;
    for (int i = 0; i < 4; ++i) g.corners.push_back(glm::vec3(o.modelMatrix() * glm::vec4(mesh.vertices[i].position, 1.0f)));
    g.point = glm::vec3(o.modelMatrix() * glm::vec4(0, 0, 0, 1));
    g.normal = glm::normalize(glm::mat3(o.modelMatrix()) * glm::vec3(0, 0, 1));
    return g;
}

inline std::vector<glm::vec2> projectAll(const Scene& s, const std::vector<glm::vec3>& pts) {
    std::vector<glm::vec2> out;
    for (glm::vec3 p : pts) out.push_back(project(s.camera, kW, kH, p));
    return out;
}

// What a mirror pixel shows: its surface and the reflection blended in radiance at weight w,
// then displayed, where both are given as display colours (unlit, displayed exactly as given):
// toDisplay((1 − w) · fromDisplay(surface) + w · fromDisplay(reflected)).
inline glm::u8vec3 seenInMirror(glm::vec3 surface, glm::vec3 reflected, float w) {
    const glm::vec3 display = toDisplay((1.0f - w) * fromDisplay(surface) + w * fromDisplay(reflected));
    return glm::u8vec3(glm::round(glm::clamp(display, 0.0f, 1.0f) * 255.0f));
}

// The red sphere's colour through a half-reflective blue mirror, and the mirror over black.
inline const glm::vec3 kBlue{0, 0, 1};
inline const glm::u8vec3 kRed{255, 0, 0};
inline const glm::u8vec3 kRedInMirror = seenInMirror(kBlue, {1, 0, 0}, 0.5f);
inline const glm::u8vec3 kGreenInMirror = seenInMirror(kBlue, {0, 1, 0}, 0.5f);
inline const glm::u8vec3 kMirrorOverBlack = seenInMirror(kBlue, {0, 0, 0}, 0.5f);

inline json tiltedMirrorScene() {
    json s = baseScene({0, 0, 4}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {10, 30, 0}));
    s["objects"].push_back(sphere("ball", {0.6f, 0.3f, 0.8f}, 0.12f, {1, 0, 0}));
    return s;
}


// A small mirror with objects around it, so that reflected objects would land outside it.
inline json stencilScene() {
    json s = baseScene({0, 0.5f, 4}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {0, 25, 0}, {1.2f, 1.0f}));
    s["objects"].push_back(sphere("ball", {0.9f, 0.6f, 0.9f}, 0.35f, {1, 0, 0}));
    s["objects"].push_back(sphere("ball2", {-0.8f, -0.4f, 1.2f}, 0.3f, {0, 1, 0}));
    return s;
}

// A green box behind the mirror, hidden from the camera by the mirror itself.
inline json behindMirrorScene() {
    json s = baseScene({0, 0, 4}, {0, 0, 0});
    s["objects"].push_back(mirrorQuad("mirror", {0, 0, 0}, {0, 0, 0}, {3, 3}));
    s["objects"].push_back({{"name", "hidden"}, {"shape", "box"}, {"size", {0.6, 0.6, 0.6}},
                            {"transform", {{"translate", {0.3, 0.2, -1.5}}}}, {"material", unlit({0, 1, 0})}});
    return s;
}

// Two mirrors facing each other across x, a red ball between them, the camera looking at the
// left one: image k of the ball lies at a known x and its radiance is dimmed by reflectivity^k
// (a mid red, so that the dimming shows through the display transform).
inline json facingMirrorsScene() {
    json s = baseScene({1.8f, 0.3f, 2.5f}, {-2, 0, 0});
    json left = mirrorQuad("left", {-2, 0, 0}, {0, 90, 0}, {6, 3}, 0.8f);
    json right = mirrorQuad("right", {2, 0, 0}, {0, -90, 0}, {6, 3}, 0.8f);
    left["material"] = unlit({0, 0, 0});
    right["material"] = unlit({0, 0, 0});
    s["objects"].push_back(left);
    s["objects"].push_back(right);
    s["objects"].push_back(sphere("ball", {0.5f, 0, 0}, 0.25f, {0.5f, 0, 0}));
    return s;
}

}  // namespace speculum::test
