// Planes under affine transforms. No GL.
#pragma once

#include <glm/glm.hpp>

#include "speculum/geometry.hpp"

namespace speculum {

// A plane moved by an affine matrix: the point by M, the normal by the inverse transpose of M's
// 3x3 part (normals are covectors). A mirror transform (det < 0) keeps the normal on the side of
// the transformed front face because the winding flips with it.
inline Plane transformPlane(const Plane& plane, const glm::mat4& m) {
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m)));
    Plane out;
    out.point = glm::vec3(m * glm::vec4(plane.point, 1.0f));
    out.normal = glm::normalize(normal_matrix * plane.normal);
    return out;
}

// A plane equation (a, b, c, d) with ax+by+cz+d = 0, expressed in the coordinates x' where
// x = M x': the plane row vector times M (so that p·(M x') = (p M)·x').
inline glm::vec4 pullBackPlane(const glm::vec4& equation, const glm::mat4& m) {
    return equation * m;  // glm: row vector times matrix
}

}  // namespace speculum
