// The scene's meshes and textures on the GPU.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/objects.hpp"
#include "render/mesh_order.hpp"
#include "speculum/scene.hpp"

namespace speculum {

// A mesh's place in the scene's one vertex and one index buffer (GpuScene::vertexArray): every
// mesh is drawn through the same vertex array, so that no draw rebinds vertex buffers.
struct GpuMesh {
    GLint base_vertex = 0;        // its first vertex in the scene's vertex buffer
    GLsizei first_index = 0;      // its first index in the scene's index buffer
    GLsizei index_count = 0;      // the full mesh's, then its reflection LOD's (render.reflection_lod)
    GLsizei lod_index_count = 0;  // after the full ones; 0: no LOD (reflection_lod 1)
    bool vertex_colors = false;   // some vertex's colour is not white (surface_feature::kVertexColor)
    std::vector<MeshCluster> clusters;      // the full mesh's indices in runs a view may skip (from first_index)
    std::vector<MeshCluster> lod_clusters;  // the same for its reflection LOD's
};

// The mipmap levels a texture of width × height is stored with: the full chain where its
// sampler's minification reads mipmaps, else level 0 alone (none are generated).
int textureLevels(const TextureSampler& sampler, int width, int height);

class GpuScene {
public:
    // Meshes with their reflection LOD at scene.render.reflection_lod, and textures.
    void upload(const Scene& scene);
    // Rebuilds the meshes where `reflection_lod` differs from the one they were uploaded with;
    // whether it did. A share outside (0, 1), or NaN, is 1: no LOD.
    bool ensureReflectionLod(const Scene& scene, float reflection_lod);
    const GpuMesh& mesh(int index) const { return meshes_.at(index); }
    // Every mesh's vertices and indices (GpuMesh::base_vertex, first_index).
    const gl::VertexArray& vertexArray() const { return vertex_array_; }
    GLuint texture(int index) const { return textures_.at(index).id(); }
    // Counts the uploads and rebuilds: what was drawn from the meshes and textures of one
    // generation (a cached shadow map) is stale in the next.
    std::uint64_t generation() const { return generation_; }

private:
    void uploadMeshes(const Scene& scene);

    std::vector<GpuMesh> meshes_;
    gl::VertexArray vertex_array_;
    gl::Buffer vertices_;
    gl::Buffer indices_;
    float reflection_lod_ = 1.0f;  // the meshes' LOD share
    std::vector<gl::Texture> textures_;
    std::uint64_t generation_ = 0;
};

}  // namespace speculum
