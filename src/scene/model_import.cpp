// Model import: glTF 2.0 through tinygltf, Wavefront OBJ through tinyobjloader, textures as every
// 8-bit image is decoded (image/image_decode.hpp). Every file access goes through
// scene/files.hpp so that embedded models load too.
#include "scene/model_import.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <regex>
#include <string_view>

#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "image/image_decode.hpp"
#include "math/srgb.hpp"
#include "scene/files.hpp"
#include "scene/gltf_checks.hpp"
#include "scene/gltf_nodes.hpp"
#include "scene/shapes.hpp"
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

// ---- images -----------------------------------------------------------------------------

// Why a texture past the model's budget (gltf::kMaxTextureBytes, decoded RGBA) is not loaded.
std::string overTextureBudget() {
    return "the model's textures need more than " + gltf::withThousands(gltf::kMaxTextureBytes) +
           " bytes decoded, the most Speculum loads";
}

// What a glTF warning of a texture not loaded ends with.
constexpr const char* kGltfTextureDropped = " (texture dropped, the material's factors are used)";

// A model's texture, decoded with the checks every 8-bit image has (image/image_decode.hpp).
// `png_or_jpeg_only`: glTF allows no other format (glTF 2.0 §3.8.1); an OBJ's textures may also
// be BMP or TGA. `budget` is what the model may still decode, in bytes: a model's textures are
// bounded together, each only by the bound on a side.
Image decodeImage(const std::vector<std::uint8_t>& bytes, const std::string& file, const std::string& key,
                  bool png_or_jpeg_only, std::size_t& budget) {
    LdrImageRules rules;
    rules.png_or_jpeg_only = png_or_jpeg_only;
    rules.what = png_or_jpeg_only ? "glTF images" : "OBJ textures";
    rules.max_pixels = std::size_t(kMaxImageSide) * kMaxImageSide;
    rules.admit = [&](int width, int height) {
        if (std::size_t(width) * std::size_t(height) * 4 > budget) throw Error(file, key, overTextureBudget());
    };
    Image image = decodeLdrImage(bytes, file, rules);
    budget -= image.rgba.size();
    return image;
}

// tinygltf's image callback: keep the encoded bytes; they are decoded, with the checks above,
// only when a material uses them.
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// tinygltf's own messages, for what gltf_checks cannot see: cryptic ones made clear, the
// newlines it ends them with stripped.
std::string tinygltfMessage(std::string message) {
    static const std::regex size_mismatch("File size mismatch : (.*), requestedBytes ([0-9]+), but got ([0-9]+)");
    std::smatch m;
    if (std::regex_search(message, m, size_mismatch))
        return "buffer file '" + m[1].str() + "' holds " + gltf::withThousands(std::stoull(m[3].str())) +
               " bytes, but its byteLength says " + gltf::withThousands(std::stoull(m[2].str()));
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    for (char& c : message)
        if (c == '\n') c = ';';
    return message.empty() ? "unknown error" : message;
}

// ---- glTF ---------------------------------------------------------------------------------

std::string item(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

const char* modeName(int mode) {
    static const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP",
                                  "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    return mode >= 0 && mode <= 6 ? names[mode] : "unknown";
}

// Triangle lists from strips and fans, in the order glTF 2.0 §3.7.2.1 gives: strip triangle i
// is (i, i+1, i+2), or (i+1, i, i+2) for odd i so that every triangle keeps the winding; fan
// triangle i is (0, i+1, i+2). Triangles with a repeated vertex (strip restarts) are dropped:
// they draw nothing. The hardening checks bounded the count at n − 2 triangles.
std::vector<std::uint32_t> toTriangleList(const std::vector<std::uint32_t>& v, int mode) {
    if (mode == TINYGLTF_MODE_TRIANGLES) return v;
    std::vector<std::uint32_t> out;
    if (v.size() < 3) return out;
    out.reserve((v.size() - 2) * 3);
    for (std::size_t i = 0; i + 2 < v.size(); ++i) {
        std::uint32_t a = v[i], b = v[i + 1];
        const std::uint32_t c = v[i + 2];
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            a = v[0];
            b = v[i + 1];
        } else if (i % 2 == 1) {
            std::swap(a, b);
        }
        if (a == b || b == c || a == c) continue;
        out.insert(out.end(), {a, b, c});
    }
    return out;
}

class GltfImporter {
public:
    GltfImporter(const std::string& path, Scene& scene, const ImportWarning& warn, ModelNodes* nodes, int scene_index)
        : path_(path), scene_(scene), warn_(warn), nodes_(nodes), scene_index_(scene_index) {}

    std::vector<MeshPart> run() {
        load();
        visit(rootNodes());
        if (nodes_) *nodes_ = readGltfNodes(model_, rootNodes(), path_);  // cameras and lights (gltf_nodes)
        if (parts_.empty()) {
            if (!skipped_.empty())
                throw Error(path_, skipped_[0].key, "mode " + std::to_string(skipped_[0].mode) + " (" +
                                                        modeName(skipped_[0].mode) + ") draws no triangles");
            throw Error(path_, "", "the model holds no triangles");
        }
        // Points and lines beside triangles: what three.js would draw as such, skipped here.
        for (const Skipped& s : skipped_)
            warn_(Error(path_, s.key, "mode " + std::to_string(s.mode) + " (" + modeName(s.mode) + ") draws no triangles; " +
                                          s.mesh + " primitive " + std::to_string(s.primitive) + " is not drawn")
                      .what());
        return parts_;
    }

private:
    // Checks the file (gltf_checks), then has tinygltf read it, through files.hpp, keeping
    // images encoded until a material uses them.
    void load() {
        tinygltf::TinyGLTF loader;
        tinygltf::FsCallbacks fs{};
        fs.FileExists = [](const std::string& p, void*) { return fileExists(p); };
        fs.ExpandFilePath = [](const std::string& p, void*) { return p; };
        // External files (buffers, images) are read once each, and what is handed over in all,
        // a file named by several buffers counted each time, is bounded.
        fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& p,
                              void* user) {
            ExternalFiles& files = *static_cast<ExternalFiles*>(user);
            try {
                auto found = files.read.find(p);
                if (found == files.read.end()) {
                    const std::uint64_t left = gltf::kMaxExternalFileBytes - std::min(gltf::kMaxExternalFileBytes, files.handed_out);
                    found = files.read.emplace(p, readFileBytes(p, std::size_t(std::min<std::uint64_t>(left, kMaxDataFileBytes)))).first;
                }
                if ((files.handed_out += found->second.size()) > gltf::kMaxExternalFileBytes)
                    throw Error(p, "", "the model's external files hold more than " +
                                           gltf::withThousands(gltf::kMaxExternalFileBytes) + " bytes together (each use counted)");
                *out = found->second;
                return true;
            } catch (const Error& e) {
                *err += e.what();
                return false;
            }
        };
        fs.user_data = &external_files_;
        fs.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&,
                               void*) {
            *err = "writing is not supported";
            return false;
        };
        loader.SetFsCallbacks(fs);
        loader.SetImageLoader(keepEncodedImage, nullptr);

        const std::vector<std::uint8_t> bytes = readFileBytes(path_);
        if (bytes.size() > std::numeric_limits<std::uint32_t>::max())
            throw Error(path_, "", "the file is larger than 4 GB, the most glTF allows");
        const std::string base = parentDirectory(path_);
        std::string err, warn;
        bool ok = false;
        if (lowerExtension(path_) == ".glb") {
            const gltf::GlbChunks chunks = gltf::checkGlbLayout(bytes, path_);
            gltf::checkGltfJson(chunks.json, &chunks, path_, base);
            ok = loader.LoadBinaryFromMemory(&model_, &err, &warn, bytes.data(),
                                             static_cast<unsigned>(bytes.size()), base);
        } else {
            gltf::checkGltfJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                                nullptr, path_, base);
            ok = loader.LoadASCIIFromString(&model_, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                            static_cast<unsigned>(bytes.size()), base);
        }
        if (!ok) throw Error(path_, "", "cannot load glTF: " + tinygltfMessage(err.empty() ? warn : err));
        // Extensions the file uses but does not require (the checks refused required ones that
        // Speculum lacks): drawn without them, as the specification allows, with one warning.
        std::string ignored;
        for (const std::string& name : model_.extensionsUsed)
            if (!gltf::implementsExtension(name)) ignored += (ignored.empty() ? "" : ", ") + name;
        if (!ignored.empty())
            warn_(Error(path_, "extensionsUsed", ignored + ": not implemented; the model is drawn without " +
                                                     (ignored.find(',') == std::string::npos ? "it" : "them"))
                      .what());
    }

    std::vector<int> rootNodes() const {
        if (scene_index_ >= 0 && std::size_t(scene_index_) >= model_.scenes.size()) {
            const std::size_t n = model_.scenes.size();
            throw NoSuchGltfScene(path_, "", "there is no scene " + std::to_string(scene_index_) + ": " + path_ + " has " +
                                                 (n == 0 ? std::string("no scenes")
                                                         : std::to_string(n) + (n == 1 ? " scene (0)" : " scenes (0 to " + std::to_string(n - 1) + ")")));
        }
        if (scene_index_ >= 0) return model_.scenes[std::size_t(scene_index_)].nodes;
        if (model_.scenes.empty()) {
            // No scene: every node that is nobody's child is a root.
            std::vector<bool> is_child(model_.nodes.size(), false);
            for (const tinygltf::Node& node : model_.nodes)
                for (int child : node.children)
                    if (child >= 0 && std::size_t(child) < is_child.size()) is_child[std::size_t(child)] = true;
            std::vector<int> roots;
            for (std::size_t n = 0; n < model_.nodes.size(); ++n)
                if (!is_child[n]) roots.push_back(static_cast<int>(n));
            return roots;
        }
        const std::size_t scene = model_.defaultScene >= 0 ? std::size_t(model_.defaultScene) : 0;
        if (scene >= model_.scenes.size()) throw Error(path_, "scene", "scene " + std::to_string(scene) + " does not exist");
        return model_.scenes[scene].nodes;
    }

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

    // Depth-first over the node trees with an explicit stack: a deep hierarchy cannot overflow
    // the call stack. gltf_checks already refused cycles, shared children and deep trees; the
    // checks here keep this function safe on its own.
    void visit(const std::vector<int>& roots) {
        struct Pending {
            int node;
            glm::mat4 parent;
            std::size_t depth;
        };
        std::vector<Pending> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f), 1});
        std::vector<bool> visited(model_.nodes.size(), false);
        while (!stack.empty()) {
            const Pending pending = stack.back();
            stack.pop_back();
            const int n = pending.node;
            if (n < 0 || std::size_t(n) >= model_.nodes.size())
                throw Error(path_, "nodes", "a node refers to node " + std::to_string(n) + ", which does not exist");
            const std::string key = item("nodes", std::size_t(n));
            if (visited[std::size_t(n)]) throw Error(path_, key, "the node hierarchy has a cycle");
            visited[std::size_t(n)] = true;
            if (pending.depth > gltf::kMaxNodeDepth)
                throw Error(path_, key, "the node hierarchy is deeper than " + gltf::withThousands(gltf::kMaxNodeDepth) +
                                            " levels, the most Speculum loads");
            const tinygltf::Node& node = model_.nodes[std::size_t(n)];
            const glm::mat4 world = pending.parent * nodeMatrix(node);
            if (node.mesh >= 0) addMeshParts(node.mesh, world, key);
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
                stack.push_back({*it, world, pending.depth + 1});
        }
    }

    void addMeshParts(int mesh_index, const glm::mat4& world, const std::string& node_key) {
        if (std::size_t(mesh_index) >= model_.meshes.size())
            throw Error(path_, node_key + ".mesh", "mesh " + std::to_string(mesh_index) + " does not exist");
        const auto& primitives = model_.meshes[std::size_t(mesh_index)].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const int mesh = meshFor(mesh_index, static_cast<int>(p));
            if (mesh < 0) continue;
            if (parts_.size() >= gltf::kMaxParts)
                throw Error(path_, node_key, "the model draws more than " + gltf::withThousands(gltf::kMaxParts) +
                                                 " primitives, the most Speculum loads");
            parts_.push_back({mesh, world, materialFor(primitives[p].material)});
        }
    }

    // The accessor's bytes, bounds-checked with overflow-safe arithmetic.
    struct AccessorBytes {
        const unsigned char* data;
        std::size_t stride;
        std::size_t count;
    };
    const tinygltf::Accessor& accessor(int accessor_index, const std::string& key) const {
        if (accessor_index < 0 || std::size_t(accessor_index) >= model_.accessors.size())
            throw Error(path_, key, "accessor " + std::to_string(accessor_index) + " does not exist");
        return model_.accessors[std::size_t(accessor_index)];
    }

    AccessorBytes accessorBytes(int accessor_index, std::size_t element_size, const std::string& key) {
        const std::string name = "accessor " + std::to_string(accessor_index);
        const tinygltf::Accessor& acc = accessor(accessor_index, key);
        if (acc.bufferView < 0 || std::size_t(acc.bufferView) >= model_.bufferViews.size())
            throw Error(path_, key, name + " has no bufferView; zero-filled accessors are not supported");
        const tinygltf::BufferView& view = model_.bufferViews[std::size_t(acc.bufferView)];
        if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
            throw Error(path_, key, name + ": buffer " + std::to_string(view.buffer) + " does not exist");
        const tinygltf::Buffer& buffer = model_.buffers[std::size_t(view.buffer)];
        const int stride = acc.ByteStride(view);
        const std::size_t available = std::min(buffer.data.size(), view.byteOffset + view.byteLength);
        const std::size_t offset = view.byteOffset + acc.byteOffset;
        const std::size_t max = std::numeric_limits<std::size_t>::max();
        const bool fits = stride > 0 && acc.count > 0 && offset <= available &&
                          acc.count - 1 <= (max - element_size) / std::size_t(stride) &&
                          (acc.count - 1) * std::size_t(stride) + element_size <= available - offset;
        if (!fits) throw Error(path_, key, name + " lies outside its buffer");
        return {buffer.data.data() + offset, std::size_t(stride), acc.count};
    }

    // `count` tightly packed elements of `element_size` bytes from byte `offset` of a buffer view,
    // bounds-checked (the sparse parts of an accessor).
    const unsigned char* packedBytes(int view_index, std::size_t offset, std::size_t count, std::size_t element_size,
                                     const std::string& key) const {
        if (view_index < 0 || std::size_t(view_index) >= model_.bufferViews.size())
            throw Error(path_, key, "bufferView " + std::to_string(view_index) + " does not exist");
        const tinygltf::BufferView& view = model_.bufferViews[std::size_t(view_index)];
        if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
            throw Error(path_, key, "buffer " + std::to_string(view.buffer) + " does not exist");
        const tinygltf::Buffer& buffer = model_.buffers[std::size_t(view.buffer)];
        const std::size_t available = std::min(buffer.data.size(), view.byteOffset + view.byteLength);
        const std::size_t start = view.byteOffset + offset;
        const bool fits = start <= available && element_size > 0 &&
                          count <= (available - start) / element_size;
        if (!fits) throw Error(path_, key, "lies outside its bufferView");
        return buffer.data.data() + start;
    }

    // Calls read(bytes, i) for each element i of the accessor, then for each element a sparse
    // accessor replaces (glTF 2.0 §3.6.2.3: the base from its bufferView, or zeros without one,
    // then values[k] at indices[k]). Elements read from neither are left as the caller made them.
    template <typename Read>
    void readElements(int accessor_index, std::size_t element_size, const std::string& key, Read read) {
        const tinygltf::Accessor& acc = accessor(accessor_index, key);
        if (acc.bufferView >= 0 || !acc.sparse.isSparse) {
            const AccessorBytes in = accessorBytes(accessor_index, element_size, key);
            for (std::size_t i = 0; i < in.count; ++i) read(in.data + i * in.stride, i);
        }
        if (!acc.sparse.isSparse) return;
        const auto& sparse = acc.sparse;
        const std::string sparse_key = item("accessors", std::size_t(accessor_index)) + ".sparse";
        if (sparse.count <= 0 || std::size_t(sparse.count) > acc.count)
            throw Error(path_, sparse_key + ".count", std::to_string(sparse.count) + " is out of range (1 to " +
                                                           std::to_string(acc.count) + ")");
        const std::size_t n = std::size_t(sparse.count);
        const int index_size = tinygltf::GetComponentSizeInBytes(std::uint32_t(sparse.indices.componentType));
        if (sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throw Error(path_, sparse_key + ".indices.componentType", "must be an unsigned integer type");
        const unsigned char* indices = packedBytes(sparse.indices.bufferView, std::size_t(std::max(0, sparse.indices.byteOffset)),
                                                   n, std::size_t(index_size), sparse_key + ".indices");
        const unsigned char* values = packedBytes(sparse.values.bufferView, std::size_t(std::max(0, sparse.values.byteOffset)),
                                                  n, element_size, sparse_key + ".values");
        for (std::size_t k = 0; k < n; ++k) {
            const unsigned char* p = indices + k * std::size_t(index_size);
            std::uint32_t index = 0;
            if (index_size == 1) index = *p;
            else if (index_size == 2) { std::uint16_t s; std::memcpy(&s, p, 2); index = s; }
            else std::memcpy(&index, p, 4);
            if (index >= acc.count)
                throw Error(path_, sparse_key + ".indices", "element " + std::to_string(k) + ": index " +
                                                                std::to_string(index) + " is out of range (accessor " +
                                                                std::to_string(accessor_index) + " has " +
                                                                std::to_string(acc.count) + " elements)");
            read(values + k * element_size, index);
        }
    }

    // Reads a float attribute of N components; TEXCOORD also as normalised unsigned bytes or
    // shorts (glTF 2.0 §3.7.2.1). Every value must be finite.
    template <int N>
    std::vector<glm::vec<N, float>> readFloats(int accessor_index, const std::string& key) {
        const tinygltf::Accessor& acc = accessor(accessor_index, key);
        const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
        const bool normalized = acc.normalized && (acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                   acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalized)
            throw Error(path_, key, "accessor " + std::to_string(accessor_index) + ": only float vertex attributes are supported");
        std::vector<glm::vec<N, float>> out(acc.count, glm::vec<N, float>(0.0f));
        readElements(accessor_index, std::size_t(N * size), key, [&](const unsigned char* p, std::size_t i) {
            for (int c = 0; c < N; ++c) {
                float value = 0.0f;
                if (size == 4) {
                    std::memcpy(&value, p + 4 * c, 4);
                } else if (size == 2) {
                    std::uint16_t s;
                    std::memcpy(&s, p + 2 * c, 2);
                    value = float(s) / 65535.0f;
                } else {
                    value = float(p[c]) / 255.0f;
                }
                if (!std::isfinite(value))
                    throw Error(path_, key, "accessor " + std::to_string(accessor_index) + " element " +
                                                std::to_string(i) + " is not finite (" + std::to_string(value) + ")");
                out[i][c] = value;
            }
        });
        return out;
    }

    std::vector<std::uint32_t> readIndices(int accessor_index, std::size_t vertex_count, const std::string& key) {
        const tinygltf::Accessor& acc = accessor(accessor_index, key);
        const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
        if (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throw Error(path_, key, "accessor " + std::to_string(accessor_index) + ": indices must be unsigned integers");
        std::vector<std::uint32_t> out(acc.count, 0);
        readElements(accessor_index, std::size_t(size), key, [&](const unsigned char* p, std::size_t i) {
            std::uint32_t v = 0;
            if (size == 1) v = *p;
            else if (size == 2) { std::uint16_t s; std::memcpy(&s, p, 2); v = s; }
            else std::memcpy(&v, p, 4);
            if (v >= vertex_count)
                throw Error(path_, key, "accessor " + std::to_string(accessor_index) + " element " + std::to_string(i) +
                                            ": vertex " + std::to_string(v) + " does not exist (" +
                                            std::to_string(vertex_count) + " vertices)");
            out[i] = v;
        });
        return out;
    }

    int meshFor(int mesh_index, int primitive_index) {
        const auto key = std::make_pair(mesh_index, primitive_index);
        if (auto it = meshes_.find(key); it != meshes_.end()) return it->second;
        const tinygltf::Primitive& prim = model_.meshes[std::size_t(mesh_index)].primitives[std::size_t(primitive_index)];
        const std::string prim_key = item(item("meshes", std::size_t(mesh_index)) + ".primitives", std::size_t(primitive_index));
        const std::string attr_key = prim_key + ".attributes";
        const int mode = prim.mode == -1 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        int result = -1;
        if (mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            auto pos = prim.attributes.find("POSITION");
            if (pos == prim.attributes.end()) throw Error(path_, attr_key, "has no POSITION");
            Mesh mesh;
            const auto positions = readFloats<3>(pos->second, attr_key + ".POSITION");
            mesh.vertices.resize(positions.size());
            for (std::size_t i = 0; i < positions.size(); ++i) mesh.vertices[i] = {positions[i], {0, 1, 0}, {0, 0}};
            if (auto uv = prim.attributes.find("TEXCOORD_0"); uv != prim.attributes.end()) {
                const auto uvs = readFloats<2>(uv->second, attr_key + ".TEXCOORD_0");
                for (std::size_t i = 0; i < std::min(uvs.size(), mesh.vertices.size()); ++i) mesh.vertices[i].uv = uvs[i];
            }
            if (auto uv = prim.attributes.find("TEXCOORD_1"); uv != prim.attributes.end()) {
                const auto uvs = readFloats<2>(uv->second, attr_key + ".TEXCOORD_1");
                for (std::size_t i = 0; i < std::min(uvs.size(), mesh.vertices.size()); ++i) mesh.vertices[i].uv1 = uvs[i];
            }
            // COLOR_0 (§3.7.2.1): VEC3 or VEC4, float or normalised unsigned byte or short, linear;
            // kept as 8 bits a channel (a 16-bit colour loses what no display shows).
            if (auto col = prim.attributes.find("COLOR_0"); col != prim.attributes.end()) {
                const std::string col_key = attr_key + ".COLOR_0";
                const auto byte = [](float c) { return std::uint8_t(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); };
                if (accessor(col->second, col_key).type == TINYGLTF_TYPE_VEC3) {
                    const auto colors = readFloats<3>(col->second, col_key);
                    for (std::size_t i = 0; i < std::min(colors.size(), mesh.vertices.size()); ++i)
                        mesh.vertices[i].color = {byte(colors[i].r), byte(colors[i].g), byte(colors[i].b), 255};
                } else {
                    const auto colors = readFloats<4>(col->second, col_key);
                    for (std::size_t i = 0; i < std::min(colors.size(), mesh.vertices.size()); ++i)
                        mesh.vertices[i].color = {byte(colors[i].r), byte(colors[i].g), byte(colors[i].b), byte(colors[i].a)};
                }
            }
            std::vector<std::uint32_t> indices;
            if (prim.indices >= 0) {
                indices = readIndices(prim.indices, mesh.vertices.size(), prim_key + ".indices");
            } else {
                indices.resize(mesh.vertices.size());
                for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
            }
            mesh.indices = toTriangleList(indices, mode);
            mesh.indices.resize(mesh.indices.size() / 3 * 3);
            const auto nrm = prim.attributes.find("NORMAL");
            if (nrm != prim.attributes.end()) {
                const auto normals = readFloats<3>(nrm->second, attr_key + ".NORMAL");
                for (std::size_t i = 0; i < std::min(normals.size(), mesh.vertices.size()); ++i)
                    mesh.vertices[i].normal = normals[i];
            } else {
                computeNormals(mesh);
            }
            // The model's tangents where it gives them with its normals; glTF 2.0 §3.7.2.1: without
            // normals, given tangents must be ignored. Otherwise generated (MikkTSpace is what the
            // spec suggests; Lengyel's method gives the same frame on meshes without UV seams).
            const auto tan = prim.attributes.find("TANGENT");
            if (tan != prim.attributes.end() && nrm != prim.attributes.end()) {
                generateTangents(mesh);  // a fallback for vertices past the accessor's end
                const std::string tan_key = attr_key + ".TANGENT";
                if (accessor(tan->second, tan_key).componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                    throw Error(path_, tan_key, "accessor " + std::to_string(tan->second) + ": tangents must be floats");
                const auto tangents = readFloats<4>(tan->second, tan_key);
                for (std::size_t i = 0; i < std::min(tangents.size(), mesh.vertices.size()); ++i) {
                    const glm::vec4 t = tangents[i];
                    // A zero tangent keeps the generated one; w is a sign, ±1.
                    if (glm::length(glm::vec3(t)) > 1e-12f)
                        mesh.vertices[i].tangent = glm::vec4(glm::normalize(glm::vec3(t)), t.w < 0.0f ? -1.0f : 1.0f);
                }
            } else {
                generateTangents(mesh);
            }
            computeBounds(mesh);
            if (!mesh.indices.empty()) {
                scene_.meshes.push_back(std::move(mesh));
                result = static_cast<int>(scene_.meshes.size()) - 1;
            }
        } else {
            // Points and lines: a warning if anything else draws, else the error.
            const std::string& name = model_.meshes[std::size_t(mesh_index)].name;
            skipped_.push_back({prim_key, mode, name.empty() ? "mesh " + std::to_string(mesh_index) : "mesh '" + name + "'",
                                primitive_index});
        }
        meshes_[key] = result;
        return result;
    }

    // glTF 2.0 §3.8.4: a sampler's codes (validated by gltf_checks.cpp) as the scene's sampler;
    // the filters a file leaves undefined are trilinear.
    static TextureSampler samplerFor(const tinygltf::Sampler& s) {
        TextureSampler out;
        const auto wrap = [](int code) {
            return code == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? TextureWrap::ClampToEdge
                   : code == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? TextureWrap::MirroredRepeat
                                                                   : TextureWrap::Repeat;
        };
        out.wrap_s = wrap(s.wrapS);
        out.wrap_t = wrap(s.wrapT);
        if (s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) out.mag_filter = TextureFilter::Nearest;
        switch (s.minFilter) {
            case TINYGLTF_TEXTURE_FILTER_NEAREST: out.min_filter = TextureFilter::Nearest; out.mipmaps = false; break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR: out.mipmaps = false; break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
                out.min_filter = out.mipmap_filter = TextureFilter::Nearest;
                break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: out.mipmap_filter = TextureFilter::Nearest; break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: out.min_filter = TextureFilter::Nearest; break;
            default: break;  // LINEAR_MIPMAP_LINEAR, or undefined
        }
        return out;
    }

    // A glTF texture is an image with a sampler: one scene texture per pair used, so that the
    // texture object carries its sampler's state (an image used with two samplers is held twice,
    // and counts twice against the model's budget: past it, that texture is dropped with a
    // warning, as an image past it is). Each texture is decided once, however many use it.
    int textureFor(int texture_index, const std::string& key) {
        if (texture_index < 0) return -1;
        if (std::size_t(texture_index) >= model_.textures.size())
            throw Error(path_, key, "texture " + std::to_string(texture_index) + " does not exist");
        if (auto it = textures_.find(texture_index); it != textures_.end()) return it->second;
        return textures_[texture_index] = sceneTextureFor(texture_index);
    }

    int sceneTextureFor(int texture_index) {
        const tinygltf::Texture& texture = model_.textures[std::size_t(texture_index)];
        const TextureSampler sampler = texture.sampler >= 0 && std::size_t(texture.sampler) < model_.samplers.size()
                                           ? samplerFor(model_.samplers[std::size_t(texture.sampler)])
                                           : TextureSampler{};
        const int image = imageFor(texture.source, texture_index, sampler);
        if (image < 0 || scene_.sampler(image) == sampler) return image;
        for (const auto& [source, index] : copies_)
            if (source == texture.source && scene_.sampler(index) == sampler) return index;
        const std::size_t bytes = scene_.textures[std::size_t(image)].rgba.size();
        if (bytes > texture_budget_) {
            warn_(Error(path_, item("textures", std::size_t(texture_index)),
                        overTextureBudget() + kGltfTextureDropped)
                      .what());
            return -1;
        }
        texture_budget_ -= bytes;
        scene_.textures.push_back(scene_.textures[std::size_t(image)]);
        scene_.samplers.resize(scene_.textures.size());
        scene_.samplers.back() = sampler;
        const int index = static_cast<int>(scene_.textures.size()) - 1;
        copies_.push_back({texture.source, index});
        return index;
    }

    // The scene texture holding image `source` decoded (with the sampler of the first texture
    // that used it), -1 where it is missing or undecodable.
    int imageFor(int source, int texture_index, const TextureSampler& sampler) {
        if (source < 0) return -1;
        if (auto it = images_.find(source); it != images_.end()) return it->second;
        const std::string image_key = item("images", std::size_t(source));
        if (std::size_t(source) >= model_.images.size())
            throw Error(path_, item("textures", std::size_t(texture_index)) + ".source",
                        "image " + std::to_string(source) + " does not exist");
        const tinygltf::Image& img = model_.images[std::size_t(source)];
        const std::string what = img.uri.empty() || img.uri.rfind("data:", 0) == 0 ? "" : "'" + img.uri + "': ";
        // A missing or undecodable image is dropped with one warning, as three.js and gltfio do:
        // its materials keep their factors. Remembered as -1, so that it is not tried again.
        int& index = images_[source];
        index = -1;
        const std::string dropped = kGltfTextureDropped;
        if (img.image.empty()) {
            if (!what.empty()) warn_(Error(path_, image_key + ".uri", what + "file not found or unreadable" + dropped).what());
            else warn_(Error(path_, image_key, "the image holds no data" + dropped).what());
            return -1;
        }
        try {
            scene_.textures.push_back(decodeImage(img.image, path_, image_key, true, texture_budget_));
        } catch (const Error& e) {
            warn_(Error(path_, image_key, what + e.reason() + dropped).what());
            return -1;
        }
        index = static_cast<int>(scene_.textures.size()) - 1;
        scene_.samplers.resize(scene_.textures.size());
        scene_.samplers.back() = sampler;
        return index;
    }

    // A textureInfo inside an extension, which tinygltf leaves as JSON, as tinygltf's own (with
    // the normal texture's scale); index −1 where there is none. gltf_checks.cpp checked the types.
    static tinygltf::NormalTextureInfo extensionTexture(const tinygltf::Value& v) {
        tinygltf::NormalTextureInfo info;
        if (!v.IsObject()) return info;
        if (v.Get("index").IsInt()) info.index = v.Get("index").GetNumberAsInt();
        if (v.Get("texCoord").IsInt()) info.texCoord = v.Get("texCoord").GetNumberAsInt();
        if (v.Get("scale").IsNumber()) info.scale = v.Get("scale").GetNumberAsDouble();
        const tinygltf::Value& extensions = v.Get("extensions");
        if (extensions.IsObject())
            for (const std::string& name : extensions.Keys()) info.extensions[name] = extensions.Get(name);
        return info;
    }

    // A textureInfo (§3.9.2): its texture, and in `uv` its coordinate set and KHR_texture_transform
    // (whose texCoord, where given, replaces the textureInfo's). A set past TEXCOORD_1 drops the
    // texture with a warning, as a missing image does.
    template <typename Info>
    int textureFor(const Info& info, const std::string& key, TextureTransform& uv) {
        if (info.index < 0) return -1;
        uv = {};
        uv.tex_coord = info.texCoord;
        if (auto ext = info.extensions.find("KHR_texture_transform"); ext != info.extensions.end()) {
            const tinygltf::Value& t = ext->second;
            const auto number = [](const tinygltf::Value& v, double fallback) { return v.IsNumber() ? v.GetNumberAsDouble() : fallback; };
            const tinygltf::Value& offset = t.Get("offset");
            if (offset.IsArray() && offset.ArrayLen() == 2)
                uv.offset = {float(number(offset.Get(0), 0.0)), float(number(offset.Get(1), 0.0))};
            uv.rotation = float(number(t.Get("rotation"), 0.0));
            const tinygltf::Value& scale = t.Get("scale");
            if (scale.IsArray() && scale.ArrayLen() == 2)
                uv.scale = {float(number(scale.Get(0), 1.0)), float(number(scale.Get(1), 1.0))};
            if (t.Has("texCoord") && t.Get("texCoord").IsInt()) uv.tex_coord = t.Get("texCoord").GetNumberAsInt();
            if (!std::isfinite(uv.offset.x) || !std::isfinite(uv.offset.y) || !std::isfinite(uv.rotation) ||
                !std::isfinite(uv.scale.x) || !std::isfinite(uv.scale.y))
                throw Error(path_, key + ".extensions.KHR_texture_transform", "offset, rotation and scale must be finite floats");
        }
        if (uv.tex_coord < 0 || uv.tex_coord > 1) {
            warn_(Error(path_, key + ".texCoord", "TEXCOORD_" + std::to_string(uv.tex_coord) +
                                                     ": only TEXCOORD_0 and TEXCOORD_1 are used (texture dropped)")
                      .what());
            uv = {};
            return -1;
        }
        return textureFor(info.index, key + ".index");
    }

    Material materialFor(int material_index) {
        Material m;  // glTF's default material: white, fully metallic, fully rough
        m.color = glm::vec3(1.0f);
        m.metallic = 1.0f;
        m.roughness = 1.0f;
        if (material_index < 0) return m;
        const std::string key = item("materials", std::size_t(material_index));
        if (std::size_t(material_index) >= model_.materials.size())
            throw Error(path_, key, "material " + std::to_string(material_index) + " does not exist");
        const tinygltf::Material& src = model_.materials[std::size_t(material_index)];
        const auto& pbr = src.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() >= 3)
            m.color = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
        if (pbr.baseColorFactor.size() == 4) m.alpha = static_cast<float>(pbr.baseColorFactor[3]);
        if (src.alphaMode == "MASK") m.alpha_mode = AlphaMode::Mask;
        if (src.alphaMode == "BLEND") m.alpha_mode = AlphaMode::Blend;
        m.alpha_cutoff = static_cast<float>(src.alphaCutoff);
        m.metallic = static_cast<float>(pbr.metallicFactor);
        m.roughness = static_cast<float>(pbr.roughnessFactor);
        if (src.emissiveFactor.size() == 3)
            m.emissive = {src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]};
        m.double_sided = src.doubleSided;
        m.unlit = src.extensions.count("KHR_materials_unlit") > 0;
        // An unlit colour is a display value (docs/scene-format.md); glTF's factor is linear.
        if (m.unlit) m.color = srgbEncode(glm::clamp(m.color, 0.0f, 1.0f));
        const std::string pbr_key = key + ".pbrMetallicRoughness";
        m.base_color_texture = textureFor(pbr.baseColorTexture, pbr_key + ".baseColorTexture", m.base_color_uv);
        m.metallic_roughness_texture =
            textureFor(pbr.metallicRoughnessTexture, pbr_key + ".metallicRoughnessTexture", m.metallic_roughness_uv);
        if (src.normalTexture.index >= 0) {
            const double scale = src.normalTexture.scale;
            if (!std::isfinite(scale) || std::abs(scale) > 1e3)
                throw Error(path_, key + ".normalTexture.scale", "must be a finite number of at most 1000 in size");
            m.normal_texture = textureFor(src.normalTexture, key + ".normalTexture", m.normal_uv);
            m.normal_scale = static_cast<float>(scale);
            // Tangents are built from TEXCOORD_0 only: a map on another set would be misread.
            if (m.normal_uv.tex_coord != 0)
                throw Error(path_, key + ".normalTexture.texCoord",
                            "is " + std::to_string(m.normal_uv.tex_coord) +
                                "; normal maps on texture coordinates other than 0 are not supported");
        }
        m.emissive_texture = textureFor(src.emissiveTexture, key + ".emissiveTexture", m.emissive_uv);
        // KHR_materials_emissive_strength scales emissiveFactor past glTF's 0..1 (HDR emission).
        if (auto ext = src.extensions.find("KHR_materials_emissive_strength"); ext != src.extensions.end()) {
            const tinygltf::Value& strength = ext->second.Get("emissiveStrength");
            if (strength.IsNumber()) m.emissive *= static_cast<float>(strength.GetNumberAsDouble());
        }
        // KHR_materials_ior and KHR_materials_specular's factors (its textures below).
        const auto extensionNumber = [&](const char* extension, const char* name, double fallback) {
            auto ext = src.extensions.find(extension);
            if (ext == src.extensions.end() || !ext->second.Get(name).IsNumber()) return fallback;
            return ext->second.Get(name).GetNumberAsDouble();
        };
        m.ior = static_cast<float>(extensionNumber("KHR_materials_ior", "ior", 1.5));
        m.specular = static_cast<float>(extensionNumber("KHR_materials_specular", "specularFactor", 1.0));
        m.clearcoat = static_cast<float>(extensionNumber("KHR_materials_clearcoat", "clearcoatFactor", 0.0));
        m.clearcoat_roughness = static_cast<float>(extensionNumber("KHR_materials_clearcoat", "clearcoatRoughnessFactor", 0.0));
        if (auto ext = src.extensions.find("KHR_materials_specular"); ext != src.extensions.end()) {
            const std::string specular_key = key + ".extensions.KHR_materials_specular";
            m.specular_texture = textureFor(extensionTexture(ext->second.Get("specularTexture")),
                                            specular_key + ".specularTexture", m.specular_uv);
            m.specular_color_texture = textureFor(extensionTexture(ext->second.Get("specularColorTexture")),
                                                  specular_key + ".specularColorTexture", m.specular_color_uv);
            const tinygltf::Value& c = ext->second.Get("specularColorFactor");
            if (c.IsArray() && c.ArrayLen() == 3)
                for (int i = 0; i < 3; ++i)
                    if (c.Get(i).IsNumber()) m.specular_color[i] = static_cast<float>(c.Get(i).GetNumberAsDouble());
        }
        if (src.occlusionTexture.index >= 0) {
            m.occlusion_texture = textureFor(src.occlusionTexture, key + ".occlusionTexture", m.occlusion_uv);
            m.occlusion_strength = static_cast<float>(src.occlusionTexture.strength);
        }
        if (auto ext = src.extensions.find("KHR_materials_clearcoat"); ext != src.extensions.end()) {
            const std::string coat_key = key + ".extensions.KHR_materials_clearcoat";
            m.clearcoat_texture =
                textureFor(extensionTexture(ext->second.Get("clearcoatTexture")), coat_key + ".clearcoatTexture", m.clearcoat_uv);
            m.clearcoat_roughness_texture = textureFor(extensionTexture(ext->second.Get("clearcoatRoughnessTexture")),
                                                       coat_key + ".clearcoatRoughnessTexture", m.clearcoat_roughness_uv);
            const tinygltf::NormalTextureInfo coat_normal = extensionTexture(ext->second.Get("clearcoatNormalTexture"));
            if (coat_normal.index >= 0) {
                const std::string normal_key = coat_key + ".clearcoatNormalTexture";
                if (!std::isfinite(coat_normal.scale) || std::abs(coat_normal.scale) > 1e3)
                    throw Error(path_, normal_key + ".scale", "must be a finite number of at most 1000 in size");
                m.clearcoat_normal_texture = textureFor(coat_normal, normal_key, m.clearcoat_normal_uv);
                m.clearcoat_normal_scale = static_cast<float>(coat_normal.scale);
                if (m.clearcoat_normal_texture >= 0 && m.clearcoat_normal_uv.tex_coord != 0)
                    throw Error(path_, normal_key + ".texCoord",
                                "is " + std::to_string(m.clearcoat_normal_uv.tex_coord) +
                                    "; normal maps on texture coordinates other than 0 are not supported");
            }
        }
        return m;
    }

    std::string path_;
    Scene& scene_;
    tinygltf::Model model_;
    std::vector<MeshPart> parts_;
    std::map<std::pair<int, int>, int> meshes_;
    std::map<int, int> images_;
    std::vector<std::pair<int, int>> copies_;  // (image, scene texture): images again, with another sampler
    std::map<int, int> textures_;              // glTF texture -> scene texture, -1 where dropped
    std::size_t texture_budget_ = gltf::kMaxTextureBytes;
    struct ExternalFiles {
        std::map<std::string, std::vector<std::uint8_t>> read;  // by path, within this import
        std::uint64_t handed_out = 0;
    };
    ExternalFiles external_files_;
    const ImportWarning& warn_;
    ModelNodes* nodes_;
    int scene_index_ = -1;  // which of model_.scenes; −1: the file's `scene`
    struct Skipped {  // a primitive of points or lines
        std::string key;
        int mode;
        std::string mesh;
        int primitive;
    };
    std::vector<Skipped> skipped_;
};

// ---- OBJ ----------------------------------------------------------------------------------

// The most vertices one OBJ face may have: tinyobjloader's triangulation is quadratic or worse
// in the face size, so one 100,000-vertex face would take minutes.
constexpr std::size_t kMaxObjFaceVertices = 1024;
// mtllib lines in one OBJ, and the bytes of all its material libraries together.
constexpr std::size_t kMaxObjMtllibLines = 64;
constexpr std::size_t kMaxObjMtlBytes = std::size_t(64) << 20;  // 64 MiB
// And over the whole file, the sum of n² for the faces of n > 4 vertices (the ones that take
// real work): 2^26 is 64 faces of 1024 vertices, under a second.
constexpr std::size_t kMaxObjPolygonWork = std::size_t(1) << 26;

// One `f` corner's references, 1-based as written (0: not given), negative: relative.
struct ObjCorner {
    long v = 0, vt = 0, vn = 0;
};

std::vector<std::string_view> objTokens(std::string_view line) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
    return tokens;
}

// Checks what tinyobjloader does not, before it runs: face sizes, references to vertices,
// texture coordinates and normals that exist (counted over the whole file; negative references
// count back from the line), and finite numbers. Errors name the line.
void prescanObj(const std::string& text, const std::string& path) {
    struct Face {
        std::size_t line;
        ObjCorner largest;  // the largest positive reference of each kind
    };
    std::vector<Face> faces;
    std::size_t counts[3] = {0, 0, 0};  // v, vt, vn so far
    const char* kinds[3] = {"v", "vt", "vn"};
    const char* names[3] = {"vertex", "texture coordinate", "normal"};
    std::size_t line_number = 0;
    std::size_t polygon_work = 0;
    for (std::size_t pos = 0; pos < text.size();) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        const std::vector<std::string_view> tokens = objTokens(line);
        if (tokens.empty()) continue;
        const std::string key = "line " + std::to_string(line_number);
        for (int k = 0; k < 3; ++k) {
            if (tokens[0] != kinds[k]) continue;
            ++counts[k];
            for (std::size_t t = 1; t < tokens.size(); ++t) {
                const std::string number(tokens[t]);
                char* parsed_end = nullptr;
                const double value = std::strtod(number.c_str(), &parsed_end);
                if (parsed_end != number.c_str() && !std::isfinite(value))
                    throw Error(path, key, std::string(kinds[k]) + ": '" + number + "' is not a finite number");
            }
        }
        if (tokens[0] != "f") continue;
        if (tokens.size() - 1 > kMaxObjFaceVertices)
            throw Error(path, key, "f: a face of " + gltf::withThousands(tokens.size() - 1) + " vertices; at most " +
                                       std::to_string(kMaxObjFaceVertices) + " are supported");
        const std::size_t n = tokens.size() - 1;
        if (n > 4 && (polygon_work += n * n) > kMaxObjPolygonWork)
            throw Error(path, key, "f: the file's polygons of more than 4 vertices are too many to triangulate (at most " +
                                       gltf::withThousands(kMaxObjPolygonWork) +
                                       " for the sum of their vertex counts squared)");
        Face face{line_number, {}};
        for (std::size_t t = 1; t < tokens.size(); ++t) {
            std::string_view corner = tokens[t];
            for (int k = 0; k < 3 && !corner.empty(); ++k) {
                const std::size_t slash = corner.find('/');
                const std::string field(corner.substr(0, slash));
                corner = slash == std::string_view::npos ? std::string_view() : corner.substr(slash + 1);
                if (field.empty()) continue;
                char* parsed_end = nullptr;
                errno = 0;
                const long ref = std::strtol(field.c_str(), &parsed_end, 10);
                // Past long's range strtol saturates (and −LONG_MIN does not exist): no file has
                // that many lines, so the reference is refused as nothing it could name.
                if (errno == ERANGE)
                    throw Error(path, key, "f: " + std::string(names[k]) + " " + field + " does not exist (" +
                                               std::to_string(counts[k]) + " " + kinds[k] + " lines above)");
                if (*parsed_end != '\0' || ref == 0)
                    throw Error(path, key, "f: '" + std::string(tokens[t]) + "' is not a valid reference (" +
                                               names[k] + " numbers start at 1)");
                long& largest = k == 0 ? face.largest.v : k == 1 ? face.largest.vt : face.largest.vn;
                if (ref < 0 && std::size_t(-ref) > counts[k])
                    throw Error(path, key, "f: " + std::string(names[k]) + " " + field + " does not exist (" +
                                               std::to_string(counts[k]) + " " + kinds[k] + " lines above)");
                if (ref > 0) largest = std::max(largest, ref);
            }
        }
        faces.push_back(face);
    }
    for (const Face& face : faces) {
        const long largest[3] = {face.largest.v, face.largest.vt, face.largest.vn};
        for (int k = 0; k < 3; ++k)
            if (std::size_t(largest[k]) > counts[k])
                throw Error(path, "line " + std::to_string(face.line),
                            "f: " + std::string(names[k]) + " " + std::to_string(largest[k]) + " does not exist (the file has " +
                                std::to_string(counts[k]) + " " + kinds[k] + " lines)");
    }
}

// The scene validator's ranges for an OBJ material (colours ≥ 0 and finite, metallic and
// roughness 0..1).
void checkObjMaterial(const tinyobj::material_t& m, const std::string& path) {
    const std::string key = "material '" + m.name + "'";
    auto colour = [&](const float* c, const char* name) {
        for (int i = 0; i < 3; ++i)
            if (!std::isfinite(c[i]) || c[i] < 0)
                throw Error(path, key, std::string(name) + ": " + std::to_string(c[i]) + " is not a finite number ≥ 0");
    };
    colour(m.diffuse, "Kd");
    colour(m.emission, "Ke");
    auto unit = [&](float v, const char* name) {
        if (!std::isfinite(v) || v < 0 || v > 1)
            throw Error(path, key, std::string(name) + ": " + std::to_string(v) + " is out of range (0 to 1)");
    };
    unit(m.metallic, "Pm");
    unit(m.roughness, "Pr");
}

// An .mtl's file name as Speculum resolves it: Windows separators made '/' (.\tex.jpg, a\b.png),
// as Blender and three.js's MTLLoader read them.
std::string objFileName(std::string name) {
    std::replace(name.begin(), name.end(), '\\', '/');
    return name;
}

std::vector<MeshPart> importObj(const std::string& path, Scene& scene, const ImportWarning& warn) {
    const std::string obj_text = readFileText(path);
    const std::string base = parentDirectory(path);
    // tinyobjloader reads material libraries from disk by itself; read ours through files.hpp so
    // that embedded models work, then hand over the text.
    // Each distinct library is read once; the number of mtllib lines and the bytes of all the
    // libraries together are bounded (a line repeated 100,000 times read its file each time).
    std::string mtl_text;
    std::set<std::string> read_libraries;
    std::size_t mtllib_lines = 0, line = 1, counted_to = 0;
    for (std::size_t pos = obj_text.find("mtllib"); pos != std::string::npos;
         pos = obj_text.find("mtllib", pos + 6)) {
        if (pos != 0 && obj_text[pos - 1] != '\n') continue;
        line += static_cast<std::size_t>(std::count(obj_text.begin() + std::ptrdiff_t(counted_to),
                                                    obj_text.begin() + std::ptrdiff_t(pos), '\n'));
        counted_to = pos;
        const std::string line_key = "line " + std::to_string(line);
        if (++mtllib_lines > kMaxObjMtllibLines)
            throw Error(path, line_key, "more than " + std::to_string(kMaxObjMtllibLines) +
                                            " mtllib lines (material libraries) are not supported");
        std::size_t end = obj_text.find_first_of("\r\n", pos);
        std::string name = obj_text.substr(pos + 6, end == std::string::npos ? std::string::npos : end - pos - 6);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        const std::string mtl_path = resolvePath(base, objFileName(name));
        if (!read_libraries.insert(mtl_path).second) continue;
        if (!fileExists(mtl_path)) {
            // Other viewers load the geometry with default materials; so does Speculum.
            warn(Error(path, line_key, "material library not found: " + mtl_path +
                                           " (its materials dropped, the default material is used)")
                     .what());
            continue;
        }
        const std::size_t budget = kMaxObjMtlBytes - std::min(kMaxObjMtlBytes, mtl_text.size());
        try {
            mtl_text += readFileText(mtl_path, budget) + "\n";
        } catch (const Error& e) {
            throw Error(path, line_key, "material library " + mtl_path + ": " + e.reason() + " (all of a model's material libraries together may hold " + describeBytes(kMaxObjMtlBytes) + ")");
        }
    }
    prescanObj(obj_text, path);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(obj_text, mtl_text, config))
        throw Error(path, "", "cannot parse OBJ: " + reader.Error());
    const auto& attrib = reader.GetAttrib();
    const auto& materials = reader.GetMaterials();
    for (const auto& material : materials) checkObjMaterial(material, path);
    std::size_t triangles = 0;
    for (const auto& shape : reader.GetShapes()) triangles += shape.mesh.num_face_vertices.size();
    if (triangles > gltf::kMaxTriangles)
        throw Error(path, "", "the model holds more than " + gltf::withThousands(gltf::kMaxTriangles) +
                                  " triangles, the most Speculum loads");
    std::size_t texture_budget = gltf::kMaxTextureBytes;

    std::map<std::string, int> textures;
    // A missing or undecodable texture is dropped with one warning; the material keeps Kd.
    auto texture = [&](const std::string& name, const std::string& material) -> int {
        if (name.empty()) return -1;
        if (auto it = textures.find(name); it != textures.end()) return it->second;
        int& index = textures[name];
        index = -1;
        const std::string tex_path = resolvePath(base, objFileName(name));
        const std::string dropped = " (texture of material '" + material + "' dropped, its factors are used)";
        if (!fileExists(tex_path)) {
            warn(Error(path, "material '" + material + "'", "texture not found: " + tex_path + dropped).what());
            return -1;
        }
        try {
            scene.textures.push_back(decodeImage(readFileBytes(tex_path), tex_path, "", false, texture_budget));
        } catch (const Error& e) {
            warn(Error(path, "material '" + material + "'", "texture " + tex_path + ": " + e.reason() + dropped).what());
            return -1;
        }
        return index = static_cast<int>(scene.textures.size()) - 1;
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
                // prescanObj refused references to missing normals and texture coordinates.
                if (i.normal_index >= 0) {
                    if (std::size_t(3 * i.normal_index + 2) >= attrib.normals.size())
                        throw Error(path, "f", "face refers to a missing normal");
                    v.normal = {attrib.normals[3 * i.normal_index], attrib.normals[3 * i.normal_index + 1],
                                attrib.normals[3 * i.normal_index + 2]};
                } else {
                    has_normals = false;
                }
                if (i.texcoord_index >= 0) {
                    if (std::size_t(2 * i.texcoord_index + 1) >= attrib.texcoords.size())
                        throw Error(path, "f", "face refers to a missing texture coordinate");
                    v.uv = {attrib.texcoords[2 * i.texcoord_index], attrib.texcoords[2 * i.texcoord_index + 1]};
                }
                // Vertex colours (`v x y z r g b`, tinyobjloader's extension; white where a file
                // has none), multiplying Kd as glTF's COLOR_0 does the base colour.
                if (attrib.colors.size() == attrib.vertices.size()) {
                    const auto byte = [](float c) {
                        return std::uint8_t(std::lround(std::clamp(std::isfinite(c) ? c : 1.0f, 0.0f, 1.0f) * 255.0f));
                    };
                    v.color = {byte(attrib.colors[3 * i.vertex_index]), byte(attrib.colors[3 * i.vertex_index + 1]),
                               byte(attrib.colors[3 * i.vertex_index + 2]), 255};
                }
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
        generateTangents(mesh);
        computeBounds(mesh);
        Material m;
        if (material_id >= 0 && std::size_t(material_id) < materials.size()) {
            const auto& src = materials[material_id];
            m.color = {src.diffuse[0], src.diffuse[1], src.diffuse[2]};
            m.emissive = {src.emission[0], src.emission[1], src.emission[2]};
            m.roughness = src.roughness > 0 ? src.roughness : 0.6f;
            m.metallic = src.metallic;
            m.base_color_texture = texture(src.diffuse_texname, src.name);
        }
        scene.meshes.push_back(std::move(mesh));
        parts.push_back({static_cast<int>(scene.meshes.size()) - 1, glm::mat4(1.0f), m});
    }
    if (parts.empty()) throw Error(path, "", "the model holds no triangles");
    return parts;
}

}  // namespace

void warnOnStderr(const std::string& message) { std::fprintf(stderr, "speculum: warning: %s\n", message.c_str()); }

std::vector<MeshPart> importModel(const std::string& path, Scene& scene, const ImportWarning& warn, ModelNodes* nodes,
                                  int gltf_scene) {
    const std::string ext = lowerExtension(path);
    if (ext != ".gltf" && ext != ".glb" && ext != ".obj")
        throw Error(path, "", "unsupported model format '" + ext + "' (use .gltf, .glb or .obj)");
    if (!fileExists(path)) throw Error(path, "", "model file not found");
    if (ext == ".obj" && gltf_scene >= 0)
        throw NoSuchGltfScene(path, "", path + " is an OBJ file, which has no scenes to choose from (glTF files do)");
    if (nodes) *nodes = {};
    return ext == ".obj" ? importObj(path, scene, warn) : GltfImporter(path, scene, warn, nodes, gltf_scene).run();
}

}  // namespace speculum
