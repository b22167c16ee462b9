// Model import: glTF 2.0 through tinygltf, Wavefront OBJ through tinyobjloader, textures through
// stb_image. Every file access goes through scene/files.hpp so that embedded models load too.
#include "scene/model_import.hpp"

#include <algorithm>
#include <cstring>
#include <map>

#include <stb_image.h>
#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/files.hpp"
#include "speculum/error.hpp"

namespace speculum {

namespace {

std::string lowerExtension(const std::string& path) {
    auto dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

void computeBounds(Mesh& mesh) {
    mesh.bounds = {};
    for (const Vertex& v : mesh.vertices) mesh.bounds.extend(v.position);
}

// Smooth normals where a model has none: area-weighted face normals summed per vertex.
void computeNormals(Mesh& mesh) {
    for (Vertex& v : mesh.vertices) v.normal = glm::vec3(0.0f);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        Vertex& a = mesh.vertices[mesh.indices[i]];
        Vertex& b = mesh.vertices[mesh.indices[i + 1]];
        Vertex& c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        a.normal += n;
        b.normal += n;
        c.normal += n;
    }
    for (Vertex& v : mesh.vertices)
        v.normal = glm::length(v.normal) > 0.0f ? glm::normalize(v.normal) : glm::vec3(0, 1, 0);
}

ImageData decodeImage(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h,
                                            &channels, 4);
    if (!pixels) throw Error(name, "", std::string("cannot decode image: ") + stbi_failure_reason());
    ImageData image{w, h, std::vector<std::uint8_t>(pixels, pixels + std::size_t(w) * h * 4)};
    stbi_image_free(pixels);
    return image;
}

// ---- glTF ---------------------------------------------------------------------------------

class GltfImporter {
public:
    GltfImporter(const std::string& path, Scene& scene) : path_(path), scene_(scene) {}

    std::vector<MeshPart> run() {
        tinygltf::TinyGLTF loader;
        tinygltf::FsCallbacks fs{};
        fs.FileExists = [](const std::string& p, void*) { return fileExists(p); };
        fs.ExpandFilePath = [](const std::string& p, void*) { return p; };
        fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& p,
                              void*) {
            try {
                *out = readFileBytes(p);
                return true;
            } catch (const Error& e) {
                *err += e.what();
                return false;
            }
        };
        fs.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&,
                               void*) {
            *err = "writing is not supported";
            return false;
        };
        loader.SetFsCallbacks(fs);

        const std::vector<std::uint8_t> bytes = readFileBytes(path_);
        const std::string base = parentDirectory(path_);
        std::string err, warn;
        bool ok = false;
        if (lowerExtension(path_) == ".glb")
            ok = loader.LoadBinaryFromMemory(&model_, &err, &warn, bytes.data(),
                                             static_cast<unsigned>(bytes.size()), base);
        else
            ok = loader.LoadASCIIFromString(&model_, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                            static_cast<unsigned>(bytes.size()), base);
        if (!ok) throw Error(path_, "", "cannot load glTF: " + (err.empty() ? warn : err));

        const int scene_index = model_.defaultScene >= 0 ? model_.defaultScene : 0;
        if (model_.scenes.empty()) {
            // No scene: every node that is nobody's child is a root.
            std::vector<bool> is_child(model_.nodes.size(), false);
            for (const tinygltf::Node& node : model_.nodes)
                for (int child : node.children)
                    if (child >= 0 && std::size_t(child) < is_child.size()) is_child[std::size_t(child)] = true;
            for (std::size_t n = 0; n < model_.nodes.size(); ++n)
                if (!is_child[n]) visit(static_cast<int>(n), glm::mat4(1.0f));
        } else {
            for (int root : model_.scenes.at(scene_index).nodes) visit(root, glm::mat4(1.0f));
        }
        if (parts_.empty()) throw Error(path_, "", "the model holds no triangles");
        return parts_;
    }

private:
    static glm::mat4 nodeMatrix(const tinygltf::Node& node) {
        if (node.matrix.size() == 16) {
            glm::dmat4 m = glm::make_mat4(node.matrix.data());
            return glm::mat4(m);
        }
        glm::mat4 m(1.0f);
        if (node.translation.size() == 3)
            m = glm::translate(m, glm::vec3(glm::make_vec3(node.translation.data())));
        if (node.rotation.size() == 4) {
            // glTF stores quaternions as (x, y, z, w); glm's constructor takes w first.
            glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                        static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
            m *= glm::mat4_cast(q);
        }
        if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(glm::make_vec3(node.scale.data())));
        return m;
    }

    void visit(int node_index, const glm::mat4& parent) {
        if (node_index < 0 || std::size_t(node_index) >= model_.nodes.size())
            throw Error(path_, "nodes", "a node refers to node " + std::to_string(node_index) + ", which does not exist");
        // A node already on the path from the root would make the hierarchy a cycle.
        if (std::find(path_nodes_.begin(), path_nodes_.end(), node_index) != path_nodes_.end())
            throw Error(path_, "nodes[" + std::to_string(node_index) + "]", "the node hierarchy has a cycle");
        path_nodes_.push_back(node_index);
        visitNode(node_index, parent);
        path_nodes_.pop_back();
    }

    void visitNode(int node_index, const glm::mat4& parent) {
        const tinygltf::Node& node = model_.nodes.at(node_index);
        const glm::mat4 world = parent * nodeMatrix(node);
        if (node.mesh >= 0) {
            const auto& primitives = model_.meshes.at(node.mesh).primitives;
            for (std::size_t p = 0; p < primitives.size(); ++p) {
                const int mesh = meshFor(node.mesh, static_cast<int>(p));
                if (mesh < 0) continue;
                parts_.push_back({mesh, world, materialFor(primitives[p].material)});
            }
        }
        for (int child : node.children) visit(child, world);
    }

    // Reads accessor element i as floats (normalised integers scaled to [0, 1]).
    template <int N>
    std::vector<glm::vec<N, float>> readFloats(int accessor_index) {
        const tinygltf::Accessor& acc = model_.accessors.at(accessor_index);
        const tinygltf::BufferView& view = model_.bufferViews.at(acc.bufferView);
        const tinygltf::Buffer& buffer = model_.buffers.at(view.buffer);
        if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            throw Error(path_, "accessors[" + std::to_string(accessor_index) + "]",
                        "only float vertex attributes are supported");
        const int stride = acc.ByteStride(view);
        const std::size_t offset = view.byteOffset + acc.byteOffset;
        if (stride <= 0 || offset + (acc.count ? (acc.count - 1) * stride + N * 4 : 0) > buffer.data.size())
            throw Error(path_, "accessors[" + std::to_string(accessor_index) + "]", "out of buffer bounds");
        std::vector<glm::vec<N, float>> out(acc.count);
        for (std::size_t i = 0; i < acc.count; ++i)
            std::memcpy(&out[i], buffer.data.data() + offset + i * stride, sizeof(float) * N);
        return out;
    }

    std::vector<std::uint32_t> readIndices(int accessor_index, std::size_t vertex_count) {
        const tinygltf::Accessor& acc = model_.accessors.at(accessor_index);
        const tinygltf::BufferView& view = model_.bufferViews.at(acc.bufferView);
        const tinygltf::Buffer& buffer = model_.buffers.at(view.buffer);
        const int size = tinygltf::GetComponentSizeInBytes(acc.componentType);
        const int stride = acc.ByteStride(view);
        const std::size_t offset = view.byteOffset + acc.byteOffset;
        if (size <= 0 || stride <= 0 || offset + (acc.count ? (acc.count - 1) * stride + size : 0) > buffer.data.size())
            throw Error(path_, "accessors[" + std::to_string(accessor_index) + "]", "bad index accessor");
        std::vector<std::uint32_t> out(acc.count);
        for (std::size_t i = 0; i < acc.count; ++i) {
            const unsigned char* p = buffer.data.data() + offset + i * stride;
            std::uint32_t v = 0;
            if (size == 1) v = *p;
            else if (size == 2) { std::uint16_t s; std::memcpy(&s, p, 2); v = s; }
            else std::memcpy(&v, p, 4);
            if (v >= vertex_count)
                throw Error(path_, "accessors[" + std::to_string(accessor_index) + "]", "index out of range");
            out[i] = v;
        }
        return out;
    }

    int meshFor(int mesh_index, int primitive_index) {
        const auto key = std::make_pair(mesh_index, primitive_index);
        if (auto it = meshes_.find(key); it != meshes_.end()) return it->second;
        const tinygltf::Primitive& prim = model_.meshes[mesh_index].primitives[primitive_index];
        int result = -1;
        if (prim.mode == TINYGLTF_MODE_TRIANGLES || prim.mode == -1) {
            auto pos = prim.attributes.find("POSITION");
            if (pos == prim.attributes.end())
                throw Error(path_, "meshes[" + std::to_string(mesh_index) + "]", "primitive without POSITION");
            Mesh mesh;
            const auto positions = readFloats<3>(pos->second);
            mesh.vertices.resize(positions.size());
            for (std::size_t i = 0; i < positions.size(); ++i) mesh.vertices[i] = {positions[i], {0, 1, 0}, {0, 0}};
            if (auto uv = prim.attributes.find("TEXCOORD_0"); uv != prim.attributes.end()) {
                const auto uvs = readFloats<2>(uv->second);
                for (std::size_t i = 0; i < std::min(uvs.size(), mesh.vertices.size()); ++i) mesh.vertices[i].uv = uvs[i];
            }
            if (prim.indices >= 0) {
                mesh.indices = readIndices(prim.indices, mesh.vertices.size());
            } else {
                mesh.indices.resize(mesh.vertices.size());
                for (std::size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = static_cast<std::uint32_t>(i);
            }
            mesh.indices.resize(mesh.indices.size() / 3 * 3);
            if (auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end()) {
                const auto normals = readFloats<3>(nrm->second);
                for (std::size_t i = 0; i < std::min(normals.size(), mesh.vertices.size()); ++i)
                    mesh.vertices[i].normal = normals[i];
            } else {
                computeNormals(mesh);
            }
            computeBounds(mesh);
            if (!mesh.indices.empty()) {
                scene_.meshes.push_back(std::move(mesh));
                result = static_cast<int>(scene_.meshes.size()) - 1;
            }
        }
        meshes_[key] = result;
        return result;
    }

    int textureFor(int texture_index) {
        if (texture_index < 0) return -1;
        const int source = model_.textures.at(texture_index).source;
        if (source < 0) return -1;
        if (auto it = images_.find(source); it != images_.end()) return it->second;
        const tinygltf::Image& img = model_.images.at(source);
        if (img.image.empty() || img.width <= 0 || img.height <= 0 || img.component < 1)
            throw Error(path_, "images[" + std::to_string(source) + "]", "image could not be decoded");
        if (img.bits != 8)
            throw Error(path_, "images[" + std::to_string(source) + "]", "only 8-bit images are supported");
        ImageData data{img.width, img.height, std::vector<std::uint8_t>(std::size_t(img.width) * img.height * 4)};
        for (std::size_t p = 0; p < std::size_t(img.width) * img.height; ++p)
            for (int c = 0; c < 4; ++c)
                data.rgba[p * 4 + c] = c < img.component ? img.image[p * img.component + c]
                                                         : (c == 3 ? 255 : img.image[p * img.component]);
        scene_.textures.push_back(std::move(data));
        const int index = static_cast<int>(scene_.textures.size()) - 1;
        images_[source] = index;
        return index;
    }

    Material materialFor(int material_index) {
        Material m;  // glTF's default material: white, fully metallic, fully rough
        m.color = glm::vec3(1.0f);
        m.metallic = 1.0f;
        m.roughness = 1.0f;
        if (material_index < 0) return m;
        const tinygltf::Material& src = model_.materials.at(material_index);
        const auto& pbr = src.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() >= 3)
            m.color = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
        m.metallic = static_cast<float>(pbr.metallicFactor);
        m.roughness = static_cast<float>(pbr.roughnessFactor);
        if (src.emissiveFactor.size() == 3)
            m.emissive = {src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]};
        m.double_sided = src.doubleSided;
        m.unlit = src.extensions.count("KHR_materials_unlit") > 0;
        m.base_color_texture = textureFor(pbr.baseColorTexture.index);
        m.metallic_roughness_texture = textureFor(pbr.metallicRoughnessTexture.index);
        return m;
    }

    std::string path_;
    Scene& scene_;
    tinygltf::Model model_;
    std::vector<MeshPart> parts_;
    std::map<std::pair<int, int>, int> meshes_;
    std::map<int, int> images_;
    std::vector<int> path_nodes_;  // the nodes from the root to the one being visited
};

// ---- OBJ ----------------------------------------------------------------------------------

std::vector<MeshPart> importObj(const std::string& path, Scene& scene) {
    const std::string obj_text = readFileText(path);
    const std::string base = parentDirectory(path);
    // tinyobjloader reads material libraries from disk by itself; read ours through files.hpp so
    // that embedded models work, then hand over the text.
    std::string mtl_text;
    for (std::size_t pos = obj_text.find("mtllib"); pos != std::string::npos;
         pos = obj_text.find("mtllib", pos + 6)) {
        if (pos != 0 && obj_text[pos - 1] != '\n') continue;
        std::size_t end = obj_text.find_first_of("\r\n", pos);
        std::string name = obj_text.substr(pos + 6, end == std::string::npos ? std::string::npos : end - pos - 6);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        const std::string mtl_path = resolvePath(base, name);
        if (!fileExists(mtl_path)) throw Error(path, "mtllib", "material library not found: " + mtl_path);
        mtl_text += readFileText(mtl_path) + "\n";
    }
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(obj_text, mtl_text, config))
        throw Error(path, "", "cannot parse OBJ: " + reader.Error());
    const auto& attrib = reader.GetAttrib();
    const auto& materials = reader.GetMaterials();

    std::map<std::string, int> textures;
    auto texture = [&](const std::string& name) -> int {
        if (name.empty()) return -1;
        if (auto it = textures.find(name); it != textures.end()) return it->second;
        const std::string tex_path = resolvePath(base, name);
        scene.textures.push_back(decodeImage(readFileBytes(tex_path), tex_path));
        return textures[name] = static_cast<int>(scene.textures.size()) - 1;
    };

    // One mesh per material, all shapes merged.
    std::map<int, Mesh> by_material;
    bool has_normals = !attrib.normals.empty();
    for (const auto& shape : reader.GetShapes()) {
        const auto& idx = shape.mesh.indices;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            const int material = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
            Mesh& mesh = by_material[material];
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& i = idx[f * 3 + k];
                if (i.vertex_index < 0 || std::size_t(3 * i.vertex_index + 2) >= attrib.vertices.size())
                    throw Error(path, "f", "face refers to a missing vertex");
                Vertex v{};
                v.position = {attrib.vertices[3 * i.vertex_index], attrib.vertices[3 * i.vertex_index + 1],
                              attrib.vertices[3 * i.vertex_index + 2]};
                if (i.normal_index >= 0 && std::size_t(3 * i.normal_index + 2) < attrib.normals.size())
                    v.normal = {attrib.normals[3 * i.normal_index], attrib.normals[3 * i.normal_index + 1],
                                attrib.normals[3 * i.normal_index + 2]};
                else
                    has_normals = false;
                if (i.texcoord_index >= 0 && std::size_t(2 * i.texcoord_index + 1) < attrib.texcoords.size())
                    v.uv = {attrib.texcoords[2 * i.texcoord_index], attrib.texcoords[2 * i.texcoord_index + 1]};
                mesh.indices.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
                mesh.vertices.push_back(v);
            }
        }
    }
    std::vector<MeshPart> parts;
    for (auto& [material_id, mesh] : by_material) {
        if (mesh.indices.empty()) continue;
        if (!has_normals) {
            // Weld by position so the smooth normals are shared across faces.
            std::map<std::tuple<float, float, float>, std::uint32_t> welded;
            Mesh w;
            for (std::uint32_t i : mesh.indices) {
                const Vertex& v = mesh.vertices[i];
                auto key = std::make_tuple(v.position.x, v.position.y, v.position.z);
                auto [it, inserted] = welded.emplace(key, static_cast<std::uint32_t>(w.vertices.size()));
                if (inserted) w.vertices.push_back(v);
                w.indices.push_back(it->second);
            }
            mesh = std::move(w);
            computeNormals(mesh);
        }
        computeBounds(mesh);
        Material m;
        if (material_id >= 0 && std::size_t(material_id) < materials.size()) {
            const auto& src = materials[material_id];
            m.color = {src.diffuse[0], src.diffuse[1], src.diffuse[2]};
            m.emissive = {src.emission[0], src.emission[1], src.emission[2]};
            m.roughness = src.roughness > 0 ? src.roughness : 0.6f;
            m.metallic = src.metallic;
            m.base_color_texture = texture(src.diffuse_texname);
        }
        scene.meshes.push_back(std::move(mesh));
        parts.push_back({static_cast<int>(scene.meshes.size()) - 1, glm::mat4(1.0f), m});
    }
    if (parts.empty()) throw Error(path, "", "the model holds no triangles");
    return parts;
}

}  // namespace

std::vector<MeshPart> importModel(const std::string& path, Scene& scene) {
    const std::string ext = lowerExtension(path);
    if (ext != ".gltf" && ext != ".glb" && ext != ".obj")
        throw Error(path, "", "unsupported model format '" + ext + "' (use .gltf, .glb or .obj)");
    if (!fileExists(path)) throw Error(path, "", "model file not found");
    return ext == ".obj" ? importObj(path, scene) : GltfImporter(path, scene).run();
}

}  // namespace speculum
