// The scene's meshes and textures on the GPU.
#pragma once

#include <vector>

#include "gl/objects.hpp"
#include "speculum/scene.hpp"

namespace speculum {

struct GpuMesh {
    gl::VertexArray vertex_array;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei index_count = 0;
};

// The mipmap levels a texture of width × height is stored with: the full chain where its
// sampler's minification reads mipmaps, else level 0 alone (none are generated).
int textureLevels(const TextureSampler& sampler, int width, int height);

class GpuScene {
public:
    void upload(const Scene& scene);
    const GpuMesh& mesh(int index) const { return meshes_.at(index); }
    GLuint texture(int index) const { return textures_.at(index).id(); }

private:
    std::vector<GpuMesh> meshes_;
    std::vector<gl::Texture> textures_;
};

}  // namespace speculum
