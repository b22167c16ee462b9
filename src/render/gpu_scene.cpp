// Uploads meshes (interleaved vertices, 32-bit indices) and textures (sRGB base colour, with
// their samplers' wrap and filter modes, mipmapped where minification reads mipmaps).
#include "render/gpu_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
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

GpuMesh uploadMesh(const Mesh& scene_mesh, std::size_t index, float reflection_lod) {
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
    gpu.vertex_array = gl::VertexArray::create();
    gpu.vertices = gl::Buffer::create();
    gpu.indices = gl::Buffer::create();
    gpu.vertices.storage(mesh.vertices.size() * sizeof(Vertex), mesh.vertices.data());
    gpu.indices.storage(mesh.indices.size() * sizeof(std::uint32_t), mesh.indices.data());
    gl::checkAllocation("meshes[" + std::to_string(index) + "] (" + std::to_string(mesh.vertices.size()) +
                        " vertices, " + std::to_string(mesh.indices.size() / 3) + " triangles)");
    gpu.vertex_array.vertexBuffer(gpu.vertices, sizeof(Vertex));
    gpu.vertex_array.elementBuffer(gpu.indices);
    gpu.vertex_array.floatAttribute(0, 3, offsetof(Vertex, position));
    gpu.vertex_array.floatAttribute(1, 3, offsetof(Vertex, normal));
    gpu.vertex_array.floatAttribute(2, 2, offsetof(Vertex, uv));
    gpu.vertex_array.floatAttribute(3, 4, offsetof(Vertex, tangent));
    gpu.vertex_array.floatAttribute(4, 2, offsetof(Vertex, uv1));
    gpu.vertex_array.normalizedByteAttribute(5, 4, offsetof(Vertex, color));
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

void GpuScene::upload(const Scene& scene) {
    meshes_.clear();
    textures_.clear();
    reflection_lod_ = lodShare(scene.render.reflection_lod);
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        meshes_.push_back(uploadMesh(scene.meshes[i], i, reflection_lod_));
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
    for (std::size_t i = 0; i < meshes_.size() && i < scene.meshes.size(); ++i)
        meshes_[i] = uploadMesh(scene.meshes[i], i, reflection_lod_);
    return true;
}

}  // namespace speculum
