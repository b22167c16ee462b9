// Geometry shared by the scene model and the view math: planes, axis-aligned boxes and the
// reflection matrix of a plane. No GL.
#pragma once

#include <glm/glm.hpp>

namespace speculum {

// An axis-aligned box; the default one is empty and grows with extend().
struct Aabb {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};
    bool empty() const { return min.x > max.x; }
    // Corner i of 8: bit 0 picks max.x over min.x, bit 1 max.y, bit 2 max.z.
    glm::vec3 corner(int i) const {
        return {i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z};
    }
    void extend(glm::vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    bool operator==(const Aabb&) const = default;
};

// A plane through `point` with unit `normal`; the normal side is the front.
struct Plane {
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    float signedDistance(glm::vec3 x) const { return glm::dot(normal, x - point); }
    // (N, -N·P): dot with (x, 1) gives the signed distance.
    glm::vec4 equation() const { return {normal, -glm::dot(normal, point)}; }
};

// The reflection through a plane through P with unit normal N, in closed form (Householder):
// R = [[I - 2 N Nᵀ, 2 (P·N) N], [0, 1]].
glm::mat4 reflectionMatrix(const Plane& plane);

}  // namespace speculum
