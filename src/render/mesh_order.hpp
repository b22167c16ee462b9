// The GPU's copy of a mesh, reordered for the vertex stage: identical vertices welded, triangles
// grouped into clusters that a view can skip, the clusters ordered to lower overdraw, each in
// vertex-cache order, vertices in first-use order (meshoptimizer; Forsyth's and Sander et al.'s
// orderings). The scene's own mesh, which the reference tracer and the tests read, keeps its
// order.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "speculum/scene.hpp"

namespace speculum {

// A run of a mesh's triangles that a view may skip as a whole (Wihlidal, "Optimizing the
// Graphics Pipeline with Compute", GDC 2016; meshoptimizer's cluster bounds): a sphere around
// them, and a cone holding every triangle's normal. An eye for which
// dot(normalize(cone_apex − eye), cone_axis) > cone_cutoff sees the back of every one of them
// (facesAwayFrom).
struct MeshCluster {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
    glm::vec3 cone_apex{0.0f};
    glm::vec3 cone_axis{0.0f, 0.0f, 1.0f};
    float cone_cutoff = 1.0f;  // 1: no eye sees only back faces (the normals spread too far)
    std::uint32_t first_index = 0, index_count = 0;
};

struct OrderedMesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // the same triangles, each with its corners in order
    std::vector<MeshCluster> clusters;   // consecutive runs of `indices`, covering them all
};

// Whether an eye at `eye` (the cluster's own space) sees only the back of every triangle of
// `cluster`: meshoptimizer's cone test. It holds in any affine image of that space too, since a
// triangle's facing relative to a point is the sign of a determinant that an affine map only
// scales (and a negative determinant flips the winding with it).
// Strict, so that an eye at the apex itself (where the direction is undefined) culls nothing;
// a cutoff of 1 is meshoptimizer's "normals spread too far" (with no apex or axis to test).
inline bool facesAwayFrom(const MeshCluster& cluster, glm::vec3 eye) {
    if (cluster.cone_cutoff >= 1.0f) return false;
    const glm::vec3 to_apex = cluster.cone_apex - eye;
    return glm::dot(to_apex, cluster.cone_axis) > cluster.cone_cutoff * glm::length(to_apex);
}

// Meshes of up to kClusterTriangles triangles are one cluster: a view tests it as a whole.
inline constexpr std::size_t kClusterVertices = 64, kClusterTriangles = 124;
OrderedMesh orderForVertexCache(const Mesh& mesh);

// `indices` (triangles of `vertices`) regrouped into clusters of at most kClusterVertices
// vertices and kClusterTriangles triangles, outside in, each in vertex-cache order; their runs
// and bounds.
std::vector<MeshCluster> groupIntoClusters(std::vector<std::uint32_t>& indices, const std::vector<Vertex>& vertices);

// The same surface with about `ratio` of its triangles, for views where the mesh is seen only
// in a reflection (render.reflection_lod): meshoptimizer's edge-collapse simplifier (Garland and
// Heckbert's quadric error metric) over the welded mesh, each collapse moving a vertex onto a
// neighbour, so every remaining vertex is one of the mesh's own. Open borders and attribute seams
// stay where they are (no cracks open along them); collapsing stops before the error would pass kReflectionLodMaxError of
// the mesh's extent. The indices refer to `mesh.vertices`, in vertex-cache order (not clusters:
// see groupIntoClusters); a ratio outside (0, 1), or NaN, keeps them all.
inline constexpr float kReflectionLodMaxError = 0.02f;
std::vector<std::uint32_t> simplifyForReflections(const OrderedMesh& mesh, float ratio);

}  // namespace speculum
