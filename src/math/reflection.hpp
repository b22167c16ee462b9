// Reflection matrices for a plane through P with unit normal N. No GL.
#pragma once

#include <glm/glm.hpp>

#include "speculum/geometry.hpp"

namespace speculum {

// reflectionMatrix(const Plane&), the closed form, is declared in speculum/geometry.hpp.

// The textbook construction, step by step: translate P to the origin, rotate N onto +z,
// mirror z with S(1, 1, -1), then undo the rotation and the translation:
// R = T(P) · Rot⁻¹ · S(1,1,-1) · Rot · T(-P).
glm::mat4 reflectionMatrixTextbook(const Plane& plane);

// The rotation that takes unit vector n onto +z (used by the textbook construction).
glm::mat3 rotationOntoZ(glm::vec3 n);

}  // namespace speculum
