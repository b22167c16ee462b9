// Hostile model files (issue 12): every malformed glTF, GLB or OBJ fails with one speculum::Error
// naming the file, the JSON path (or OBJ line) and the reason; none crashes, hangs or leaks a
// library exception. And what other tools are lenient about (issue 13: a missing texture or
// material library, Windows paths in an .mtl) loads with one warning each; strips, fans and
// sparse accessors load. The models are generated here from one valid triangle, changed one way
// each.
#include <gtest/gtest.h>

#include "gltf_writer.hpp"
#include "test_dir.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <stb/stb_image_write.h>
#include <string>
#include <tuple>
#include <vector>

#include "scene/files.hpp"
#include "scene/gltf_checks.hpp"
#include "scene/model_import.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"

namespace speculum {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

using test::appendBytes;
using test::base64;

// The vertex data of one triangle: positions (bytes 0-35), normals (36-71), uvs (72-95) and
// unsigned short indices (96-101, padded to 104).
std::vector<std::uint8_t> triangleBuffer(float first_x = 0.0f, float first_normal_y = 0.0f, float first_u = 0.0f) {
    std::vector<std::uint8_t> bytes;
    appendBytes<float>(bytes, {first_x, 0, 0, 1, 0, 0, 0, 1, 0});
    appendBytes<float>(bytes, {0, first_normal_y, 1, 0, 0, 1, 0, 0, 1});
    appendBytes<float>(bytes, {first_u, 0, 1, 0, 0, 1});
    appendBytes<std::uint16_t>(bytes, {0, 1, 2, 0});
    return bytes;
}

json bufferJson(const std::vector<std::uint8_t>& bytes) {
    return {{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}};
}

// A valid glTF: one node drawing one indexed triangle with one material.
json triangleGltf(const std::vector<std::uint8_t>& buffer = triangleBuffer()) {
    json doc = json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                  "indices": 3, "material": 0}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1],
                                              "metallicFactor": 0.5, "roughnessFactor": 0.5}}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
        {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"}],
      "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 36},
        {"buffer": 0, "byteOffset": 36, "byteLength": 36},
        {"buffer": 0, "byteOffset": 72, "byteLength": 24},
        {"buffer": 0, "byteOffset": 96, "byteLength": 6}]
    })");
    doc["buffers"] = json::array({bufferJson(buffer)});
    return doc;
}

// A chain of `depth` nodes, each the only child of the one before; the last draws the triangle.
json nodeChainGltf(std::size_t depth) {
    json doc = triangleGltf();
    json nodes = json::array();
    for (std::size_t i = 0; i + 1 < depth; ++i) nodes.push_back({{"children", {i + 1}}});
    nodes.push_back({{"mesh", 0}});
    doc["nodes"] = nodes;
    return doc;
}

class ModelImportHardening : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = speculum::test::freshTestDir("speculum_model_hardening_");
    }

    std::string write(const std::string& name, const std::string& bytes) const {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << bytes;
        return path.string();
    }
    std::string write(const std::string& name, const std::vector<std::uint8_t>& bytes) const {
        return write(name, std::string(bytes.begin(), bytes.end()));
    }
    std::string writeGltf(const json& doc, const std::string& name = "model.gltf") const {
        return write(name, doc.dump());
    }

    // importModel(path) must fail with an Error of this file and key whose reason holds every word.
    static testing::AssertionResult failsWith(const std::string& path, const std::string& key,
                                              std::initializer_list<const char*> words) {
        Scene scene;
        try {
            importModel(path, scene);
        } catch (const Error& e) {
            if (e.file() != path)
                return testing::AssertionFailure() << "file is '" << e.file() << "' in: " << e.what();
            if (e.key() != key)
                return testing::AssertionFailure() << "key is '" << e.key() << "', expected '" << key
                                                   << "' in: " << e.what();
            for (const char* word : words)
                if (e.reason().find(word) == std::string::npos)
                    return testing::AssertionFailure() << "reason lacks '" << word << "': " << e.what();
            return testing::AssertionSuccess();
        } catch (const std::exception& e) {
            return testing::AssertionFailure() << "threw a non-speculum exception: " << e.what();
        }
        return testing::AssertionFailure() << "imported without error: " << path;
    }
    testing::AssertionResult gltfFailsWith(const json& doc, const std::string& key,
                                           std::initializer_list<const char*> words) const {
        return failsWith(writeGltf(doc), key, words);
    }

    // importModel(path) must load and warn once, the warning starting "PATH: " + `start`.
    static testing::AssertionResult loadsWithOneWarning(const std::string& path, const std::string& start,
                                                        Scene* out = nullptr) {
        Scene scene;
        std::vector<std::string> warnings;
        try {
            importModel(path, out ? *out : scene, [&](const std::string& w) { warnings.push_back(w); });
        } catch (const std::exception& e) {
            return testing::AssertionFailure() << "did not load: " << e.what();
        }
        if (warnings.size() != 1) return testing::AssertionFailure() << warnings.size() << " warnings, expected one";
        if (warnings[0].rfind(path + ": " + start, 0) != 0)
            return testing::AssertionFailure() << "the warning does not start '" << path << ": " << start
                                               << "': " << warnings[0];
        return testing::AssertionSuccess();
    }
    testing::AssertionResult loadsWithOneWarning(const json& doc, const std::string& start) const {
        return loadsWithOneWarning(writeGltf(doc), start);
    }
    testing::AssertionResult loadsWithNoWarning(const json& doc) const {
        Scene scene;
        std::vector<std::string> warnings;
        try {
            importModel(writeGltf(doc), scene, [&](const std::string& w) { warnings.push_back(w); });
        } catch (const std::exception& e) {
            return testing::AssertionFailure() << "did not load: " << e.what();
        }
        if (!warnings.empty()) return testing::AssertionFailure() << "warned: " << warnings[0];
        return testing::AssertionSuccess();
    }

    fs::path dir_;
};

std::vector<std::uint8_t> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---- the valid models still load ------------------------------------------------------------

TEST_F(ModelImportHardening, TheTriangleAndTheShippedModelsLoad) {
    Scene scene;
    const auto parts = importModel(writeGltf(triangleGltf()), scene);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(scene.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));
    for (const char* model : {"Box.glb", "BoxTextured.glb", "NegativeScaleTest.glb", "OrientationTest.glb",
                              "Suzanne/Suzanne.gltf", "teapot.obj"}) {
        Scene s;
        EXPECT_NO_THROW(importModel(std::string(SPECULUM_ASSET_DIR) + "/models/" + model, s)) << model;
    }
}

// ---- node hierarchy (crash: stack overflow in the recursive visit) ---------------------------

TEST_F(ModelImportHardening, DeepNodeHierarchyIsRefusedNotACrash) {
    const std::string path = writeGltf(nodeChainGltf(16000));
    const std::string key = "nodes[" + std::to_string(gltf::kMaxNodeDepth) + "]";
    EXPECT_TRUE(failsWith(path, key, {"deeper than"}));
}

TEST_F(ModelImportHardening, DeepButAllowedHierarchyLoads) {
    Scene scene;
    const auto parts = importModel(writeGltf(nodeChainGltf(gltf::kMaxNodeDepth)), scene);
    EXPECT_EQ(parts.size(), 1u);
}

TEST_F(ModelImportHardening, NodeCyclesAndSharedChildrenAreRefused) {
    json cycle = triangleGltf();
    cycle.erase("scene");
    cycle.erase("scenes");
    cycle["nodes"] = json::parse(R"([{"mesh": 0, "children": [1]}, {"children": [0]}])");
    EXPECT_TRUE(gltfFailsWith(cycle, "nodes[0]", {"cycle"}));

    json self = triangleGltf();
    self["nodes"][0]["children"] = {0};
    EXPECT_TRUE(gltfFailsWith(self, "nodes[0]", {"cycle"}));

    json shared = triangleGltf();
    shared["nodes"] = json::parse(R"([{"children": [2]}, {"children": [2]}, {"mesh": 0}])");
    shared["scenes"][0]["nodes"] = {0, 1};
    EXPECT_TRUE(gltfFailsWith(shared, "nodes[1].children[0]", {"node 2", "already a child of node 0"}));

    json not_root = triangleGltf();
    not_root["nodes"] = json::parse(R"([{"children": [1]}, {"mesh": 0}])");
    not_root["scenes"][0]["nodes"] = {1};
    EXPECT_TRUE(gltfFailsWith(not_root, "scenes[0].nodes[0]", {"root nodes only"}));
}

// ---- indices out of range ("internal error" from std::out_of_range) --------------------------

TEST_F(ModelImportHardening, EveryIndexIsCheckedAtItsJsonPath) {
    struct Case {
        const char* pointer;  // where the bad index goes
        int value;
        const char* key;
        const char* what;
    };
    const Case cases[] = {
        {"/meshes/0/primitives/0/attributes/POSITION", -5, "meshes[0].primitives[0].attributes.POSITION", "accessor -5"},
        {"/meshes/0/primitives/0/attributes/NORMAL", 4, "meshes[0].primitives[0].attributes.NORMAL", "accessor 4"},
        {"/meshes/0/primitives/0/indices", 9, "meshes[0].primitives[0].indices", "accessor 9"},
        {"/meshes/0/primitives/0/material", 6, "meshes[0].primitives[0].material", "material 6"},
        {"/accessors/0/bufferView", 7, "accessors[0].bufferView", "bufferView 7"},
        {"/bufferViews/0/buffer", 3, "bufferViews[0].buffer", "buffer 3"},
        {"/nodes/0/mesh", 2, "nodes[0].mesh", "mesh 2"},
        {"/scene", 4, "scene", "scene 4"},
        {"/scenes/0/nodes/0", 1, "scenes[0].nodes[0]", "node 1"},
    };
    for (const Case& c : cases) {
        json doc = triangleGltf();
        doc[json::json_pointer(c.pointer)] = c.value;
        EXPECT_TRUE(gltfFailsWith(doc, c.key, {c.what, "does not exist"})) << c.pointer;
    }
}

TEST_F(ModelImportHardening, TextureImageAndSamplerIndicesAreChecked) {
    json doc = triangleGltf();
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 9}};
    EXPECT_TRUE(gltfFailsWith(doc, "materials[0].pbrMetallicRoughness.baseColorTexture.index",
                              {"texture 9", "does not exist"}));
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", -1}};
    EXPECT_TRUE(gltfFailsWith(doc, "materials[0].pbrMetallicRoughness.baseColorTexture.index",
                              {"texture -1", "does not exist"}));

    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    doc["textures"] = json::parse(R"([{"source": 5}])");
    EXPECT_TRUE(gltfFailsWith(doc, "textures[0].source", {"image 5", "does not exist"}));
    doc["textures"] = json::parse(R"([{"sampler": 2}])");
    EXPECT_TRUE(gltfFailsWith(doc, "textures[0].sampler", {"sampler 2", "does not exist"}));
}

// ---- accessor types the importer reads --------------------------------------------------------

TEST_F(ModelImportHardening, AttributeAndIndexTypesAreChecked) {
    json vec2_position = triangleGltf();
    vec2_position["accessors"][0]["type"] = "VEC2";
    EXPECT_TRUE(gltfFailsWith(vec2_position, "meshes[0].primitives[0].attributes.POSITION", {"VEC2", "VEC3 of FLOAT"}));

    json float_indices = triangleGltf();
    float_indices["accessors"][3]["componentType"] = 5126;
    float_indices["bufferViews"][3]["byteLength"] = 8;  // room for the wider elements: only the type is wrong
    float_indices["accessors"][3]["count"] = 2;
    EXPECT_TRUE(gltfFailsWith(float_indices, "meshes[0].primitives[0].indices", {"FLOAT", "UNSIGNED"}));

    json vec2_normal = triangleGltf();
    vec2_normal["accessors"][1]["type"] = "VEC2";
    EXPECT_TRUE(gltfFailsWith(vec2_normal, "meshes[0].primitives[0].attributes.NORMAL", {"VEC2", "VEC3 of FLOAT"}));

    json vec3_uv = triangleGltf();
    vec3_uv["accessors"][2]["type"] = "VEC3";
    vec3_uv["accessors"][2]["count"] = 2;
    vec3_uv["accessors"][0]["count"] = 2;
    vec3_uv["accessors"][1]["count"] = 2;
    EXPECT_TRUE(gltfFailsWith(vec3_uv, "meshes[0].primitives[0].attributes.TEXCOORD_0", {"VEC3", "VEC2"}));

    json short_count = triangleGltf();
    short_count["accessors"][1]["count"] = 2;
    EXPECT_TRUE(gltfFailsWith(short_count, "meshes[0].primitives[0].attributes.NORMAL", {"2 elements", "same count"}));
}

TEST_F(ModelImportHardening, NormalizedUnsignedTexcoordsAreRead) {
    std::vector<std::uint8_t> buffer = triangleBuffer();
    buffer.resize(72);  // positions and normals
    appendBytes<std::uint16_t>(buffer, {0, 0, 65535, 0, 0, 65535});
    appendBytes<std::uint16_t>(buffer, {0, 1, 2, 0});
    json doc = triangleGltf(buffer);
    doc["accessors"][2] = {{"bufferView", 2}, {"componentType", 5123}, {"normalized", true}, {"count", 3}, {"type", "VEC2"}};
    doc["bufferViews"][2] = {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 12}};
    doc["bufferViews"][3] = {{"buffer", 0}, {"byteOffset", 84}, {"byteLength", 6}};
    Scene scene;
    importModel(writeGltf(doc), scene);
    EXPECT_FLOAT_EQ(scene.meshes[0].vertices[1].uv.x, 1.0f);
    EXPECT_FLOAT_EQ(scene.meshes[0].vertices[2].uv.y, 1.0f);

    doc["accessors"][2]["normalized"] = false;
    EXPECT_TRUE(gltfFailsWith(doc, "meshes[0].primitives[0].attributes.TEXCOORD_0", {"UNSIGNED_SHORT", "normalized"}));
}

TEST_F(ModelImportHardening, ZeroFilledAccessorsAndEmptySparseObjectsAreRefused) {
    json no_view = triangleGltf();
    no_view["accessors"][0].erase("bufferView");
    EXPECT_TRUE(gltfFailsWith(no_view, "meshes[0].primitives[0].attributes.POSITION", {"no bufferView"}));
    json sparse = triangleGltf();
    sparse["accessors"][0]["sparse"] = json::object();
    EXPECT_TRUE(gltfFailsWith(sparse, "accessors[0].sparse.count", {"missing (required)"}));
}

// ---- sizes: buffers, views and accessors ------------------------------------------------------

TEST_F(ModelImportHardening, BuffersViewsAndAccessorsMustFit) {
    json long_buffer = triangleGltf();
    long_buffer["buffers"][0]["byteLength"] = 1'000'000'000;
    EXPECT_TRUE(gltfFailsWith(long_buffer, "buffers[0].byteLength", {"1,000,000,000", "104"}));

    json long_view = triangleGltf();
    long_view["bufferViews"][3]["byteLength"] = 100;
    EXPECT_TRUE(gltfFailsWith(long_view, "bufferViews[3]", {"outside buffer 0"}));

    // (count − 1) × stride would overflow 32 bits; the check must not.
    json huge_count = triangleGltf();
    for (int a = 0; a < 3; ++a) huge_count["accessors"][a]["count"] = 4'000'000'000LL;
    EXPECT_TRUE(gltfFailsWith(huge_count, "accessors[0]", {"4,000,000,000 elements", "bufferView 0"}));
}

TEST_F(ModelImportHardening, ExternalBuffersMustExist) {
    json doc = triangleGltf();
    const std::vector<std::uint8_t> bytes = triangleBuffer();
    write("tri angle.bin", bytes);
    doc["buffers"][0] = {{"byteLength", bytes.size()}, {"uri", "tri%20angle.bin"}};
    Scene scene;
    EXPECT_NO_THROW(importModel(writeGltf(doc), scene));
    doc["buffers"][0]["uri"] = "gone.bin";
    EXPECT_TRUE(gltfFailsWith(doc, "buffers[0].uri", {"'gone.bin'", "not found"}));
    write("short.bin", std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 50));
    doc["buffers"][0]["uri"] = "short.bin";
    EXPECT_TRUE(gltfFailsWith(doc, "", {"short.bin", "holds 50 bytes", "byteLength says 104"}));
}

TEST_F(ModelImportHardening, DracoPrimitivesSaySo) {
    // Draco in extensionsUsed only: allowed, but a primitive with no uncompressed fallback
    // (accessors without bufferView) cannot be drawn.
    json doc = triangleGltf();
    doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    doc["meshes"][0]["primitives"][0]["extensions"] = {{"KHR_draco_mesh_compression", {{"bufferView", 0}}}};
    doc["accessors"][0].erase("bufferView");
    EXPECT_TRUE(gltfFailsWith(doc, "meshes[0].primitives[0].attributes.POSITION",
                              {"Draco", "KHR_draco_mesh_compression", "does not implement"}));
}

// ---- node transforms and schema types ---------------------------------------------------------

TEST_F(ModelImportHardening, NodeTransformsHaveTheirSizes) {
    const std::pair<const char*, int> cases[] = {{"matrix", 3}, {"translation", 2}, {"rotation", 3}, {"scale", 4}};
    for (const auto& [name, size] : cases) {
        json doc = triangleGltf();
        doc["nodes"][0][name] = std::vector<double>(std::size_t(size), 0.5);
        const std::string found = "found " + std::to_string(size);
        EXPECT_TRUE(gltfFailsWith(doc, std::string("nodes[0].") + name, {found.c_str()})) << name;
    }
}

TEST_F(ModelImportHardening, SchemaTypesAreChecked) {
    json name = triangleGltf();
    name["meshes"][0]["name"] = 42;
    EXPECT_TRUE(gltfFailsWith(name, "meshes[0].name", {"expected a string", "a number"}));

    json fraction = triangleGltf();
    fraction["nodes"][0]["mesh"] = 0.5;
    EXPECT_TRUE(gltfFailsWith(fraction, "nodes[0].mesh", {"expected an integer", "0.5"}));

    json scale = triangleGltf();
    scale["materials"][0]["normalTexture"] = {{"index", 0}, {"scale", "not a number"}};
    scale["textures"] = json::parse(R"([{}])");
    EXPECT_TRUE(gltfFailsWith(scale, "materials[0].normalTexture.scale", {"expected a number", "a string"}));

    // The clearcoat extension's textures: checked as the core's are.
    json coat = triangleGltf();
    coat["textures"] = json::parse(R"([{}])");
    coat["materials"][0]["extensions"]["KHR_materials_clearcoat"] = json::parse(R"({"clearcoatTexture": {"index": 3}})");
    EXPECT_TRUE(gltfFailsWith(coat, "materials[0].extensions.KHR_materials_clearcoat.clearcoatTexture.index", {"3"}));
    json coat_normal = triangleGltf();
    coat_normal["textures"] = json::parse(R"([{}])");
    coat_normal["materials"][0]["extensions"]["KHR_materials_clearcoat"] =
        json::parse(R"({"clearcoatNormalTexture": {"index": 0, "scale": "big"}})");
    EXPECT_TRUE(gltfFailsWith(coat_normal, "materials[0].extensions.KHR_materials_clearcoat.clearcoatNormalTexture.scale",
                              {"expected a number"}));

    json transform = triangleGltf();
    transform["textures"] = json::parse(R"([{}])");
    transform["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] =
        json::parse(R"({"index": 0, "extensions": {"KHR_texture_transform": {"offset": [0, "x"]}}})");
    EXPECT_TRUE(gltfFailsWith(
        transform, "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform.offset[1]",
        {"expected a number"}));

    json not_object = triangleGltf();
    not_object["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] =
        json::parse(R"({"index": 0, "extensions": {"KHR_texture_transform": 5}})");
    not_object["textures"] = json::parse(R"([{}])");
    EXPECT_TRUE(gltfFailsWith(not_object,
                              "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform",
                              {"expected an object"}));
}

TEST_F(ModelImportHardening, RequiredExtensionsMustBeImplemented) {
    json draco = triangleGltf();
    draco["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    draco["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    EXPECT_TRUE(gltfFailsWith(draco, "extensionsRequired[0]", {"KHR_draco_mesh_compression", "does not implement"}));

    json quantization = triangleGltf();
    quantization["extensionsRequired"] = {"KHR_materials_unlit", "KHR_mesh_quantization"};
    EXPECT_TRUE(gltfFailsWith(quantization, "extensionsRequired[1]", {"KHR_mesh_quantization"}));

    json used_only = triangleGltf();
    used_only["extensionsUsed"] = {"KHR_draco_mesh_compression", "KHR_materials_unlit", "EXT_meshopt_compression"};
    // Loads, with one line naming the unimplemented ones (and not the implemented one).
    EXPECT_TRUE(loadsWithOneWarning(used_only, "extensionsUsed: KHR_draco_mesh_compression, EXT_meshopt_compression: not implemented"));

    // Every material extension Speculum implements may be required.
    json required = triangleGltf();
    required["extensionsRequired"] = {"KHR_materials_unlit", "KHR_texture_transform", "KHR_materials_ior", "KHR_materials_specular",
                                      "KHR_materials_clearcoat", "KHR_materials_emissive_strength"};
    required["extensionsUsed"] = required["extensionsRequired"];
    EXPECT_TRUE(loadsWithNoWarning(required));
    json transmission = triangleGltf();
    transmission["extensionsRequired"] = {"KHR_materials_transmission"};
    EXPECT_TRUE(gltfFailsWith(transmission, "extensionsRequired[0]", {"KHR_materials_transmission", "does not implement"}));
}

TEST_F(ModelImportHardening, TextureCoordinateSetsPastOneDropTheTextureWithAWarning) {
    // TEXCOORD_0 and TEXCOORD_1 are read; a texture on another set (from the textureInfo or from
    // KHR_texture_transform's texCoord, which replaces it) is dropped, named by its key.
    for (const bool through_extension : {false, true}) {
        json doc = triangleGltf();
        doc["images"] = json::parse(R"([{"uri": "never_read.png"}])");
        doc["textures"] = json::parse(R"([{"source": 0}])");
        json info = {{"index", 0}};
        if (through_extension) info["extensions"] = {{"KHR_texture_transform", {{"texCoord", 2}}}};
        else info["texCoord"] = 2;
        doc["materials"][0]["emissiveTexture"] = info;
        Scene scene;
        EXPECT_TRUE(loadsWithOneWarning(writeGltf(doc), "materials[0].emissiveTexture.texCoord: TEXCOORD_2", &scene));
        EXPECT_TRUE(scene.textures.empty());
    }
}

TEST_F(ModelImportHardening, MaterialFactorsOutOfRangeAreRefused) {
    struct Case {
        const char* pointer;
        json value;
        const char* key;
    };
    const Case cases[] = {
        {"/materials/0/pbrMetallicRoughness/metallicFactor", -5, "materials[0].pbrMetallicRoughness.metallicFactor"},
        {"/materials/0/pbrMetallicRoughness/roughnessFactor", 7, "materials[0].pbrMetallicRoughness.roughnessFactor"},
        {"/materials/0/pbrMetallicRoughness/baseColorFactor/0", -1, "materials[0].pbrMetallicRoughness.baseColorFactor[0]"},
        {"/materials/0/pbrMetallicRoughness/baseColorFactor/1", 3e38, "materials[0].pbrMetallicRoughness.baseColorFactor[1]"},
        {"/materials/0/emissiveFactor", json::array({0, -1, 0}), "materials[0].emissiveFactor[1]"},
        {"/materials/0/emissiveFactor", json::array({0, 0, 1e38}), "materials[0].emissiveFactor[2]"},
    };
    for (const Case& c : cases) {
        json doc = triangleGltf();
        doc[json::json_pointer(c.pointer)] = c.value;
        EXPECT_TRUE(gltfFailsWith(doc, c.key, {"out of range"})) << c.pointer;
    }
}

// ---- vertex data ------------------------------------------------------------------------------

TEST_F(ModelImportHardening, NonFiniteVertexDataIsRefused) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(gltfFailsWith(triangleGltf(triangleBuffer(inf)), "meshes[0].primitives[0].attributes.POSITION",
                              {"accessor 0", "element 0", "not finite"}));
    EXPECT_TRUE(gltfFailsWith(triangleGltf(triangleBuffer(0, nan)), "meshes[0].primitives[0].attributes.NORMAL",
                              {"accessor 1", "not finite"}));
    EXPECT_TRUE(gltfFailsWith(triangleGltf(triangleBuffer(0, 0, -inf)),
                              "meshes[0].primitives[0].attributes.TEXCOORD_0", {"accessor 2", "not finite"}));
}

TEST_F(ModelImportHardening, StripsAndFansBecomeTriangleLists) {
    // Four and five vertices, no indices, no normals.
    std::vector<std::uint8_t> buffer;
    appendBytes<float>(buffer, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0});
    json doc = json::parse(R"({
      "asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 5}]}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}],
      "bufferViews": [{"buffer": 0, "byteLength": 60}]})");
    doc["buffers"] = {bufferJson(buffer)};
    Scene strip;
    importModel(writeGltf(doc), strip);
    // glTF 2.0 §3.7.2.1: triangle i of a strip is (i, i+1, i+2) for even i, (i+1, i, i+2) for odd.
    EXPECT_EQ(strip.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));

    doc["meshes"][0]["primitives"][0]["mode"] = 6;
    doc["accessors"][0]["count"] = 5;
    Scene fan;
    importModel(writeGltf(doc), fan);
    // Triangle i of a fan is (0, i+1, i+2).
    EXPECT_EQ(fan.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));

    doc["meshes"][0]["primitives"][0]["mode"] = 1;
    doc["accessors"][0]["count"] = 4;
    EXPECT_TRUE(gltfFailsWith(doc, "meshes[0].primitives[0]", {"mode 1 (LINES)", "draws no triangles"}));

    doc["meshes"][0]["primitives"][0]["mode"] = 4;
    EXPECT_TRUE(gltfFailsWith(doc, "meshes[0].primitives[0]", {"4 vertices", "whole triangles"}));
}

// ---- versions and file layout -----------------------------------------------------------------

TEST_F(ModelImportHardening, OnlyGltf2IsRead) {
    json v1 = triangleGltf();
    v1["asset"]["version"] = "1.0";
    EXPECT_TRUE(gltfFailsWith(v1, "asset.version", {"1.0", "only glTF 2.0"}));
    // glTF 1.0 keyed its objects by name.
    EXPECT_TRUE(failsWith(write("old.gltf", R"({"meshes": {"box": {}}})"), "", {"glTF 1.0"}));
}

TEST_F(ModelImportHardening, BadJsonIsReportedWithoutLibraryInternals) {
    const std::string path = write("broken.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},,\n}");
    EXPECT_TRUE(failsWith(path, "", {"invalid JSON", "line 2"}));
    Scene scene;
    try {
        importModel(path, scene);
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(failsWith(write("deep.gltf", std::string(100000, '[') + std::string(100000, ']')), "",
                          {"nested deeper than"}));
}

// nlohmann's callback parser rescanned "nodes" each time a node ended: 100,000 empty nodes took
// about a minute. The answer (success or an Error) comes in linear time.
TEST_F(ModelImportHardening, HundredThousandEmptyNodesAreDecidedQuickly) {
    json doc = triangleGltf();
    doc["nodes"] = json::array();
    for (int i = 0; i < 100000; ++i) doc["nodes"].push_back(json::object());
    doc["scenes"] = json::array({json{{"nodes", json::array({0})}}});
    const std::string path = writeGltf(doc, "many_nodes.gltf");
    const auto start = std::chrono::steady_clock::now();
    Scene scene;
    try {
        importModel(path, scene);
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), path) << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
    // And a duplicate key is still caught, by path.
    std::string text = doc.dump();
    text.replace(text.find("{\"nodes\":[0]}"), 12, "{\"nodes\":[0],\"nodes\":[0]}");
    EXPECT_TRUE(failsWith(write("dup.gltf", text), "scenes[0].nodes", {"duplicate key"}));
}

// Buffers naming one external file read it once each; their number and bytes are bounded.
TEST_F(ModelImportHardening, GltfBuffersAreBoundedAndSharedFilesWork) {
    const std::vector<std::uint8_t> bytes = triangleBuffer();
    write("tri.bin", bytes);
    json shared = triangleGltf();
    const json external = {{"byteLength", bytes.size()}, {"uri", "tri.bin"}};
    shared["buffers"] = json::array({external, external, external, external});
    for (int v = 0; v < 4; ++v) shared["bufferViews"][v]["buffer"] = v;
    Scene scene;
    ASSERT_NO_THROW(importModel(writeGltf(shared), scene));
    EXPECT_EQ(scene.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));

    json many = triangleGltf();
    for (int i = 0; i < 4096; ++i) many["buffers"].push_back(external);
    EXPECT_TRUE(gltfFailsWith(many, "buffers", {"4,097 buffers", "at most 4,096"}));

    json big = triangleGltf();
    const json huge = {{"byteLength", std::uint64_t(3) << 29}, {"uri", "tri.bin"}};  // 1.5 GiB each
    big["buffers"] = json::array({huge, huge});
    EXPECT_TRUE(gltfFailsWith(big, "buffers[1].byteLength", {"more than 2,147,483,648 bytes"}));
}

// readFileBytes reads a regular file straight into one buffer of its size: every byte, no more,
// the limit still exact; files of unknown size (/proc) still read in chunks.
TEST_F(ModelImportHardening, FilesAreReadWholeAndExactly) {
    std::string pattern(3u << 20 | 7, '\0');
    for (std::size_t i = 0; i < pattern.size(); ++i) pattern[i] = char(i * 131 % 251);
    const std::string path = write("pattern.bin", pattern);
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    ASSERT_EQ(bytes.size(), pattern.size());
    EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), pattern.begin(),
                           [](std::uint8_t a, char b) { return a == std::uint8_t(b); }));
    EXPECT_EQ(readFileBytes(path, pattern.size()).size(), pattern.size());
    EXPECT_THROW(readFileBytes(path, pattern.size() - 1), Error);
    EXPECT_TRUE(readFileBytes(write("empty.bin", std::string())).empty());
    EXPECT_NE(readFileText("/proc/self/status").find("Name:"), std::string::npos);
}

TEST_F(ModelImportHardening, GlbHeaderIsCheckedAgainstTheFile) {
    const std::vector<std::uint8_t> box = readBytes(std::string(SPECULUM_ASSET_DIR) + "/models/Box.glb");
    ASSERT_GT(box.size(), 100u);
    const std::vector<std::uint8_t> half(box.begin(), box.begin() + std::ptrdiff_t(box.size() / 2));
    const std::string said = "header says " + gltf::withThousands(box.size());
    EXPECT_TRUE(failsWith(write("half.glb", half), "GLB header",
                          {("file is " + gltf::withThousands(half.size()) + " bytes").c_str(), said.c_str(), "truncated"}));
    EXPECT_TRUE(failsWith(write("text.glb", triangleGltf().dump()), "GLB header", {"JSON text", ".gltf"}));
    EXPECT_TRUE(failsWith(write("short.glb", std::string("glTF")), "GLB header", {"4 bytes", "truncated"}));

    std::vector<std::uint8_t> magic = box;
    magic[0] = 'X';
    EXPECT_TRUE(failsWith(write("magic.glb", magic), "GLB header", {"\"glTF\""}));
    std::vector<std::uint8_t> version = box;
    version[4] = 1;
    EXPECT_TRUE(failsWith(write("version.glb", version), "GLB header", {"version 1", "only glTF 2.0"}));
    std::vector<std::uint8_t> json_chunk = box;
    json_chunk[15] = 0x7f;  // the JSON chunk's length, far past the end
    EXPECT_TRUE(failsWith(write("chunk.glb", json_chunk), "GLB header", {"JSON chunk claims", "truncated"}));
}

// ---- images -----------------------------------------------------------------------------------

class ModelImportImages : public ModelImportHardening {
  protected:
    // The triangle with a base-colour texture read from `uri`.
    json texturedGltf(const std::string& uri) const {
        json doc = triangleGltf();
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
        doc["textures"] = json::parse(R"([{"source": 0}])");
        doc["images"] = {{{"uri", uri}}};
        return doc;
    }
};

TEST_F(ModelImportImages, UndecodableImagesAreDroppedWithAWarningNamingThem) {
    write("garbage.png", std::string("this is not an image at all"));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("garbage.png"), "images[0]: 'garbage.png': is not a PNG or JPEG image"));

    const std::vector<std::uint8_t> png =
        readBytes(std::string(SPECULUM_ASSET_DIR) + "/models/Suzanne/Suzanne_BaseColor.png");
    ASSERT_GT(png.size(), 1000u);
    // Cut inside its IDAT chunk (PNG §5.3: length, type, data, CRC), whose length and place are
    // read from the file here.
    const auto idat = std::search(png.begin(), png.end(), std::begin("IDAT"), std::end("IDAT") - 1);
    ASSERT_NE(idat, png.end());
    const auto chunk = std::size_t(idat - png.begin()) - 4;
    const std::uint32_t length = std::uint32_t(png[chunk]) << 24 | std::uint32_t(png[chunk + 1]) << 16 |
                                 std::uint32_t(png[chunk + 2]) << 8 | png[chunk + 3];
    ASSERT_GT(chunk + 8 + length, 1000u);
    write("cut.png", std::vector<std::uint8_t>(png.begin(), png.begin() + 1000));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("cut.png"),
                                    "images[0]: 'cut.png': truncated PNG image: its IDAT chunk at byte " +
                                        std::to_string(chunk) + " claims " + std::to_string(length) +
                                        " bytes of data, but only " + std::to_string(1000 - chunk - 8) + " follow"));
    // Cut after its pixel data, within the CRC: stb_image decodes no further, so it still fails.
    write("cut_crc.png", std::vector<std::uint8_t>(png.begin(), png.begin() + std::ptrdiff_t(chunk + 8 + length)));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("cut_crc.png"),
                                    "images[0]: 'cut_crc.png': corrupt or truncated PNG image"));

    // The whole file, its IDAT chunk claiming 2^30 - 1 bytes (the fuzzer's find: stb_image sized
    // its buffer by the claim, up to 2 GiB, before reading the data).
    std::vector<std::uint8_t> claims = png;
    for (std::size_t i = 0; i < 4; ++i) claims[chunk + i] = i == 0 ? 0x3f : 0xff;
    write("claims.png", claims);
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("claims.png"),
                                    "images[0]: 'claims.png': truncated PNG image: its IDAT chunk at byte " +
                                        std::to_string(chunk) + " claims 1073741823 bytes of data, but only " +
                                        std::to_string(png.size() - chunk - 8) + " follow"));
}

// Other viewers draw a model whose texture file is missing with its factors, and so does Speculum:
// one warning naming the file and the image, on stderr by default.
TEST_F(ModelImportImages, MissingImageLoadsWithOneWarning) {
    json doc = texturedGltf("missing.png");
    doc["images"].push_back({{"uri", "missing.png"}});  // a second image of the same file
    doc["textures"].push_back({{"source", 1}});
    doc["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 1}};
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {0.25, 0.5, 0.75, 1};
    const std::string path = writeGltf(doc);
    Scene scene;
    std::vector<std::string> warnings;
    const auto parts = importModel(path, scene, [&](const std::string& w) { warnings.push_back(w); });
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].material.base_color_texture, -1);
    EXPECT_EQ(parts[0].material.metallic_roughness_texture, -1);
    EXPECT_EQ(parts[0].material.color, glm::vec3(0.25f, 0.5f, 0.75f));
    EXPECT_TRUE(scene.textures.empty());
    ASSERT_EQ(warnings.size(), 2u);  // one per image, each named
    EXPECT_EQ(warnings[0], path + ": images[0].uri: 'missing.png': file not found or unreadable (texture dropped, "
                                  "the material's factors are used)");
    EXPECT_NE(warnings[1].find("images[1].uri: 'missing.png'"), std::string::npos) << warnings[1];

    // The default: each warning on its own line of stderr.
    testing::internal::CaptureStderr();
    Scene quiet;
    importModel(path, quiet);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, "speculum: warning: " + warnings[0] + "\nspeculum: warning: " + warnings[1] + "\n");
}

// A PNG signature and an IHDR chunk claiming `width` x `height` RGBA pixels, and no pixel data:
// what a decoder allocates is decided by the header alone.
std::vector<std::uint8_t> pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    for (std::uint32_t side : {width, height})
        for (int shift = 24; shift >= 0; shift -= 8) png.push_back(std::uint8_t(side >> shift));
    png.insert(png.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});
    return png;
}

TEST_F(ModelImportImages, HugeImagesAreDroppedBeforeDecoding) {
    write("huge.png", pngHeaderOnly(20000, 20000));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("huge.png"), "images[0]: 'huge.png': is 20000x20000, larger than the limit of 16384 pixels a side"));
}

// A tiny uncompressed 24-bit TGA (an OBJ's texture may be a TGA, a glTF's may not): one texel.
std::string oneTexelTga(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::string tga(18, '\0');
    tga[2] = 2;    // uncompressed true colour
    tga[12] = 1;   // width
    tga[14] = 1;   // height
    tga[16] = 24;  // bits per pixel
    tga += {char(b), char(g), char(r)};
    return tga;
}

// A model's decoded textures are bounded together (gltf::kMaxTextureBytes, 2^30 bytes of RGBA):
// an image whose header alone would take the model past the bound is dropped before stb_image
// allocates anything, with the model's other textures kept.
TEST_F(ModelImportImages, AnImagePastTheModelsTextureBudgetIsDroppedBeforeDecoding) {
    // 16384 x 16384 x 4 bytes is the whole budget: alone, the header gets as far as stb_image,
    // which finds no pixel data.
    write("whole_budget.png", pngHeaderOnly(16384, 16384));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("whole_budget.png"),
                                    "images[0]: 'whole_budget.png': corrupt or truncated PNG image"));
    // After one decoded texel (4 bytes) it no longer fits.
    writePng(Image{1, 1, {10, 20, 30, 255}}, (dir_ / "texel.png").string());
    json doc = texturedGltf("texel.png");
    doc["images"].push_back({{"uri", "whole_budget.png"}});
    doc["textures"].push_back({{"source", 1}});
    doc["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 1}};
    Scene scene;
    const std::string path = writeGltf(doc);
    EXPECT_TRUE(loadsWithOneWarning(path,
                                    "images[1]: 'whole_budget.png': the model's textures need more than "
                                    "1,073,741,824 bytes decoded, the most Speculum loads (texture dropped",
                                    &scene));
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].rgba, (std::vector<std::uint8_t>{10, 20, 30, 255}));

    // An OBJ's textures share one budget the same way: alone the header reaches stb_image, after
    // another material's texel it is refused.
    write("texel.tga", oneTexelTga(255, 0, 0));
    write("alone.mtl", "newmtl big\nKd 1 1 1\nmap_Kd whole_budget.png\n");
    write("both.mtl", "newmtl small\nKd 1 1 1\nmap_Kd texel.tga\nnewmtl big\nKd 1 1 1\nmap_Kd whole_budget.png\n");
    const std::string faces = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl small\nf 1 2 3\nusemtl big\nf 1 3 2\n";
    const std::string big = (dir_ / "whole_budget.png").string();
    EXPECT_TRUE(loadsWithOneWarning(write("alone.obj", "mtllib alone.mtl\n" + faces),
                                    "material 'big': texture " + big + ": corrupt or truncated PNG image"));
    Scene obj_scene;
    EXPECT_TRUE(loadsWithOneWarning(write("both.obj", "mtllib both.mtl\n" + faces),
                                    "material 'big': texture " + big +
                                        ": the model's textures need more than 1,073,741,824 bytes decoded",
                                    &obj_scene));
    ASSERT_EQ(obj_scene.textures.size(), 1u);
    EXPECT_EQ(obj_scene.textures[0].rgba, (std::vector<std::uint8_t>{255, 0, 0, 255}));
}

// An image used with two samplers is held twice (one texture object each), and counts twice:
// 64 samplers of one 2048² image (16 MiB each) are the whole budget, and the 65th texture is
// dropped with one warning, however many materials use it.
TEST_F(ModelImportImages, EachSamplerCopyOfAnImageCountsAgainstTheModelsTextureBudget) {
    constexpr int kSide = 2048;
    constexpr std::size_t kCopies = gltf::kMaxTextureBytes / (std::size_t(kSide) * kSide * 4);
    static_assert(kCopies == 64);
    Image grey{kSide, kSide, std::vector<std::uint8_t>(std::size_t(kSide) * kSide * 4, 128)};
    writePng(grey, (dir_ / "grey.png").string());

    json doc = triangleGltf();
    doc["images"] = {{{"uri", "grey.png"}}};
    // Distinct samplers (glTF 2.0 §5.26's codes): 3 x 3 wraps, 2 magnification and 6 minification
    // filters give 108 that Speculum tells apart.
    json samplers = json::array(), textures = json::array(), materials = json::array();
    json primitives = json::array();
    const json primitive = doc["meshes"][0]["primitives"][0];
    for (int wrap_s : {33071, 33648, 10497})
        for (int wrap_t : {33071, 33648, 10497})
            for (int mag : {9728, 9729})
                for (int min : {9728, 9729, 9984, 9985, 9986, 9987})
                    samplers.push_back({{"wrapS", wrap_s}, {"wrapT", wrap_t}, {"magFilter", mag}, {"minFilter", min}});
    for (std::size_t i = 0; i <= kCopies; ++i) {
        textures.push_back({{"source", 0}, {"sampler", i}});
        materials.push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", i}}}}}});
        json p = primitive;
        p["material"] = i;
        primitives.push_back(p);
    }
    json again = primitive;  // the last texture a second time, by another material
    again["material"] = kCopies + 1;
    primitives.push_back(again);
    materials.push_back(materials.back());
    doc["samplers"] = samplers;
    doc["textures"] = textures;
    doc["materials"] = materials;
    doc["meshes"][0]["primitives"] = primitives;

    Scene scene;
    std::vector<std::string> warnings;
    const std::string path = writeGltf(doc);
    const auto parts = importModel(path, scene, [&](const std::string& w) { warnings.push_back(w); });
    ASSERT_EQ(parts.size(), kCopies + 2);
    EXPECT_EQ(scene.textures.size(), kCopies);
    for (std::size_t i = 0; i < kCopies; ++i) EXPECT_EQ(parts[i].material.base_color_texture, int(i)) << i;
    EXPECT_EQ(parts[kCopies].material.base_color_texture, -1);
    EXPECT_EQ(parts[kCopies + 1].material.base_color_texture, -1);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], path + ": textures[64]: the model's textures need more than 1,073,741,824 bytes decoded, "
                                  "the most Speculum loads (texture dropped, the material's factors are used)");
}

// A model's textures go through the decoder cube faces do, with the formats each file type allows
// (glTF 2.0 §3.8.1: PNG or JPEG) and its own bound: the model's textures together, not 64 Mpixel
// an image.
TEST_F(ModelImportImages, EachModelFormatTakesItsOwnImageFormats) {
    // A one-texel TGA, which an OBJ may use (ModelImportHardening.ObjTexturePathsWithWindowsSeparatorsResolve)
    // and a glTF may not.
    write("texel.tga", oneTexelTga(255, 0, 0));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("texel.tga"),
                                    "images[0]: 'texel.tga': is a TGA image; glTF images must be PNG or JPEG "
                                    "(texture dropped"));
    // A GIF reaches neither: stb_image's GIF loader is never given a model's file.
    write("texel.gif", std::string("GIF89a\x01\0\x01\0\0\0\0;", 13));
    write("gif.mtl", "newmtl gif\nKd 1 1 1\nmap_Kd texel.gif\n");
    const std::string obj = write("gif.obj", "mtllib gif.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl gif\nf 1 2 3\n");
    EXPECT_TRUE(loadsWithOneWarning(obj, "material 'gif': texture " + (dir_ / "texel.gif").string() +
                                             ": is a GIF image; OBJ textures must be PNG, JPEG, BMP or TGA"));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("texel.gif"), "images[0]: 'texel.gif': is a GIF image; glTF"));

    // 9000 x 8000 (72 Mpixel, 288 MB decoded): over a cube face's bound, within a model's 1 GiB, so
    // this PNG, its header and no pixel data, gets as far as stb_image, which finds no data.
    write("wide.png", pngHeaderOnly(9000, 8000));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("wide.png"), "images[0]: 'wide.png': corrupt or truncated PNG image"));
    try {
        readImage((dir_ / "wide.png").string());
        ADD_FAILURE() << "a 72 Mpixel cube face was read";
    } catch (const Error& e) {
        EXPECT_EQ(e.reason(), "is 9000x8000, more than the limit of 64 Mpixel for an image");
    }
}

// stb_image decodes the missing end of a JPEG, BMP or TGA as zeros: a texture cut short loads as
// a silently wrong image unless it is refused first.
TEST_F(ModelImportImages, TruncatedImagesAreDroppedNotDecodedAsZeros) {
    // 64 x 64 texels of noise, encoded by stb_image_write (independent of the decoder).
    std::vector<std::uint8_t> rgba(64 * 64 * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = std::uint8_t((i * 2654435761u) >> 24);
    const auto encode = [&](auto writer) {
        std::vector<std::uint8_t> out;
        writer(+[](void* context, void* data, int size) {
            auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
            bytes->insert(bytes->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
        }, &out);
        return out;
    };
    const std::vector<std::uint8_t> jpg =
        encode([&](stbi_write_func* f, void* c) { stbi_write_jpg_to_func(f, c, 64, 64, 4, rgba.data(), 90); });
    ASSERT_GT(jpg.size(), 2000u);
    write("whole.jpg", jpg);
    EXPECT_TRUE(loadsWithNoWarning(texturedGltf("whole.jpg")));
    // Cut in half: stb_image notices this one itself, but says only "expected marker".
    write("cut.jpg", std::vector<std::uint8_t>(jpg.begin(), jpg.begin() + std::ptrdiff_t(jpg.size() / 2)));
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("cut.jpg"),
                                    "images[0]: 'cut.jpg': truncated JPEG image: no end-of-image marker after the last scan"));

    // Its frame header (ITU T.81 §B.2.2: SOF0, length, precision, height, width) made to claim
    // 8192 x 8192, within the bound on a side, over the same few kilobytes: each of the 2^20
    // 8 x 8 blocks needs at least a bit, 131072 bytes in all. stb_image decoded it without a word,
    // zeros past the data, in 1.7 s and 256 MiB.
    std::vector<std::uint8_t> claims = jpg;
    std::size_t frame = 0;
    while (frame + 9 < claims.size() && !(claims[frame] == 0xff && claims[frame + 1] == 0xc0)) ++frame;
    ASSERT_LT(frame + 9, claims.size()) << "no baseline frame header";
    for (std::size_t at : {frame + 5, frame + 7}) claims[at] = 0x20, claims[at + 1] = 0x00;
    write("claims.jpg", claims);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(loadsWithOneWarning(texturedGltf("claims.jpg"),
                                    "images[0]: 'claims.jpg': truncated JPEG image: " +
                                        std::to_string(claims.size()) +
                                        " bytes, a 8192x8192 image needs at least 131072"));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));

    // An OBJ's texture may be a BMP: one cut inside its rows (54 bytes of headers, then 64 rows
    // of 64 x 3 bytes), which stb_image decoded without a word.
    const std::vector<std::uint8_t> bmp =
        encode([&](stbi_write_func* f, void* c) { stbi_write_bmp_to_func(f, c, 64, 64, 3, rgba.data()); });
    ASSERT_EQ(bmp.size(), 54u + 64u * 64u * 3u);
    write("cut.bmp", std::vector<std::uint8_t>(bmp.begin(), bmp.begin() + 1000));
    write("cut.mtl", "newmtl cut\nKd 1 1 1\nmap_Kd cut.bmp\n");
    const std::string obj = write("cut.obj", "mtllib cut.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl cut\nf 1 2 3\n");
    EXPECT_TRUE(loadsWithOneWarning(obj, "material 'cut': texture " + (dir_ / "cut.bmp").string() +
                                             ": truncated BMP image: 1000 bytes, a 64x64 image needs at least " +
                                             std::to_string(bmp.size())));
}

// ---- OBJ --------------------------------------------------------------------------------------

TEST_F(ModelImportHardening, HugeObjFaceIsRefusedQuickly) {
    std::string obj;
    const int n = 100000;
    for (int i = 0; i < n; ++i) obj += "v " + std::to_string(std::cos(i * 1e-4)) + " " + std::to_string(std::sin(i * 1e-4)) + " 0\n";
    obj += "f";
    for (int i = 1; i <= n; ++i) obj += " " + std::to_string(i);
    obj += "\n";
    const auto start = std::chrono::steady_clock::now();
    const std::string line = "line " + std::to_string(n + 1);
    EXPECT_TRUE(failsWith(write("huge_face.obj", obj), line, {"100,000 vertices", "at most"}));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(ModelImportHardening, ObjReferencesMustExist) {
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_TRUE(failsWith(write("uv.obj", v + "vt 0 0\nf 1/1 2/2 3/1\n"), "line 5", {"texture coordinate 2", "does not exist"}));
    EXPECT_TRUE(failsWith(write("vn.obj", v + "vn 0 0 1\nf 1//1 2//1 3//7\n"), "line 5", {"normal 7", "does not exist"}));
    EXPECT_TRUE(failsWith(write("v.obj", v + "f 1 2 4\n"), "line 4", {"vertex 4", "does not exist"}));
    EXPECT_TRUE(failsWith(write("rel.obj", v + "f -1 -2 -4\n"), "line 4", {"vertex -4", "does not exist"}));
    EXPECT_TRUE(failsWith(write("zero.obj", v + "f 0 1 2\n"), "line 4", {"start at 1"}));
    // Past long's range either way (the fuzzer's find: −LONG_MIN overflowed).
    EXPECT_TRUE(failsWith(write("long.obj", v + "f -1 -2 -" + std::string(60, '6') + "\n"), "line 4", {"does not exist"}));
    EXPECT_TRUE(failsWith(write("longer.obj", v + "f 1 2 " + std::string(60, '6') + "\n"), "line 4", {"does not exist"}));
}

// Each mtllib line read and appended its library again: 100,000 lines naming one 1 MiB file
// read 100 GiB. A library is read once, and the lines and bytes are bounded.
TEST_F(ModelImportHardening, ObjMaterialLibrariesAreReadOnceAndBounded) {
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
    write("red.mtl", "newmtl red\nKd 1 0 0\n");
    std::string repeated;
    for (int i = 0; i < 64; ++i) repeated += "mtllib red.mtl\n";
    Scene scene;
    EXPECT_NO_THROW(importModel(write("repeated.obj", repeated + triangle), scene));
    // The 65th line (line 66 here) is refused, even naming the same file.
    EXPECT_TRUE(failsWith(write("too_many.obj", "# lines\n" + repeated + "mtllib red.mtl\n" + triangle), "line 66",
                          {"more than 64 mtllib lines"}));
    // The libraries together hold at most 64 MiB: two of 40 MiB do not fit.
    const std::string padding(40u << 20, '#');
    write("big1.mtl", "newmtl red\nKd 1 0 0\n" + padding);
    write("big2.mtl", padding);
    EXPECT_TRUE(failsWith(write("big.obj", "mtllib big1.mtl\nmtllib big2.mtl\n" + triangle), "line 2",
                          {"big2.mtl", "64 MiB"}));
}

TEST_F(ModelImportHardening, ObjNonFiniteNumbersAreRefused) {
    EXPECT_TRUE(failsWith(write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "line 2", {"v", "'nan'", "not a finite"}));
    EXPECT_TRUE(failsWith(write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1e999\nf 1//1 2//1 3//1\n"), "line 4",
                          {"vn", "1e999"}));
    EXPECT_TRUE(failsWith(write("vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt inf 0\nf 1/1 2/1 3/1\n"), "line 4", {"vt", "inf"}));
}

TEST_F(ModelImportHardening, ManyLargeObjPolygonsAreRefusedQuickly) {
    // 100 faces of 1024 vertices: each allowed, together too slow to triangulate.
    std::string obj;
    const int n = 1024;
    for (int i = 0; i < n; ++i) obj += "v " + std::to_string(std::cos(i * 6.283 / n)) + " " + std::to_string(std::sin(i * 6.283 / n)) + " 0\n";
    std::string face = "f";
    for (int i = 1; i <= n; ++i) face += " " + std::to_string(i);
    for (int f = 0; f < 100; ++f) obj += face + "\n";
    const auto start = std::chrono::steady_clock::now();
    // 2^26 / 1024^2 = 64 faces fit; the 65th, on line n + 65, does not.
    EXPECT_TRUE(failsWith(write("many_faces.obj", obj), "line " + std::to_string(n + 65), {"too many to triangulate"}));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(ModelImportHardening, ObjMaterialFactorsOutOfRangeAreRefused) {
    write("bad.mtl", "newmtl paint\nKd -1 0.5 0.5\n");
    EXPECT_TRUE(failsWith(write("kd.obj", "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl paint\nf 1 2 3\n"),
                          "material 'paint'", {"Kd", "-1"}));
    write("rough.mtl", "newmtl paint\nKd 1 1 1\nPr 7\n");
    EXPECT_TRUE(failsWith(write("pr.obj", "mtllib rough.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl paint\nf 1 2 3\n"),
                          "material 'paint'", {"Pr", "out of range"}));
}

// ---- primitive modes, sparse accessors and lenient loading (issue 13) -------------------------

// A glTF drawing `positions` (x, y, z each) in `mode`, indexed by unsigned shorts when `indices`
// is not empty.
json primitiveGltf(const std::vector<float>& positions, const std::vector<std::uint16_t>& indices, int mode) {
    std::vector<std::uint8_t> buffer;
    for (float p : positions) appendBytes<float>(buffer, {p});
    const std::size_t position_bytes = buffer.size();
    for (std::uint16_t i : indices) appendBytes<std::uint16_t>(buffer, {i});
    json doc = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}]})");
    json primitive = {{"attributes", {{"POSITION", 0}}}, {"mode", mode}};
    doc["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size() / 3}, {"type", "VEC3"}}};
    doc["bufferViews"] = {{{"buffer", 0}, {"byteLength", position_bytes}}};
    if (!indices.empty()) {
        primitive["indices"] = 1;
        doc["accessors"].push_back({{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}});
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", position_bytes}, {"byteLength", 2 * indices.size()}});
    }
    doc["meshes"] = {{{"primitives", {primitive}}}};
    doc["buffers"] = {bufferJson(buffer)};
    return doc;
}

using Triangle = std::array<glm::vec3, 3>;

// A mesh's triangles by position, each turned (not mirrored: the winding is kept) to start at its
// smallest corner, sorted: two meshes drawing the same triangles the same way compare equal.
std::vector<Triangle> trianglesOf(const Mesh& mesh) {
    auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    };
    std::vector<Triangle> out;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        Triangle t = {mesh.vertices[mesh.indices[i]].position, mesh.vertices[mesh.indices[i + 1]].position,
                      mesh.vertices[mesh.indices[i + 2]].position};
        std::rotate(t.begin(), std::min_element(t.begin(), t.end(), less), t.end());
        out.push_back(t);
    }
    std::sort(out.begin(), out.end(), [&](const Triangle& a, const Triangle& b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
    });
    return out;
}

std::vector<Triangle> importTriangles(const std::string& path) {
    Scene scene;
    importModel(path, scene);
    std::vector<Triangle> all;
    for (const Mesh& mesh : scene.meshes)
        for (const Triangle& t : trianglesOf(mesh)) all.push_back(t);
    return all;
}

// glTF 2.0 §3.7.2.1: a strip and a fan draw the triangles of the list written out by hand, with
// the same winding (every triangle here faces +z: counter-clockwise seen from +z).
TEST_F(ModelImportHardening, StripsAndFansDrawTheTrianglesOfTheEquivalentList) {
    auto facesPlusZ = [](const std::vector<Triangle>& triangles) {
        for (const Triangle& t : triangles)
            if (glm::cross(t[1] - t[0], t[2] - t[0]).z <= 0.0f) return false;
        return !triangles.empty();
    };
    // A ribbon of three quads, top and bottom corners alternating.
    const std::vector<float> ribbon = {0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0, 2, 1, 0, 2, 0, 0, 3, 1, 0, 3, 0, 0};
    const std::vector<Triangle> strip = importTriangles(writeGltf(primitiveGltf(ribbon, {}, 5), "strip.gltf"));
    const std::vector<float> ribbon_list = {0, 1, 0, 0, 0, 0, 1, 1, 0,  1, 1, 0, 0, 0, 0, 1, 0, 0,
                                            1, 1, 0, 1, 0, 0, 2, 1, 0,  2, 1, 0, 1, 0, 0, 2, 0, 0,
                                            2, 1, 0, 2, 0, 0, 3, 1, 0,  3, 1, 0, 2, 0, 0, 3, 0, 0};
    const std::vector<Triangle> list = importTriangles(writeGltf(primitiveGltf(ribbon_list, {}, 4), "list.gltf"));
    ASSERT_EQ(strip.size(), 6u);
    EXPECT_EQ(strip, list);
    EXPECT_TRUE(facesPlusZ(strip));

    // Indexed: two ribbons in one strip, joined by repeated indices (a restart); the four
    // degenerate triangles between them are dropped.
    const std::vector<float> two = {0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0, 5, 1, 0, 5, 0, 0, 6, 1, 0, 6, 0, 0};
    const std::vector<Triangle> restarted =
        importTriangles(writeGltf(primitiveGltf(two, {0, 1, 2, 3, 3, 4, 4, 5, 6, 7}, 5), "restart.gltf"));
    const std::vector<Triangle> two_list =
        importTriangles(writeGltf(primitiveGltf(two, {0, 1, 2, 2, 1, 3, 4, 5, 6, 6, 5, 7}, 4), "two_list.gltf"));
    ASSERT_EQ(restarted.size(), 4u);
    EXPECT_EQ(restarted, two_list);
    EXPECT_TRUE(facesPlusZ(restarted));

    // A fan: the centre and five points counter-clockwise on a circle, non-indexed and indexed.
    std::vector<float> fan = {0, 0, 0}, fan_list;
    for (int k = 0; k < 5; ++k) fan.insert(fan.end(), {std::cos(k * 1.0f), std::sin(k * 1.0f), 0.0f});
    for (int k = 0; k < 4; ++k)
        fan_list.insert(fan_list.end(), {0, 0, 0, std::cos(k * 1.0f), std::sin(k * 1.0f), 0,
                                         std::cos(k + 1.0f), std::sin(k + 1.0f), 0});
    const std::vector<Triangle> fan_triangles = importTriangles(writeGltf(primitiveGltf(fan, {}, 6), "fan.gltf"));
    const std::vector<Triangle> indexed_fan =
        importTriangles(writeGltf(primitiveGltf(fan, {0, 1, 2, 3, 4, 5}, 6), "indexed_fan.gltf"));
    const std::vector<Triangle> fan_list_triangles = importTriangles(writeGltf(primitiveGltf(fan_list, {}, 4), "fl.gltf"));
    ASSERT_EQ(fan_triangles.size(), 4u);
    EXPECT_EQ(fan_triangles, fan_list_triangles);
    EXPECT_EQ(indexed_fan, fan_list_triangles);
    EXPECT_TRUE(facesPlusZ(fan_triangles));
}

// Points and lines beside triangles are skipped with a warning naming the mesh and primitive.
TEST_F(ModelImportHardening, LinesBesideTrianglesAreSkippedWithAWarning) {
    json doc = triangleGltf();
    doc["meshes"][0]["name"] = "wire";
    doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 3}});
    Scene scene;
    EXPECT_TRUE(loadsWithOneWarning(writeGltf(doc), "meshes[0].primitives[1]: mode 3 (LINE_STRIP) draws no "
                                                    "triangles; mesh 'wire' primitive 1 is not drawn", &scene));
    EXPECT_EQ(scene.meshes.size(), 1u);
}

// glTF-Asset-Generator's Mesh_PrimitiveMode set (Debian's assimp-testmodels): the strips, fans
// and lists, indexed or not, all draw the same quad facing +z; points and lines are refused.
TEST(ModelImportAssets, GltfAssetGeneratorPrimitiveModes) {
    const fs::path dir = "/usr/share/assimp/models/glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode";
    if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " is missing (Debian package assimp-testmodels)";
    auto file = [&](int n) { return (dir / ("Mesh_PrimitiveMode_" + std::string(n < 10 ? "0" : "") + std::to_string(n) + ".gltf")).string(); };
    for (int n : {4, 5, 6, 11, 12, 13, 14, 15}) {
        Scene scene;
        ASSERT_NO_THROW(importModel(file(n), scene)) << file(n);
        ASSERT_EQ(scene.meshes.size(), 1u) << file(n);
        const Mesh& mesh = scene.meshes[0];
        glm::vec3 area(0.0f);  // twice the area, as a vector along the normal
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            const glm::vec3 a = mesh.vertices[mesh.indices[i]].position;
            area += glm::cross(mesh.vertices[mesh.indices[i + 1]].position - a, mesh.vertices[mesh.indices[i + 2]].position - a);
        }
        EXPECT_EQ(mesh.indices.size(), 6u) << file(n);
        EXPECT_NEAR(area.x, 0.0f, 1e-5f) << file(n);
        EXPECT_NEAR(area.y, 0.0f, 1e-5f) << file(n);
        EXPECT_NEAR(area.z, 2.0f, 1e-5f) << file(n);  // the unit quad, counter-clockwise seen from +z
    }
    for (int n : {0, 1, 2, 3, 7, 8, 9, 10}) {
        Scene scene;
        EXPECT_THROW(importModel(file(n), scene), Error) << file(n);
    }
}

// §3.6.2.3: a sparse accessor replaces the elements it names, on a bufferView's data or on zeros.
TEST_F(ModelImportHardening, SparseAccessorsMoveTheVerticesTheyName) {
    std::vector<std::uint8_t> buffer = triangleBuffer();  // 104 bytes
    appendBytes<std::uint16_t>(buffer, {1, 0});                 // the sparse index (and padding): 104-107
    appendBytes<float>(buffer, {5, 6, 7});                      // its value: 108-119
    json doc = triangleGltf(buffer);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 104}, {"byteLength", 2}});
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 108}, {"byteLength", 12}});
    doc["accessors"][0]["sparse"] = {{"count", 1},
                                     {"indices", {{"bufferView", 4}, {"componentType", 5123}}},
                                     {"values", {{"bufferView", 5}}}};
    Scene scene;
    importModel(writeGltf(doc), scene);
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].vertices[0].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(scene.meshes[0].vertices[1].position, glm::vec3(5, 6, 7));
    EXPECT_EQ(scene.meshes[0].vertices[2].position, glm::vec3(0, 1, 0));

    // Without a bufferView the others are zeros.
    json zeros = doc;
    zeros["accessors"][0].erase("bufferView");
    Scene z;
    importModel(writeGltf(zeros), z);
    EXPECT_EQ(z.meshes[0].vertices[1].position, glm::vec3(5, 6, 7));
    EXPECT_EQ(z.meshes[0].vertices[2].position, glm::vec3(0, 0, 0));

    // The fuzz seed, a strip: sparse positions on zeros, and sparse indices swapping [0, 1, 2]'s
    // last two.
    Scene seed;
    importModel(std::string(SPECULUM_ASSET_DIR) + "/../tests/fuzz/corpus/gltf/sparse-strip.gltf", seed);
    ASSERT_EQ(seed.meshes.size(), 1u);
    EXPECT_EQ(seed.meshes[0].indices, (std::vector<std::uint32_t>{0, 2, 1}));
    EXPECT_EQ(seed.meshes[0].vertices[0].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(seed.meshes[0].vertices[1].position, glm::vec3(5, 6, 7));
    EXPECT_EQ(seed.meshes[0].vertices[2].position, glm::vec3(0, 1, 0));

    // tinygltf refuses indices without a bufferView, sparse or not: a clear error here.
    json index_zeros = doc;
    index_zeros["accessors"][3].erase("bufferView");
    index_zeros["accessors"][3]["sparse"] = {{"count", 1},
                                             {"indices", {{"bufferView", 4}, {"componentType", 5123}}},
                                             {"values", {{"bufferView", 4}}}};
    EXPECT_TRUE(gltfFailsWith(index_zeros, "meshes[0].primitives[0].indices", {"accessor 3 has no bufferView"}));

    // A sparse index past the accessor's end, too many values, values outside their view.
    std::vector<std::uint8_t> far = buffer;
    far[104] = 3;
    json past = doc;
    past["buffers"] = {bufferJson(far)};
    EXPECT_TRUE(gltfFailsWith(past, "accessors[0].sparse.indices", {"element 0", "index 3 is out of range", "3 elements"}));
    json many = doc;
    many["accessors"][0]["sparse"]["count"] = 4;
    EXPECT_TRUE(gltfFailsWith(many, "accessors[0].sparse.count", {"out of range"}));
    json outside = doc;
    outside["accessors"][0]["sparse"]["values"]["byteOffset"] = 4;
    EXPECT_TRUE(gltfFailsWith(outside, "accessors[0].sparse.values", {"need 16 bytes", "bufferView 5 has 12"}));
}

// An .mtl written on Windows names its textures with backslashes; they resolve as '/'.
TEST_F(ModelImportHardening, ObjTexturePathsWithWindowsSeparatorsResolve) {
    fs::create_directories(dir_ / "textures");
    write("textures/a.tga", oneTexelTga(255, 0, 0));
    write("b.tga", oneTexelTga(0, 255, 0));
    write("win.mtl", "newmtl a\nKd 1 1 1\nmap_Kd textures\\a.tga\nnewmtl b\nKd 1 1 1\nmap_Kd .\\b.tga\n");
    const std::string quads = "mtllib win.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl a\nf 1/1 2/1 3/1\nusemtl b\nf 1/1 3/1 2/1\n";
    Scene scene;
    std::vector<std::string> warnings;
    const auto parts = importModel(write("win.obj", quads), scene, [&](const std::string& w) { warnings.push_back(w); });
    EXPECT_TRUE(warnings.empty()) << warnings[0];
    ASSERT_EQ(parts.size(), 2u);
    ASSERT_EQ(scene.textures.size(), 2u);
    for (const MeshPart& part : parts) ASSERT_GE(part.material.base_color_texture, 0);
    const Image& a = scene.textures[std::size_t(parts[0].material.base_color_texture)];
    const Image& b = scene.textures[std::size_t(parts[1].material.base_color_texture)];
    EXPECT_EQ(std::vector<std::uint8_t>(a.rgba.begin(), a.rgba.begin() + 3), (std::vector<std::uint8_t>{255, 0, 0}));
    EXPECT_EQ(std::vector<std::uint8_t>(b.rgba.begin(), b.rgba.begin() + 3), (std::vector<std::uint8_t>{0, 255, 0}));
}

// A missing texture or material library: one warning each, and the model loads with its factors.
TEST_F(ModelImportHardening, ObjMissingTexturesAndLibrariesLoadWithOneWarningEach) {
    write("red.mtl", "newmtl red\nKd 1 0 0\nmap_Kd gone.png\n");
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
    Scene scene;
    const std::string path = write("tex.obj", "mtllib red.mtl\n" + triangle + "f 1 3 2\n");
    EXPECT_TRUE(loadsWithOneWarning(path, "material 'red': texture not found: " + (dir_ / "gone.png").string(), &scene));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_TRUE(scene.textures.empty());

    write("garbage.png", std::string("not an image"));
    write("bad.mtl", "newmtl red\nKd 1 0 0\nmap_Kd garbage.png\n");
    EXPECT_TRUE(loadsWithOneWarning(write("bad.obj", "mtllib bad.mtl\n" + triangle),
                                    "material 'red': texture " + (dir_ / "garbage.png").string() + ": is not a PNG, JPEG, BMP or TGA image"));

    EXPECT_TRUE(loadsWithOneWarning(write("missing.obj", "v 0 0 0\nmtllib none.mtl\n" + triangle),
                                    "line 2: material library not found: " + (dir_ / "none.mtl").string()));
}

// ---- the checked-in regression files ----------------------------------------------------------

// Every regress-* file in the fuzz seed corpora fails with a speculum::Error (the one valid
// triangle strip loads): none crashes or throws anything else.
TEST(ModelImportRegressions, CorpusFilesFailCleanly) {
    const fs::path corpus = fs::path(SPECULUM_ASSET_DIR) / ".." / "tests" / "fuzz" / "corpus";
    int files = 0;
    for (const char* kind : {"gltf", "glb", "obj"}) {
        if (!fs::is_directory(corpus / kind)) continue;
        for (const auto& entry : fs::directory_iterator(corpus / kind)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind("regress-", 0) != 0) continue;
            ++files;
            Scene scene;
            if (name == "regress-triangle-strip.gltf") {
                EXPECT_NO_THROW(importModel(entry.path().string(), scene)) << name;
                continue;
            }
            if (name == "regress-png-idat-claims-2gib.glb") {
                // The fuzzer's find: an IDAT chunk claiming 1.9 GB in a 62 KB file, which stb_image
                // would have sized its buffer by. The texture is dropped; the model loads.
                std::vector<std::string> warnings;
                const auto warn = [&](const std::string& w) { warnings.push_back(w); };
                EXPECT_NO_THROW(importModel(entry.path().string(), scene, warn));
                EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
                    return w.find("images[1]: truncated PNG image: its IDAT chunk") != std::string::npos;
                })) << name;
                continue;
            }
            try {
                importModel(entry.path().string(), scene);
                ADD_FAILURE() << name << " imported without error";
            } catch (const Error& e) {
                EXPECT_EQ(e.file(), entry.path().string()) << e.what();
            } catch (const std::exception& e) {
                ADD_FAILURE() << name << " threw a non-speculum exception: " << e.what();
            }
        }
    }
    EXPECT_GE(files, 20);
}

}  // namespace
}  // namespace speculum
