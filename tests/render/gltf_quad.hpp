// Small generated glTF files for the material tests: a 2 × 2 quad in the z = 0 plane facing +z,
// corners (±1, ±1), whose TEXCOORD_0 puts uv (0, 0) at the top left corner (−1, +1) and (1, 1)
// at the bottom right, so that image row 0 is the quad's top edge as seen from +z: a point
// (x, y) of the quad has uv ((x + 1) / 2, (1 − y) / 2). Extra float attributes (TEXCOORD_1,
// COLOR_0, ...) can be added per vertex in the corner order (−1,−1), (1,−1), (1,1), (−1,1).
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "../unit/gltf_writer.hpp"
#include "speculum/image.hpp"

namespace speculum::test::gltf_quad {

// uv of a point of the quad (see above).
inline glm::vec2 uvAt(glm::vec2 xy) { return {(xy.x + 1.0f) * 0.5f, (1.0f - xy.y) * 0.5f}; }

struct Attribute {
    std::string name;  // "TEXCOORD_1", "COLOR_0", ...
    std::string type;  // "VEC2", "VEC3", "VEC4"
    int component_type = 5126;  // FLOAT; 5121 / 5123: normalised unsigned byte / short
    std::vector<double> values;  // 4 vertices × components, as floats or integers
};

// The glTF JSON: `material` the quad's material, `images` file names (one texture each, in
// order, the default sampler), `top_level` keys added as given (extensionsUsed, ...).
inline std::string quadGltf(const nlohmann::json& material, const std::vector<std::string>& images = {},
                            const std::vector<Attribute>& extra = {}, const nlohmann::json& top_level = nlohmann::json::object()) {
    using nlohmann::json;
    std::string bytes;
    json views = json::array(), accessors = json::array(), attributes = json::object();
    auto add = [&](const std::string& data, json accessor) {
        while (bytes.size() % 4) bytes += '\0';
        views.push_back({{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", data.size()}});
        bytes += data;
        accessor["bufferView"] = views.size() - 1;
        accessors.push_back(accessor);
        return int(accessors.size()) - 1;
    };
    auto floats = [](const std::vector<float>& f) { return std::string(reinterpret_cast<const char*>(f.data()), f.size() * 4); };
    attributes["POSITION"] = add(floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}),
                                 {{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {-1, -1, 0}}, {"max", {1, 1, 0}}});
    attributes["NORMAL"] = add(floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}), {{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
    attributes["TEXCOORD_0"] = add(floats({0, 1, 1, 1, 1, 0, 0, 0}), {{"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    for (const Attribute& a : extra) {
        std::string data;
        for (double v : a.values) {
            if (a.component_type == 5126) {
                const float f = float(v);
                data.append(reinterpret_cast<const char*>(&f), 4);
            } else if (a.component_type == 5123) {
                const std::uint16_t s = std::uint16_t(v);
                data.append(reinterpret_cast<const char*>(&s), 2);
            } else {
                data += char(std::uint8_t(v));
            }
        }
        // Vertex attributes align each element to 4 bytes (glTF 2.0 §3.6.2.4): pad with a stride.
        const std::size_t element = data.size() / 4;
        json accessor = {{"componentType", a.component_type}, {"count", 4}, {"type", a.type}};
        if (a.component_type != 5126) accessor["normalized"] = true;
        if (element % 4) {
            const std::size_t stride = (element + 3) / 4 * 4;
            std::string padded;
            for (std::size_t i = 0; i < 4; ++i) padded += data.substr(i * element, element) + std::string(stride - element, '\0');
            data = padded;
            const int index = add(data, accessor);
            views.back()["byteStride"] = stride;
            attributes[a.name] = index;
        } else {
            attributes[a.name] = add(data, accessor);
        }
    }
    const std::vector<std::uint16_t> indices = {0, 1, 2, 0, 2, 3};
    const int index_accessor = add(std::string(reinterpret_cast<const char*>(indices.data()), 12),
                                   {{"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}});
    const std::string encoded = base64(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    json doc = {{"asset", {{"version", "2.0"}}},
                {"buffers", {{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + encoded}}}},
                {"bufferViews", views},
                {"accessors", accessors},
                {"materials", {material}},
                {"meshes", {{{"primitives", {{{"attributes", attributes}, {"indices", index_accessor}, {"material", 0}}}}}}},
                {"nodes", {{{"mesh", 0}}}},
                {"scenes", {{{"nodes", {0}}}}},
                {"scene", 0}};
    if (!images.empty()) {
        doc["images"] = json::array();
        doc["textures"] = json::array();
        for (std::size_t i = 0; i < images.size(); ++i) {
            doc["images"].push_back({{"uri", images[i]}});
            doc["textures"].push_back({{"source", i}});
        }
    }
    for (auto it = top_level.begin(); it != top_level.end(); ++it) doc[it.key()] = it.value();
    return doc.dump();
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// An image of `size` × `size` texels filled by `texel(x, y)` (x right, y = row from the top).
template <typename Texel>
Image makeImage(int size, Texel texel) {
    Image image{size, size, std::vector<std::uint8_t>(std::size_t(size * size * 4))};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::u8vec4 c = texel(x, y);
            std::memcpy(&image.rgba[std::size_t(y * size + x) * 4], &c, 4);
        }
    return image;
}

}  // namespace speculum::test::gltf_quad
