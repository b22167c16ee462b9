// Built-in shapes, generated in object space with counter-clockwise front faces.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "speculum/scene.hpp"

namespace speculum {

// In the local XY plane, centred, front face +Z.
Mesh makeQuad(glm::vec2 size);
// Centred, axis-aligned, faces pointing out.
Mesh makeBox(glm::vec3 size);
// Centred UV sphere.
Mesh makeSphere(float radius, int segments = 48, int rings = 24);

// Why fitPlane found no plane.
enum class PlaneFitFailure {
    NoArea,     // no triangles, or all of them degenerate (zero area, within float precision)
    NotPlanar,  // not all vertices on one plane
};

// The plane of a mirror's geometry in object space, its normal the front-face normal.
// Returns nullopt when the parts are not all coplanar (within a tolerance relative to their size)
// or have no area, and then sets *why where given.
std::optional<Plane> fitPlane(const Scene& scene, const Object& object, PlaneFitFailure* why = nullptr);

}  // namespace speculum
