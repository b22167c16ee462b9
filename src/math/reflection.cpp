// Reflection matrices, closed form and textbook construction.
#include "math/reflection.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "util/assert.hpp"

namespace speculum {

glm::mat4 reflectionMatrix(const Plane& plane) {
    // Plane's contract; its equation(), which the clip planes use beside this matrix, needs it.
    SPECULUM_ASSERT(std::abs(glm::length(plane.normal) - 1.0f) < 1e-3f, "a reflection plane's normal is unit length");
    const glm::vec3 n = glm::normalize(plane.normal);
    const float pn = glm::dot(plane.point, n);
    // glm is column-major: m[column][row].
    glm::mat4 r(1.0f);
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) r[col][row] = (row == col ? 1.0f : 0.0f) - 2.0f * n[row] * n[col];
    r[3] = glm::vec4(2.0f * pn * n, 1.0f);
    return r;
}

glm::mat3 rotationOntoZ(glm::vec3 n) {
    n = glm::normalize(n);
    // Rotate about the axis n × z by the angle between n and z (Rodrigues' formula).
    const glm::vec3 z{0.0f, 0.0f, 1.0f};
    const float c = glm::dot(n, z);
    if (c > 1.0f - 1e-7f) return glm::mat3(1.0f);
    if (c < -1.0f + 1e-7f) return glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, -1));
    const glm::vec3 axis = glm::normalize(glm::cross(n, z));
    const float angle = std::acos(c);
    return glm::mat3(glm::rotate(glm::mat4(1.0f), angle, axis));
}

glm::mat4 reflectionMatrixTextbook(const Plane& plane) {
    const glm::mat4 to_origin = glm::translate(glm::mat4(1.0f), -plane.point);
    const glm::mat4 rot = glm::mat4(rotationOntoZ(plane.normal));
    const glm::mat4 mirror_z = glm::scale(glm::mat4(1.0f), {1.0f, 1.0f, -1.0f});
    const glm::mat4 back = glm::translate(glm::mat4(1.0f), plane.point);
    return back * glm::transpose(rot) * mirror_z * rot * to_origin;
}

}  // namespace speculum
