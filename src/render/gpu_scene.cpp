// Uploads meshes (interleaved vertices, 32-bit indices) and textures (sRGB base colour, with
// their samplers' wrap and filter modes, mipmapped where minification reads mipmaps).
#include "render/gpu_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "gl/debug.hpp"
#include "render/mesh_order.hpp"
#include "speculum/error.hpp"

namespace speculum {

namespace {

// The vertex layout below, and the memory figure in docs/scene-format.md (limits).
static_assert(sizeof(Vertex) == 60, "Vertex: position, normal, uv, tangent, uv1, 8-bit colour");

// RenderOptions::reflection_lod as used: a share in (0, 1), else 1 (the scene loader refuses
// others; the C++ API does not).
float lodShare(float share) { return share > 0.0f && share < 1.0f ? share : 1.0f; }

// A mesh in vertex-cache order with its clusters, and its reflection LOD's indices after its
// own; its vertices and indices appended to `vertices` and `indices`.
GpuMesh orderMesh(const Mesh& scene_mesh, float reflection_lod, std::vector<Vertex>& vertices,
                  std::vector<std::uint32_t>& indices) {
    OrderedMesh mesh = orderForVertexCache(scene_mesh);
    GpuMesh gpu;
    gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
    gpu.clusters = std::move(mesh.clusters);  // the LOD below needs the vertices and indices only
    gpu.vertex_colors = std::any_of(mesh.vertices.begin(), mesh.vertices.end(),
                                    [](const Vertex& v) { return v.color != glm::u8vec4(255); });
    if (reflection_lod < 1.0f) {
        std::vector<std::uint32_t> lod = simplifyForReflections(mesh, reflection_lod);
        if (lod.size() < mesh.indices.size()) {  // else the full mesh serves (too coarse to simplify)
            gpu.lod_index_count = static_cast<GLsizei>(lod.size());
            gpu.lod_clusters = groupIntoClusters(lod, mesh.vertices);
            for (MeshCluster& c : gpu.lod_clusters) c.first_index += static_cast<std::uint32_t>(gpu.index_count);
            mesh.indices.insert(mesh.indices.end(), lod.begin(), lod.end());
        }
    }
    gpu.base_vertex = static_cast<GLint>(vertices.size());
    gpu.first_index = static_cast<GLsizei>(indices.size());
    vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    return gpu;
}

GLenum wrapMode(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
        case TextureWrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
        case TextureWrap::Repeat: break;
    }
    return GL_REPEAT;
}

// glTF's minFilter codes are GL's (glTF 2.0 §5.26): the filter within a level, then between levels.
GLenum minFilterMode(const TextureSampler& s) {
    const bool nearest = s.min_filter == TextureFilter::Nearest;
    if (!s.mipmaps) return nearest ? GL_NEAREST : GL_LINEAR;
    if (s.mipmap_filter == TextureFilter::Nearest) return nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_NEAREST;
    return nearest ? GL_NEAREST_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_LINEAR;
}

gl::Texture uploadTexture(const Image& image, const TextureSampler& sampler, bool srgb, std::size_t index) {
    const std::string what = "textures[" + std::to_string(index) + "] (" + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + ")";
    const GLint max_size = gl::getInteger(GL_MAX_TEXTURE_SIZE);
    if (image.width > max_size || image.height > max_size)
        throw Error("", what, "exceeds this GL driver's limit of " + std::to_string(max_size) + " pixels a side");
    gl::Texture tex(GL_TEXTURE_2D);
    const int levels = textureLevels(sampler, image.width, image.height);
    tex.storage(levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, image.width, image.height);
    gl::checkAllocation(what);
    // Image rows run top to bottom and glTF's v runs down the image: upload as is, v = 0 is row 0.
    tex.upload(-1, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    if (levels > 1) tex.generateMipmaps();
    tex.setFilter(minFilterMode(sampler), sampler.mag_filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR);
    tex.setWrap(wrapMode(sampler.wrap_s), wrapMode(sampler.wrap_t));
    return tex;
}

}  // namespace

int textureLevels(const TextureSampler& sampler, int width, int height) {
    if (!sampler.mipmaps) return 1;
    return 1 + static_cast<int>(std::floor(std::log2(std::max({width, height, 1}))));
}

void GpuScene::uploadMeshes(const Scene& scene) {
    ++generation_;
    meshes_.clear();
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    for (const Mesh& mesh : scene.meshes) meshes_.push_back(orderMesh(mesh, reflection_lod_, vertices, indices));
    // GL sizes and offsets are signed 32-bit: the scene loader's limits keep far below them.
    if (vertices.size() > std::size_t(std::numeric_limits<GLint>::max()) ||
        indices.size() > std::size_t(std::numeric_limits<GLint>::max() / 4))
        throw Error("", "meshes", "hold more vertices or indices than one GL buffer can address");
    vertex_array_ = gl::VertexArray::create();
    vertices_ = gl::Buffer::create();
    indices_ = gl::Buffer::create();
    // glNamedBufferStorage refuses a zero size: a scene without meshes stores nothing.
    if (!vertices.empty()) vertices_.storage(vertices.size() * sizeof(Vertex), vertices.data());
    if (!indices.empty()) indices_.storage(indices.size() * sizeof(std::uint32_t), indices.data());
    gl::checkAllocation("meshes (" + std::to_string(vertices.size()) + " vertices, " +
                        std::to_string(indices.size() / 3) + " triangles in " + std::to_string(scene.meshes.size()) +
                        " meshes)");
    vertex_array_.vertexBuffer(vertices_, sizeof(Vertex));
    vertex_array_.elementBuffer(indices_);
    vertex_array_.floatAttribute(0, 3, offsetof(Vertex, position));
    vertex_array_.floatAttribute(1, 3, offsetof(Vertex, normal));
    vertex_array_.floatAttribute(2, 2, offsetof(Vertex, uv));
    vertex_array_.floatAttribute(3, 4, offsetof(Vertex, tangent));
    vertex_array_.floatAttribute(4, 2, offsetof(Vertex, uv1));
    vertex_array_.normalizedByteAttribute(5, 4, offsetof(Vertex, color));
}

void GpuScene::upload(const Scene& scene) {
    textures_.clear();
    reflection_lod_ = lodShare(scene.render.reflection_lod);
    uploadMeshes(scene);
    // A texture used as base colour or emission is sRGB-encoded, every other one
    // (metallic-roughness, normal and occlusion maps) linear (glTF 2.0, 3.9.2).
    std::vector<bool> srgb(scene.textures.size(), false);
    for (const Object& o : scene.objects)
        for (const MeshPart& p : o.parts)
            for (int t : {p.material.base_color_texture, p.material.emissive_texture, p.material.specular_color_texture})
                if (t >= 0) srgb.at(std::size_t(t)) = true;
    for (std::size_t i = 0; i < scene.textures.size(); ++i)
        textures_.push_back(uploadTexture(scene.textures[i], scene.sampler(int(i)), srgb[i], i));
}

bool GpuScene::ensureReflectionLod(const Scene& scene, float reflection_lod) {
    reflection_lod = lodShare(reflection_lod);
    if (reflection_lod == reflection_lod_) return false;
    reflection_lod_ = reflection_lod;
    uploadMeshes(scene);
    return true;
}

}  // namespace speculum
