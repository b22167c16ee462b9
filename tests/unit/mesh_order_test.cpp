// The GPU's vertex-cache order of a mesh draws the same triangles, facing the same way, with each
// distinct vertex once; its reflection LOD keeps the surface's shape, closed, with about the
// share of triangles asked for.
#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "render/mesh_order.hpp"
#include "speculum/shapes.hpp"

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


// Each undirected edge between two positions, counted over the triangles with area (seams, where
// the same position is two vertices of different UVs, count as one position).
std::map<std::pair<Key, Key>, int> edgeUses(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices) {
    std::map<std::pair<Key, Key>, int> uses;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        // Positions to 1e-5: a UV sphere's seam repeats its first column at φ = 2π, where sin
        // and cos round differently.
        const auto at = [&](std::size_t i) {
            const glm::vec3 p = glm::round(vertices.at(indices[i]).position * 1e5f);
            return Key{p.x, p.y, p.z};
        };
        const Key k[3] = {at(t), at(t + 1), at(t + 2)};
        if (k[0] == k[1] || k[1] == k[2] || k[2] == k[0]) continue;  // a UV sphere's pole: no area
        for (int e = 0; e < 3; ++e) {
            Key a = k[e], b = k[(e + 1) % 3];
            if (b < a) std::swap(a, b);
            ++uses[{a, b}];
        }
    }
    return uses;
}

TEST(ReflectionLod, ASimplifiedSphereStaysClosedAndRoundWithAtMostTheShareOfTriangles) {
    constexpr float kRadius = 1.0f;
    const OrderedMesh sphere = orderForVertexCache(makeSphere(kRadius, 48, 24));
    const std::size_t triangles_before = sphere.indices.size() / 3;
    for (const float ratio : {0.5f, 0.25f}) {
        const std::vector<std::uint32_t> lod = simplifyForReflections(sphere, ratio);
        ASSERT_EQ(lod.size() % 3, 0u);
        const std::size_t kept = lod.size() / 3;
        EXPECT_LE(double(kept), ratio * double(triangles_before) + 1.0) << ratio;
        EXPECT_GE(double(kept), 0.3 * ratio * double(triangles_before)) << ratio;  // not collapsed to nothing
        for (std::uint32_t i : lod) ASSERT_LT(i, sphere.vertices.size());
        // Closed: every edge between two positions borders exactly two triangles (no hole shows
        // the mirror's background through a reflected object), as in the sphere itself.
        for (const auto& [edge, uses] : edgeUses(sphere.vertices, sphere.indices)) ASSERT_EQ(uses, 2) << "the sphere itself";
        for (const auto& [edge, uses] : edgeUses(sphere.vertices, lod)) EXPECT_EQ(uses, 2) << "ratio " << ratio;
        // Round: each triangle's centre lies within the error bound of the sphere (a flat facet's
        // centre is nearer the centre than its corners, which are the sphere's own vertices), and
        // none faces inwards.
        float worst = 0.0f;
        for (std::size_t t = 0; t < lod.size(); t += 3) {
            const glm::vec3 a = sphere.vertices[lod[t]].position, b = sphere.vertices[lod[t + 1]].position,
                            c = sphere.vertices[lod[t + 2]].position;
            const glm::vec3 centre = (a + b + c) / 3.0f;
            worst = std::max(worst, kRadius - glm::length(centre));
            const glm::vec3 n = glm::cross(b - a, c - a);
            // Edge-on is allowed: a sliver between three consecutive vertices of the locked seam
            // lies in the seam's meridian plane.
            if (glm::length(n) > 1e-6f)
                EXPECT_GT(glm::dot(glm::normalize(n), glm::normalize(centre)), -1e-3f) << "a triangle turned inwards";
        }
        // The bound is relative to the mesh's extent (its diameter, 2): sagitta of the facets.
        EXPECT_LT(worst, 3.0f * kReflectionLodMaxError * 2.0f * kRadius) << ratio;
    }
}

TEST(ReflectionLod, AShareOfOneKeepsEveryTriangle) {
    const OrderedMesh sphere = orderForVertexCache(makeSphere(1.0f, 16, 8));
    EXPECT_EQ(simplifyForReflections(sphere, 1.0f), sphere.indices);
    EXPECT_TRUE(simplifyForReflections(OrderedMesh{}, 0.5f).empty());
}

TEST(MeshClusters, CoverEveryTriangleOnceInRunsWithinTheLimits) {
    const Mesh mesh = makeSphere(1.0f, 64, 32);
    const OrderedMesh ordered = orderForVertexCache(mesh);
    EXPECT_EQ(triangles(ordered.vertices, ordered.indices), triangles(mesh.vertices, mesh.indices));
    ASSERT_GT(ordered.clusters.size(), 1u);
    std::uint32_t next = 0;
    for (const MeshCluster& c : ordered.clusters) {
        EXPECT_EQ(c.first_index, next) << "clusters are consecutive runs";
        EXPECT_EQ(c.index_count % 3, 0u);
        EXPECT_LE(c.index_count / 3, kClusterTriangles);
        const std::set<std::uint32_t> used(ordered.indices.begin() + c.first_index,
                                           ordered.indices.begin() + c.first_index + c.index_count);
        EXPECT_LE(used.size(), kClusterVertices);
        // The sphere holds every corner.
        for (std::uint32_t i : used)
            EXPECT_LE(glm::distance(ordered.vertices[i].position, c.centre), c.radius * 1.0001f + 1e-6f);
        next += c.index_count;
    }
    EXPECT_EQ(next, ordered.indices.size());
}

// From any eye that the cone test says sees a cluster's back, each of its triangles faces away
// (counter-clockwise front faces: the eye is on the side its normal does not point to).
// From afar, about half a sphere faces away; the test must find most of those clusters.
TEST(MeshClusters, AClusterThatFacesAwayHasOnlyBackFacingTriangles) {
    const OrderedMesh sphere = orderForVertexCache(makeSphere(1.0f, 64, 32));
    std::size_t culled_far = 0, total = sphere.indices.size() / 3, checked = 0;
    for (const float distance : {1.05f, 1.5f, 4.0f, 100.0f})
        for (int k = 0; k < 40; ++k) {
            // Eyes spread over the sphere around the mesh (a golden-angle spiral).
            const float z = 1.0f - 2.0f * (float(k) + 0.5f) / 40.0f, r = std::sqrt(1.0f - z * z);
            const float phi = 2.399963f * float(k);
            const glm::vec3 eye = distance * glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
            for (const MeshCluster& c : sphere.clusters) {
                if (!facesAwayFrom(c, eye)) continue;
                for (std::uint32_t t = c.first_index; t < c.first_index + c.index_count; t += 3) {
                    const glm::vec3 a = sphere.vertices[sphere.indices[t]].position,
                                    b = sphere.vertices[sphere.indices[t + 1]].position,
                                    d = sphere.vertices[sphere.indices[t + 2]].position;
                    EXPECT_LE(glm::dot(glm::cross(b - a, d - a), eye - a), 1e-7f) << "a front face culled";
                    ++checked;
                }
                if (distance == 100.0f) culled_far += c.index_count / 3;
            }
        }
    EXPECT_GT(checked, 0u);
    const double share = double(culled_far) / double(40 * total);
    EXPECT_GT(share, 0.3) << "of the triangles skipped from afar, where half face away";
    EXPECT_LT(share, 0.5);
}

TEST(MeshClusters, AClosedBoxInOneClusterNeverFacesAway) {
    // Its normals point every way: no cone holds them (cutoff 1), and no eye, not even one at
    // its centre where meshoptimizer leaves the apex, may skip it.
    const OrderedMesh box = orderForVertexCache(makeBox({1.0f, 1.0f, 1.0f}));
    ASSERT_EQ(box.clusters.size(), 1u);
    for (const glm::vec3 eye : {glm::vec3(0.0f), glm::vec3(0.1f, 0.2f, 0.0f), glm::vec3(0.0f, 0.0f, 5.0f),
                                glm::vec3(-3.0f, 2.0f, -4.0f), box.clusters[0].cone_apex})
        EXPECT_FALSE(facesAwayFrom(box.clusters[0], eye)) << eye.x << " " << eye.y << " " << eye.z;
}

TEST(MeshClusters, NoEyeCullsAFlatClusterFromItsFront) {
    // A grid's clusters all face +z: from anywhere in front none faces away, from behind all.
    const OrderedMesh grid = orderForVertexCache(unweldedGrid(24));
    ASSERT_FALSE(grid.clusters.empty());
    for (const MeshCluster& c : grid.clusters) {
        EXPECT_FALSE(facesAwayFrom(c, {12.0f, 12.0f, 5.0f}));
        EXPECT_FALSE(facesAwayFrom(c, {-40.0f, 30.0f, 0.5f}));
        EXPECT_TRUE(facesAwayFrom(c, {12.0f, 12.0f, -5.0f}));
    }
}

}  // namespace
}  // namespace speculum
