// Uploads meshes (interleaved vertices, 32-bit indices) and textures (sRGB base colour, mipmapped).
#include "render/gpu_scene.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include "gl/debug.hpp"
#include "speculum/error.hpp"

namespace speculum {

namespace {

GpuMesh uploadMesh(const Mesh& mesh, std::size_t index) {
    GpuMesh gpu;
    gpu.vertex_array = gl::VertexArray::create();
    gpu.vertices = gl::Buffer::create();
    gpu.indices = gl::Buffer::create();
    glNamedBufferStorage(gpu.vertices.id(), static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                         mesh.vertices.data(), 0);
    glNamedBufferStorage(gpu.indices.id(), static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                         mesh.indices.data(), 0);
    gl::checkAllocation("meshes[" + std::to_string(index) + "] (" + std::to_string(mesh.vertices.size()) +
                        " vertices, " + std::to_string(mesh.indices.size() / 3) + " triangles)");
    const GLuint vao = gpu.vertex_array.id();
    glVertexArrayVertexBuffer(vao, 0, gpu.vertices.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, gpu.indices.id());
    const struct {
        GLuint location;
        GLint size;
        std::size_t offset;
    } attributes[] = {{0, 3, offsetof(Vertex, position)}, {1, 3, offsetof(Vertex, normal)}, {2, 2, offsetof(Vertex, uv)}};
    for (const auto& a : attributes) {
        glEnableVertexArrayAttrib(vao, a.location);
        glVertexArrayAttribFormat(vao, a.location, a.size, GL_FLOAT, GL_FALSE, static_cast<GLuint>(a.offset));
        glVertexArrayAttribBinding(vao, a.location, 0);
    }
    gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
    return gpu;
}

gl::Texture uploadTexture(const ImageData& image, bool srgb, std::size_t index) {
    const std::string what = "textures[" + std::to_string(index) + "] (" + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + ")";
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (image.width > max_size || image.height > max_size)
        throw Error("", what, "exceeds this GL driver's limit of " + std::to_string(max_size) + " pixels a side");
    gl::Texture tex(GL_TEXTURE_2D);
    const int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(image.width, image.height))));
    glTextureStorage2D(tex.id(), levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, image.width, image.height);
    gl::checkAllocation(what);
    // Image rows run top to bottom and glTF's v runs down the image: upload as is, v = 0 is row 0.
    glTextureSubImage2D(tex.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glGenerateTextureMipmap(tex.id());
    glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return tex;
}

}  // namespace

void GpuScene::upload(const Scene& scene) {
    meshes_.clear();
    textures_.clear();
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) meshes_.push_back(uploadMesh(scene.meshes[i], i));
    // A texture used as base colour is sRGB-encoded, every other one linear (glTF 2.0, 3.9.2).
    std::vector<bool> srgb(scene.textures.size(), false);
    for (const Object& o : scene.objects)
        for (const MeshPart& p : o.parts)
            if (p.material.base_color_texture >= 0) srgb.at(p.material.base_color_texture) = true;
    for (std::size_t i = 0; i < scene.textures.size(); ++i)
        textures_.push_back(uploadTexture(scene.textures[i], srgb[i], i));
}

}  // namespace speculum
