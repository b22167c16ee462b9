// Vertex-cache and overdraw order, and reflections' level of detail, through meshoptimizer.
#include "render/mesh_order.hpp"

#include <algorithm>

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
