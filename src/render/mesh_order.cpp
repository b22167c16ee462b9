// Vertex-cache and overdraw order through meshoptimizer.
#include "render/mesh_order.hpp"

#include <meshoptimizer.h>

namespace speculum {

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

    meshopt_optimizeVertexCache(out.indices.data(), out.indices.data(), index_count, vertex_count);
    // Clusters of that order sorted outside in (threshold 1.05: at most 5 % more cache misses).
    meshopt_optimizeOverdraw(out.indices.data(), out.indices.data(), index_count, &out.vertices[0].position.x,
                             vertex_count, sizeof(Vertex), 1.05f);
    meshopt_optimizeVertexFetch(out.vertices.data(), out.indices.data(), index_count, out.vertices.data(),
                                vertex_count, sizeof(Vertex));
    return out;
}

}  // namespace speculum
