// Clusters, vertex-cache and overdraw order, and reflections' level of detail, through meshoptimizer.
#include "render/mesh_order.hpp"

#include <algorithm>

#include <meshoptimizer.h>

namespace speculum {

namespace {

glm::vec3 vec3Of(const float v[3]) { return {v[0], v[1], v[2]}; }

}  // namespace

// `indices` regrouped into clusters of at most kClusterVertices vertices and kClusterTriangles
// triangles, with their bounds. meshoptimizer's greedy builder grows each cluster from its
// neighbours, weighing closeness against the spread of normals (which a cluster's cone must
// hold, so the narrower the more often it faces away). The clusters are then sorted outside in,
// as meshopt_optimizeOverdraw sorts its own (Sander, Nehab and Barczak, "Fast Triangle
// Reordering for Vertex Locality and Reduced Overdraw", SIGGRAPH 2007): by how far each lies
// out along its own normal from the mesh's centre, so that a closed mesh's outer surfaces tend
// to be drawn first and hide what lies behind them; and each cluster's triangles are put in
// vertex-cache order.
std::vector<MeshCluster> groupIntoClusters(std::vector<std::uint32_t>& indices, const std::vector<Vertex>& vertices) {
    if (indices.empty() || vertices.empty()) return {};
    const float* positions = &vertices[0].position.x;
    const std::size_t vertex_count = vertices.size();
    const std::size_t bound = meshopt_buildMeshletsBound(indices.size(), kClusterVertices, kClusterTriangles);
    std::vector<meshopt_Meshlet> meshlets(bound);
    std::vector<unsigned int> meshlet_vertices(bound * kClusterVertices);
    std::vector<unsigned char> meshlet_triangles(bound * kClusterTriangles * 3);
    // Cone weight 0.5: between the tightest clusters (0) and the narrowest cones (1).
    meshlets.resize(meshopt_buildMeshlets(meshlets.data(), meshlet_vertices.data(), meshlet_triangles.data(),
                                          indices.data(), indices.size(), positions, vertex_count, sizeof(Vertex),
                                          kClusterVertices, kClusterTriangles, 0.5f));
    std::vector<MeshCluster> clusters(meshlets.size());
    glm::vec3 mesh_centre{0.0f};
    for (std::size_t i = 0; i < meshlets.size(); ++i) {
        const meshopt_Meshlet& m = meshlets[i];
        const meshopt_Bounds b =
            meshopt_computeMeshletBounds(&meshlet_vertices[m.vertex_offset], &meshlet_triangles[m.triangle_offset],
                                         m.triangle_count, positions, vertex_count, sizeof(Vertex));
        MeshCluster& c = clusters[i];
        c.centre = vec3Of(b.center);
        c.radius = b.radius;
        c.cone_apex = vec3Of(b.cone_apex);
        c.cone_axis = vec3Of(b.cone_axis);
        c.cone_cutoff = b.cone_cutoff;
        c.index_count = m.triangle_count * 3;
        mesh_centre += c.centre * float(m.triangle_count);
    }
    mesh_centre /= float(indices.size() / 3);
    std::vector<std::size_t> order(meshlets.size());
    std::vector<float> outward(meshlets.size());  // the sort key, once per cluster
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
        outward[i] = glm::dot(clusters[i].centre - mesh_centre, clusters[i].cone_axis);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return outward[a] > outward[b]; });

    std::vector<MeshCluster> sorted;
    sorted.reserve(clusters.size());
    std::vector<std::uint32_t> grouped;
    grouped.reserve(indices.size());
    for (std::size_t i : order) {
        const meshopt_Meshlet& m = meshlets[i];
        MeshCluster c = clusters[i];
        c.first_index = static_cast<std::uint32_t>(grouped.size());
        for (std::size_t k = 0; k < c.index_count; ++k)
            grouped.push_back(meshlet_vertices[m.vertex_offset + meshlet_triangles[m.triangle_offset + k]]);
        meshopt_optimizeVertexCache(&grouped[c.first_index], &grouped[c.first_index], c.index_count, vertex_count);
        sorted.push_back(c);
    }
    indices = std::move(grouped);
    return sorted;
}

OrderedMesh orderForVertexCache(const Mesh& mesh) {
    OrderedMesh out;
    const std::size_t index_count = mesh.indices.size();
    if (index_count == 0 || mesh.vertices.empty()) {
        out.vertices = mesh.vertices;
        out.indices = mesh.indices;
        return out;
    }
    // Corners that are byte-for-byte the same vertex become one: OBJ and unindexed glTF give one
    // vertex per corner, so each vertex would be shaded once per triangle. llvmpipe runs the
    // vertex stage on one thread.
    std::vector<unsigned int> remap(mesh.vertices.size());
    const std::size_t vertex_count = meshopt_generateVertexRemap(remap.data(), mesh.indices.data(), index_count,
                                                                 mesh.vertices.data(), mesh.vertices.size(), sizeof(Vertex));
    out.indices.resize(index_count);
    meshopt_remapIndexBuffer(out.indices.data(), mesh.indices.data(), index_count, remap.data());
    out.vertices.resize(vertex_count);
    meshopt_remapVertexBuffer(out.vertices.data(), mesh.vertices.data(), mesh.vertices.size(), sizeof(Vertex),
                              remap.data());

    // Triangles grouped into clusters that views can skip, the clusters ordered against
    // overdraw, each cluster's triangles in vertex-cache order; then the vertices in first-use
    // order (the clusters' bounds are positions, which that keeps).
    out.clusters = groupIntoClusters(out.indices, out.vertices);
    meshopt_optimizeVertexFetch(out.vertices.data(), out.indices.data(), out.indices.size(), out.vertices.data(),
                                vertex_count, sizeof(Vertex));
    return out;
}

std::vector<std::uint32_t> simplifyForReflections(const OrderedMesh& mesh, float ratio) {
    const std::size_t index_count = mesh.indices.size();
    if (index_count == 0 || !(ratio > 0.0f && ratio < 1.0f)) return mesh.indices;
    const std::size_t target = std::max<std::size_t>(3, static_cast<std::size_t>(double(index_count / 3) * ratio) * 3);
    std::vector<std::uint32_t> out(index_count);
    // Border vertices stay put: a seam whose two sides differ by a rounding (a UV sphere's
    // φ = 0 and 2π columns) is two open borders to the simplifier, which would otherwise thin
    // them differently and open cracks between them.
    out.resize(meshopt_simplify(out.data(), mesh.indices.data(), index_count, &mesh.vertices[0].position.x,
                                mesh.vertices.size(), sizeof(Vertex), target, kReflectionLodMaxError,
                                meshopt_SimplifyLockBorder, nullptr));
    meshopt_optimizeVertexCache(out.data(), out.data(), out.size(), mesh.vertices.size());
    return out;
}

}  // namespace speculum
