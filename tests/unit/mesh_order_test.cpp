// The GPU's vertex-cache order of a mesh draws the same triangles, facing the same way, with each
// distinct vertex once.
#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "render/mesh_order.hpp"

namespace speculum {
namespace {

// An n × n grid of quads as an OBJ import leaves it: every corner its own vertex.
Mesh unweldedGrid(int n) {
    Mesh mesh;
    const auto corner = [&](int x, int y) {
        Vertex v{};
        v.position = {float(x), float(y), 0.0f};
        v.normal = {0.0f, 0.0f, 1.0f};
        v.uv = {float(x) / float(n), float(y) / float(n)};
        mesh.indices.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
        mesh.vertices.push_back(v);
    };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            corner(x, y), corner(x + 1, y), corner(x + 1, y + 1);
            corner(x, y), corner(x + 1, y + 1), corner(x, y + 1);
        }
    return mesh;
}

using Key = std::array<float, 3>;
Key key(const Vertex& v) { return {v.position.x, v.position.y, v.position.z}; }

// Each triangle as its corners' positions, rotated to start at the smallest: the same triangle
// facing the same way gives the same tuple whatever corner it starts at.
std::multiset<std::array<Key, 3>> triangles(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices) {
    std::multiset<std::array<Key, 3>> out;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        std::array<Key, 3> c{key(vertices.at(indices[t])), key(vertices.at(indices[t + 1])), key(vertices.at(indices[t + 2]))};
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        out.insert(c);
    }
    return out;
}

// Average cache miss ratio (vertex shader runs per triangle) of a FIFO post-transform cache.
double missesPerTriangle(const std::vector<std::uint32_t>& indices, std::size_t cache_size) {
    std::vector<std::uint32_t> fifo;
    std::size_t misses = 0;
    for (std::uint32_t i : indices) {
        if (std::find(fifo.begin(), fifo.end(), i) != fifo.end()) continue;
        ++misses;
        fifo.push_back(i);
        if (fifo.size() > cache_size) fifo.erase(fifo.begin());
    }
    return double(misses) / double(indices.size() / 3);
}

TEST(MeshOrder, WeldsCornersAndKeepsEveryTriangleAndItsWinding) {
    const int n = 12;
    const Mesh mesh = unweldedGrid(n);
    const OrderedMesh ordered = orderForVertexCache(mesh);
    // (n + 1)² distinct vertices, each once.
    EXPECT_EQ(ordered.vertices.size(), std::size_t((n + 1) * (n + 1)));
    std::set<Key> distinct;
    for (const Vertex& v : ordered.vertices) distinct.insert(key(v));
    EXPECT_EQ(distinct.size(), ordered.vertices.size());
    ASSERT_EQ(ordered.indices.size(), mesh.indices.size());
    for (std::uint32_t i : ordered.indices) ASSERT_LT(i, ordered.vertices.size());
    EXPECT_EQ(triangles(ordered.vertices, ordered.indices), triangles(mesh.vertices, mesh.indices));
}

TEST(MeshOrder, SharesVerticesThroughTheCache) {
    const OrderedMesh ordered = orderForVertexCache(unweldedGrid(24));
    // Unwelded, every corner misses: 3 per triangle. A regular grid in a good order approaches
    // 0.5 (each vertex shared by six triangles); 16-entry FIFO, as a GPU's is a few dozen.
    EXPECT_LT(missesPerTriangle(ordered.indices, 16), 1.0);
}

TEST(MeshOrder, KeepsAnEmptyMeshEmpty) {
    const OrderedMesh ordered = orderForVertexCache(Mesh{});
    EXPECT_TRUE(ordered.vertices.empty());
    EXPECT_TRUE(ordered.indices.empty());
}

}  // namespace
}  // namespace speculum
