// Building a scene in code: the built-in shapes, objects that draw them, and mirrors whose plane
// is fitted to their geometry (what the scene loader does for a file).
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "speculum/scene.hpp"

namespace speculum {

// Built-in shapes, generated in object space with counter-clockwise front faces.
// In the local XY plane, centred, front face +Z.
Mesh makeQuad(glm::vec2 size);
// Centred, axis-aligned, faces pointing out.
Mesh makeBox(glm::vec3 size);
// Centred UV sphere.
Mesh makeSphere(float radius, int segments = 48, int rings = 24);

// Sets every vertex's tangent from the mesh's positions, normals and UVs (Lengyel 2001,
// "Computing Tangent Space Basis Vectors for an Arbitrary Mesh"): the direction of increasing u,
// orthogonal to the normal, unit length, and w = ±1 so that cross(normal, tangent) · w points
// along decreasing v, up the image as glTF's normal maps have it (glTF 2.0 §3.9.3). Vertices
// whose triangles map no UV area get any unit vector perpendicular to the normal. The shapes
// above and the model importer call it; a mesh built in code that uses a normal map should too.
void generateTangents(Mesh& mesh);

// Why fitPlane found no plane.
enum class PlaneFitFailure {
    NoArea,     // no triangles, or all of them degenerate (zero area, within float precision)
    NotPlanar,  // not all vertices on one plane
};

// The plane of a mirror's geometry in object space, its normal the front-face normal.
// Returns nullopt when the parts are not all coplanar (within a tolerance relative to their size)
// or have no area, and then sets *why where given.
std::optional<Plane> fitPlane(const Scene& scene, const Object& object, PlaneFitFailure* why = nullptr);

// Appends `mesh` to scene.meshes and an object named `name` that draws it with `material`,
// placed by `transform` (also its rest transform, which animations start from). Returns the new
// object; the reference is valid until scene.objects next changes.
Object& addObject(Scene& scene, std::string name, Mesh mesh, const Material& material = {},
                  const Transform& transform = {});

// Makes `object`, whose parts are meshes of `scene`, a mirror: `mirror` with its local_plane
// fitted to the geometry (fitPlane). Throws speculum::Error naming the object when the geometry
// has no area or is not planar, and then leaves `object` unchanged.
void makeMirror(const Scene& scene, Object& object, Mirror mirror = {});

}  // namespace speculum
