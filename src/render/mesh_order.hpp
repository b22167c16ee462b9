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

}  // namespace speculum
