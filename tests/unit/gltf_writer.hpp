// Small glTF files written by tests: one mesh (a square of side 1 in its XY plane, facing +z,
// unlit red, double-sided) placed by nodes, with cameras and KHR_lights_punctual lights added
// as JSON. The buffer travels as a data URI, so one .gltf file is the whole model.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace speculum::test {

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = std::uint32_t(bytes[i]) << 16 |
                                (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                                (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0);
        out += table[n >> 18 & 63];
        out += table[n >> 12 & 63];
        out += i + 1 < bytes.size() ? table[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? table[n & 63] : '=';
    }
    return out;
}

template <typename T>
void appendBytes(std::vector<std::uint8_t>& bytes, std::initializer_list<T> values) {
    for (T v : values) {
        std::uint8_t raw[sizeof(T)];
        std::memcpy(raw, &v, sizeof(T));
        bytes.insert(bytes.end(), raw, raw + sizeof(T));
    }
}

// glTF stores a rotation as [x, y, z, w].
inline nlohmann::json rotationJson(glm::quat q) { return {q.x, q.y, q.z, q.w}; }
inline nlohmann::json vec3Json(glm::vec3 v) { return {v.x, v.y, v.z}; }

// A document with the square as mesh 0 and no nodes yet: push nodes to doc["nodes"] and their
// indices to doc["scenes"][0]["nodes"].
inline nlohmann::json squareGltf() {
    std::vector<std::uint8_t> bytes;
    appendBytes<float>(bytes, {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0});  // 0-47
    appendBytes<float>(bytes, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});                              // 48-95
    appendBytes<std::uint16_t>(bytes, {0, 1, 2, 0, 2, 3});                                        // 96-107
    nlohmann::json doc = nlohmann::json::parse(R"({
      "asset": {"version": "2.0"},
      "extensionsUsed": ["KHR_materials_unlit"],
      "scene": 0,
      "scenes": [{"nodes": []}],
      "nodes": [],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]}, "doubleSided": true,
                     "extensions": {"KHR_materials_unlit": {}}}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
      "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 48},
        {"buffer": 0, "byteOffset": 48, "byteLength": 48},
        {"buffer": 0, "byteOffset": 96, "byteLength": 12}]
    })");
    doc["buffers"] = nlohmann::json::array(
        {{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}});
    return doc;
}

// Appends a node and, when `root`, lists it in scene 0; returns its index.
inline int addNode(nlohmann::json& doc, nlohmann::json node, bool root = true) {
    doc["nodes"].push_back(std::move(node));
    const int index = int(doc["nodes"].size()) - 1;
    if (root) doc["scenes"][0]["nodes"].push_back(index);
    return index;
}

inline void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace speculum::test
