// The normal-mapped card of the normal map tests (tests/unit/normal_map_test.cpp for the tracer,
// tests/render/normal_map_test.cpp for the rasterizer): a 2 × 2 quad facing +z whose map leans
// 30° towards the tangent frame's +X on its left half and 30° up the image on its right half, and
// the radiance mesh.frag must give it under one directional light, worked out here from the map's
// texels and the quad's UV layout, never from the renderer's tangents.
#pragma once

#include <cmath>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "speculum/image.hpp"

namespace speculum::normal_map_card {

constexpr int kMapSize = 16;
constexpr float kTilt = 0.5235987756f;  // 30°
const glm::vec3 kLeft{std::sin(kTilt), 0.0f, std::cos(kTilt)};   // towards +X (along u)
const glm::vec3 kRight{0.0f, std::sin(kTilt), std::cos(kTilt)};  // towards +Y: up the image
constexpr float kBase = 0.8f;        // grey, metallic 0, roughness 1
constexpr float kIntensity = 3.0f;   // one white directional light
// Towards the light: up, right and in front, so that each half's tilt changes n·l differently.
inline glm::vec3 toLight() { return glm::normalize(glm::vec3(0.5f, 0.6f, 1.0f)); }

inline glm::u8vec3 encode(glm::vec3 n) { return glm::u8vec3(glm::round((n * 0.5f + 0.5f) * 255.0f)); }
inline glm::vec3 decode(glm::u8vec3 c) { return glm::vec3(c) / 255.0f * 2.0f - 1.0f; }

// The map: columns left of the middle hold kLeft, the others kRight (8-bit, as stored).
inline Image map() {
    Image image{kMapSize, kMapSize, std::vector<std::uint8_t>(std::size_t(kMapSize * kMapSize * 4))};
    for (int y = 0; y < kMapSize; ++y)
        for (int x = 0; x < kMapSize; ++x) {
            const glm::u8vec3 c = encode(x < kMapSize / 2 ? kLeft : kRight);
            std::uint8_t* p = &image.rgba[std::size_t(y * kMapSize + x) * 4];
            p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
        }
    return image;
}

// The map's normal at u in tangent space, from its stored bytes (away from the middle seam).
inline glm::vec3 tangentSpaceNormal(float u) { return glm::normalize(decode(encode(u < 0.5f ? kLeft : kRight))); }


// mesh.frag's shade() for this material under the one light and a black environment: metallic 0,
// roughness 1 (α = 1, so D = 1/π; Smith-Schlick k = (1 + 1)² / 8), Schlick's F with f0 = 0.04.
inline float radiance(glm::vec3 n, glm::vec3 v, glm::vec3 l) {
    const float pi = 3.14159265358979f;
    const float n_dot_l = glm::dot(n, l);
    if (n_dot_l <= 0.0f) return 0.0f;
    const float n_dot_v = std::max(glm::dot(n, v), 1e-4f);
    const glm::vec3 h = glm::normalize(l + v);
    const float f = 0.04f + 0.96f * std::pow(1.0f - std::clamp(glm::dot(h, v), 0.0f, 1.0f), 5.0f);
    const float d = 1.0f / pi, k = 0.5f;
    const float g = (n_dot_v / (n_dot_v * (1.0f - k) + k)) * (n_dot_l / (n_dot_l * (1.0f - k) + k));
    const float specular = d * g * f / (4.0f * n_dot_v * n_dot_l);
    const float diffuse = (1.0f - f) * kBase / pi;
    return (diffuse + specular) * kIntensity * n_dot_l;
}

inline nlohmann::json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

// The scene: the camera on +z looking at the card, black surroundings, no MSAA; the card rotated
// by `rotate_z_deg` about its normal, its map read from `map_path`.
inline nlohmann::json scene(const std::string& map_path, float rotate_z_deg = 0.0f) {
    using nlohmann::json;
    const glm::vec3 l = toLight();
    return {{"camera", {{"position", {0, 0, 3}}, {"target", {0, 0, 0}}, {"fov_y", 50}, {"near", 0.1}, {"far", 100}}},
            {"environment", {{"color", {0, 0, 0}}}},
            {"lights", json::array({{{"type", "directional"}, {"direction", vec(-l)}, {"intensity", kIntensity}}})},
            {"objects", json::array({{{"name", "card"},
                                      {"shape", "quad"},
                                      {"size", {2, 2}},
                                      {"transform", {{"rotate", {0, 0, rotate_z_deg}}}},
                                      {"material", {{"color", {kBase, kBase, kBase}},
                                                    {"metallic", 0},
                                                    {"roughness", 1},
                                                    {"normal_texture", map_path}}}}})},
            {"render", {{"msaa", 1}}}};
}

// A KHR_texture_transform on the map: u' = cos·(sx·u) + sin·(sy·v) + ox and
// v' = −sin·(sx·u) + cos·(sy·v) + oy (the extension's T · R · S, written out).
struct MapTransform {
    float rotation = 0.0f;  // radians
    glm::vec2 scale{1.0f};
    glm::vec2 offset{0.0f};
    glm::vec2 apply(glm::vec2 uv) const {
        const float c = std::cos(rotation), s = std::sin(rotation);
        const glm::vec2 k = uv * scale;
        return {c * k.x + s * k.y + offset.x, -s * k.x + c * k.y + offset.y};
    }
};

// Where a ray from `origin` along `d` meets the card (rotated by `rotate_z_deg`) at uv safely
// inside one half (away from the seam and the edges, where filtering mixes texels): its expected
// radiance seen along −d, the map looked up at u' + `u_offset` (the scroll, after `transform`).
// False where it misses or lands near a seam.
//
// In the quad's object space, u runs along +x and v along +y (speculum/shapes.hpp: uv (0, 0) at
// the corner (−x, −y)), and image row 0 is v = 0 (gpu_scene.cpp), so up the map is −y untransformed.
// Under a transform the map is drawn turned: its +X runs where u' grows with v' held, i.e. along
// the card's line of constant v', perpendicular to v''s gradient; its +Y runs against v', along
// the line of constant u'. Worked out from the gradients of the map above, not from L⁻¹. (The
// two are perpendicular, and so the frame orthonormal, for the turns and uniform or mirroring
// scales the tests use.)
inline bool expectedAlong(glm::vec3 origin, glm::vec3 d, float rotate_z_deg, float& out, float u_offset = 0.0f,
                          const MapTransform& transform = {}) {
    if (!(d.z < 0.0f) || !(origin.z > 0.0f)) return false;
    const glm::vec3 p = origin + d * (-origin.z / d.z);
    const float a = glm::radians(rotate_z_deg), c = std::cos(a), s = std::sin(a);
    const glm::vec2 local{c * p.x + s * p.y, -s * p.x + c * p.y};  // Rz(−a) p
    const glm::vec2 uv = (local + 1.0f) * 0.5f;
    if (uv.x < 0.1f || uv.x > 0.9f || uv.y < 0.1f || uv.y > 0.9f) return false;
    const float u = transform.apply(uv).x + u_offset;
    const float tile_u = u - std::floor(u);
    if (!((tile_u > 0.1f && tile_u < 0.4f) || (tile_u > 0.6f && tile_u < 0.9f))) return false;
    // Gradients over the card's local (x, y), where uv = (local + 1) / 2.
    const glm::vec2 origin_uv = transform.apply({0, 0});
    const glm::vec2 grad_u = (glm::vec2(transform.apply({1, 0}).x, transform.apply({0, 1}).x) - origin_uv.x) * 0.5f;
    const glm::vec2 grad_v = (glm::vec2(transform.apply({1, 0}).y, transform.apply({0, 1}).y) - origin_uv.y) * 0.5f;
    glm::vec2 along_u{grad_v.y, -grad_v.x};  // ⊥ ∇v'
    if (glm::dot(along_u, grad_u) < 0.0f) along_u = -along_u;
    glm::vec2 along_v{grad_u.y, -grad_u.x};  // ⊥ ∇u'
    if (glm::dot(along_v, grad_v) < 0.0f) along_v = -along_v;
    const glm::vec3 tangent(glm::normalize(along_u), 0.0f), up_the_map(-glm::normalize(along_v), 0.0f);
    const glm::vec3 m = tangentSpaceNormal(tile_u);
    const glm::vec3 n_object = glm::normalize(m.x * tangent + m.y * up_the_map + m.z * glm::vec3(0, 0, 1));
    const glm::vec3 n{c * n_object.x - s * n_object.y, s * n_object.x + c * n_object.y, n_object.z};  // Rz(a)
    out = radiance(n, -d, toLight());
    return true;
}

}  // namespace speculum::normal_map_card
