// Reflection matrices for a plane through P with unit normal N. No GL.
#pragma once

#include <glm/glm.hpp>

#include "speculum/scene.hpp"

namespace speculum {

// Closed form (Householder): R = [[I - 2 N Nᵀ, 2 (P·N) N], [0, 1]].
glm::mat4 reflectionMatrix(const Plane& plane);

// The textbook construction, step by step: translate P to the origin, rotate N onto +z,
// mirror z with S(1, 1, -1), then undo the rotation and the translation:
// R = T(P) · Rot⁻¹ · S(1,1,-1) · Rot · T(-P).
glm::mat4 reflectionMatrixTextbook(const Plane& plane);

// The rotation that takes unit vector n onto +z (used by the textbook construction).
glm::mat3 rotationOntoZ(glm::vec3 n);

}  // namespace speculum
