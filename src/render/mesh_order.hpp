// The GPU's copy of a mesh, reordered for the vertex stage: identical vertices welded, triangles
// in vertex-cache order, then grouped to lower overdraw, vertices in first-use order
// (meshoptimizer; Forsyth's and Sander et al.'s orderings). The scene's own mesh, which the
// reference tracer and the tests read, keeps its order.
#pragma once

#include <cstdint>
#include <vector>

#include "speculum/scene.hpp"

namespace speculum {

struct OrderedMesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // the same triangles, each with its corners in order
};

OrderedMesh orderForVertexCache(const Mesh& mesh);

// The same surface with about `ratio` of its triangles, for views where the mesh is seen only
// in a reflection (render.reflection_lod): meshoptimizer's edge-collapse simplifier (Garland and
// Heckbert's quadric error metric) over the welded mesh, each collapse moving a vertex onto a
// neighbour, so every remaining vertex is one of the mesh's own. Open borders and attribute seams
// stay where they are (no cracks open along them); collapsing stops before the error would pass kReflectionLodMaxError of
// the mesh's extent. The indices refer to `mesh.vertices`, in vertex-cache order; a ratio outside
// (0, 1), or NaN, keeps them all.
inline constexpr float kReflectionLodMaxError = 0.02f;
std::vector<std::uint32_t> simplifyForReflections(const OrderedMesh& mesh, float ratio);

}  // namespace speculum
