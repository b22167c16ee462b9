// Validation of glTF 2.0 files ahead of tinygltf. Section numbers refer to the glTF 2.0
// specification (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html); where it is silent
// the checks follow the Khronos glTF validator.
#include "scene/gltf_checks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "scene/files.hpp"
#include "scene/strict_json.hpp"
#include "speculum/error.hpp"

namespace speculum::gltf {

using json = nlohmann::json;

std::string withThousands(std::uint64_t n) {
    const std::string digits = std::to_string(n);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

// ---- GLB layout (§4.4) ------------------------------------------------------------------

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;     // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;      // "BIN\0"

std::uint32_t readU32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
    // GLB is little-endian.
    return std::uint32_t(bytes[at]) | std::uint32_t(bytes[at + 1]) << 8 |
           std::uint32_t(bytes[at + 2]) << 16 | std::uint32_t(bytes[at + 3]) << 24;
}

}  // namespace

GlbChunks checkGlbLayout(const std::vector<std::uint8_t>& bytes, const std::string& file) {
    const std::string key = "GLB header";
    auto fail = [&](const std::string& reason) { throw Error(file, key, reason); };
    const std::size_t size = bytes.size();
    if (size >= 1 && (bytes[0] == '{' || bytes[0] == ' ' || bytes[0] == '\n' || bytes[0] == '\r' ||
                      bytes[0] == '\t'))
        fail("the file is JSON text, not binary glTF: name it .gltf");
    if (size < 12)
        fail("file is " + withThousands(size) + " bytes, shorter than the 12-byte header (truncated?)");
    if (readU32(bytes, 0) != kGlbMagic) fail("the file does not start with \"glTF\": not a binary glTF file");
    const std::uint32_t version = readU32(bytes, 4);
    if (version != 2) fail("version " + std::to_string(version) + ": only glTF 2.0 is supported");
    const std::uint32_t length = readU32(bytes, 8);
    if (length != size)
        fail("file is " + withThousands(size) + " bytes, header says " + withThousands(length) +
             (length > size ? " (truncated?)" : " (data after the end)"));
    if (size < 20) fail("file is " + withThousands(size) + " bytes, too short for the JSON chunk (truncated?)");
    const std::uint64_t json_length = readU32(bytes, 12);
    if (readU32(bytes, 16) != kChunkJson) fail("the first chunk is not of type JSON");
    if (json_length == 0) fail("the JSON chunk is empty");
    const std::uint64_t json_end = 20 + json_length;
    if (json_end > size)
        fail("the JSON chunk claims " + withThousands(json_length) + " bytes, the file holds " +
             withThousands(size - 20) + " after the header (truncated?)");
    GlbChunks chunks;
    chunks.json = std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, json_length);
    if (json_end == size) return chunks;
    // The optional second chunk: the binary buffer, 4-byte aligned.
    if (json_end % 4 != 0) fail("the JSON chunk's length " + withThousands(json_length) + " is not a multiple of 4");
    if (json_end + 8 > size) fail("the BIN chunk header is cut off (truncated?)");
    const std::uint64_t bin_length = readU32(bytes, std::size_t(json_end));
    if (readU32(bytes, std::size_t(json_end) + 4) != kChunkBin) fail("the second chunk is not of type BIN");
    if (json_end + 8 + bin_length > size)
        fail("the BIN chunk claims " + withThousands(bin_length) + " bytes, the file holds " +
             withThousands(size - json_end - 8) + " (truncated?)");
    if (bin_length % 4 != 0 || bin_length == 0)
        fail("the BIN chunk's length " + withThousands(bin_length) + " is not a positive multiple of 4");
    chunks.has_bin = true;
    chunks.bin_size = bin_length;
    return chunks;
}

// ---- JSON -------------------------------------------------------------------------------

namespace {

constexpr double kMaxSafeInteger = 9007199254740991.0;  // 2^53 − 1: where JSON integers end

std::string typeName(const json& v) {
    switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_float:
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "a number";
    default: return "an unsupported value";
    }
}

std::string numberText(const json& v) { return v.dump(); }

int components(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

int componentSize(std::int64_t component_type) {
    switch (component_type) {
    case 5120: case 5121: return 1;  // (unsigned) byte
    case 5122: case 5123: return 2;  // (unsigned) short
    case 5125: case 5126: return 4;  // unsigned int, float
    default: return 0;
    }
}

std::string componentName(std::int64_t component_type) {
    switch (component_type) {
    case 5120: return "BYTE";
    case 5121: return "UNSIGNED_BYTE";
    case 5122: return "SHORT";
    case 5123: return "UNSIGNED_SHORT";
    case 5125: return "UNSIGNED_INT";
    case 5126: return "FLOAT";
    default: return std::to_string(component_type);
    }
}

const char* modeName(std::int64_t mode) {
    static const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP",
                                  "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    return mode >= 0 && mode <= 6 ? names[mode] : "unknown";
}

// What one accessor is, as far as the primitive checks need it.
struct AccessorInfo {
    std::int64_t component_type = 0;
    std::string type;
    std::uint64_t count = 0;
    bool normalized = false;
    bool has_view = false;
    bool sparse = false;
};

// Extensions Speculum implements; any other one in extensionsRequired is refused (§3.12).
const std::set<std::string> kImplementedExtensions = {"KHR_materials_unlit",    "KHR_lights_punctual",
                                                        "KHR_materials_emissive_strength", "KHR_texture_transform",
                                                        "KHR_materials_ior",      "KHR_materials_specular",
                                                        "KHR_materials_clearcoat"};
// The scene format's bound on colour components (scene_reader.cpp: kMaxColor), for emission
// scaled by KHR_materials_emissive_strength: probes are RGBA16F.
constexpr double kMaxEmissiveStrength = 1e4;

std::string describeExtension(const std::string& name) {
    if (name == "KHR_draco_mesh_compression") return name + " (Draco mesh compression)";
    if (name == "KHR_mesh_quantization") return name + " (quantized vertex attributes)";
    if (name == "EXT_meshopt_compression") return name + " (meshoptimizer compression)";
    return name;
}

// A relative URI's %XX escapes decoded (RFC 3986 §2.1), as tinygltf decodes them.
std::string decodeUri(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

class Checker {
public:
    Checker(const json& doc, const GlbChunks* glb, const std::string& file, const std::string& base_dir)
        : doc_(doc), glb_(glb), file_(file), base_dir_(base_dir) {}

    void run() {
        if (!doc_.is_object()) fail("", "the file holds " + typeName(doc_) + ", not a glTF JSON object");
        checkAsset();
        checkExtensionLists();
        for (const char* name : {"accessors", "animations", "bufferViews", "buffers", "cameras", "images",
                                 "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures"})
            checkTopLevelArray(name);
        if (count("nodes") > kMaxNodes)
            fail("nodes", withThousands(count("nodes")) + " nodes; at most " + withThousands(kMaxNodes) +
                              " are supported");
        if (count("buffers") > kMaxBuffers)
            fail("buffers", withThousands(count("buffers")) + " buffers; at most " + withThousands(kMaxBuffers) +
                                " are supported");
        forEach("buffers", [&](const json& o, const std::string& key, std::size_t i) { checkBuffer(o, key, i); });
        forEach("bufferViews", [&](const json& o, const std::string& key, std::size_t) { checkBufferView(o, key); });
        forEach("accessors", [&](const json& o, const std::string& key, std::size_t) { checkAccessor(o, key); });
        forEach("images", [&](const json& o, const std::string& key, std::size_t) { checkImage(o, key); });
        forEach("samplers", [&](const json& o, const std::string& key, std::size_t) { checkSampler(o, key); });
        forEach("textures", [&](const json& o, const std::string& key, std::size_t) { checkTexture(o, key); });
        forEach("materials", [&](const json& o, const std::string& key, std::size_t) { checkMaterial(o, key); });
        forEach("meshes", [&](const json& o, const std::string& key, std::size_t) { checkMesh(o, key); });
        checkNodes();
        forEach("scenes", [&](const json& o, const std::string& key, std::size_t) { checkScene(o, key); });
        optIndex(doc_, "scene", "", "scenes", "scene");
        checkBufferFiles();
    }

private:
    [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
        throw Error(file_, key, reason);
    }
    static std::string child(const std::string& key, const std::string& name) {
        return key.empty() ? name : key + "." + name;
    }
    static std::string item(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

    std::size_t count(const char* array) const {
        auto it = doc_.find(array);
        return it != doc_.end() && it->is_array() ? it->size() : 0;
    }
    static const json* member(const json& object, const char* name) {
        auto it = object.find(name);
        return it == object.end() ? nullptr : &*it;
    }

    template <typename F>
    void forEach(const char* array, F&& check) {
        const json* a = member(doc_, array);
        if (!a) return;
        for (std::size_t i = 0; i < a->size(); ++i) {
            const std::string key = item(array, i);
            const json& o = (*a)[i];
            optString(o, "name", key);
            optObject(o, "extensions", key);
            check(o, key, i);
        }
    }

    // ---- typed values (§5: the JSON schema) ----

    void expectObject(const json& v, const std::string& key) const {
        if (!v.is_object()) fail(key, "expected an object, found " + typeName(v));
    }
    void expectArray(const json& v, const std::string& key) const {
        if (!v.is_array()) fail(key, "expected an array, found " + typeName(v));
    }
    const json* optObject(const json& o, const char* name, const std::string& key) const {
        const json* v = member(o, name);
        if (v) expectObject(*v, child(key, name));
        return v;
    }
    const json* optArray(const json& o, const char* name, const std::string& key) const {
        const json* v = member(o, name);
        if (v) expectArray(*v, child(key, name));
        return v;
    }
    std::optional<std::string> optString(const json& o, const char* name, const std::string& key) const {
        const json* v = member(o, name);
        if (!v) return std::nullopt;
        if (!v->is_string()) fail(child(key, name), "expected a string, found " + typeName(*v));
        return v->get<std::string>();
    }
    void optBool(const json& o, const char* name, const std::string& key) const {
        const json* v = member(o, name);
        if (v && !v->is_boolean()) fail(child(key, name), "expected true or false, found " + typeName(*v));
    }
    double number(const json& v, const std::string& key, double lo, double hi) const {
        if (!v.is_number()) fail(key, "expected a number, found " + typeName(v));
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(key, "the number is not finite");
        if (d < lo || d > hi)
            fail(key, numberText(v) + " is out of range (" + json(lo).dump() + " to " + json(hi).dump() + ")");
        return d;
    }
    std::optional<double> optNumber(const json& o, const char* name, const std::string& key, double lo,
                                    double hi) const {
        const json* v = member(o, name);
        if (!v) return std::nullopt;
        return number(*v, child(key, name), lo, hi);
    }
    // Integers as JSON writes them (no fraction, no exponent), up to 2^53.
    std::int64_t integer(const json& v, const std::string& key) const {
        if (!v.is_number()) fail(key, "expected an integer, found " + typeName(v));
        if (v.is_number_unsigned()) {
            if (v.get<std::uint64_t>() > std::uint64_t(kMaxSafeInteger)) fail(key, numberText(v) + " is too large");
            return std::int64_t(v.get<std::uint64_t>());
        }
        if (v.is_number_integer()) return v.get<std::int64_t>();
        // 1.0 is refused too: tinygltf would silently drop it.
        fail(key, "expected an integer, found " + numberText(v));
    }
    std::optional<std::int64_t> optInteger(const json& o, const char* name, const std::string& key,
                                           std::int64_t lo, std::int64_t hi = std::int64_t(kMaxSafeInteger)) const {
        const json* v = member(o, name);
        if (!v) return std::nullopt;
        const std::string k = child(key, name);
        const std::int64_t n = integer(*v, k);
        if (n < lo || n > hi)
            fail(k, std::to_string(n) + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
        return n;
    }
    std::int64_t requiredInteger(const json& o, const char* name, const std::string& key, std::int64_t lo,
                                 std::int64_t hi = std::int64_t(kMaxSafeInteger)) const {
        if (!member(o, name)) fail(child(key, name), "missing (required)");
        return *optInteger(o, name, key, lo, hi);
    }
    // One of the listed values (enumerations such as componentType or wrapS).
    void optEnum(const json& o, const char* name, const std::string& key,
                 std::initializer_list<std::int64_t> allowed) const {
        const json* v = member(o, name);
        if (!v) return;
        const std::int64_t n = integer(*v, child(key, name));
        if (std::find(allowed.begin(), allowed.end(), n) == allowed.end()) {
            std::string list;
            for (std::int64_t a : allowed) list += (list.empty() ? "" : ", ") + std::to_string(a);
            fail(child(key, name), std::to_string(n) + " is not one of " + list);
        }
    }
    // An index into a top-level array (§3.3 "Indices"): a whole number below the array's size.
    std::size_t index(const json& v, const std::string& key, const char* array, const char* what) const {
        if (!v.is_number()) fail(key, "expected " + std::string(what) + " index, found " + typeName(v));
        const std::int64_t n = integer(v, key);
        const std::size_t size = count(array);
        if (n < 0 || std::uint64_t(n) >= size)
            fail(key, std::string(what) + " " + std::to_string(n) + " does not exist (" +
                          (size == 0 ? std::string("the file has no ") + array
                                     : "the file has " + withThousands(size) + " " + (size == 1 ? what : array)) +
                          ")");
        return std::size_t(n);
    }
    std::optional<std::size_t> optIndex(const json& o, const char* name, const std::string& key,
                                        const char* array, const char* what) const {
        const json* v = member(o, name);
        if (!v) return std::nullopt;
        return index(*v, child(key, name), array, what);
    }
    void numberArray(const json& o, const char* name, const std::string& key, std::size_t length, double lo,
                     double hi) const {
        const json* v = member(o, name);
        if (!v) return;
        const std::string k = child(key, name);
        expectArray(*v, k);
        if (v->size() != length)
            fail(k, "expected " + std::to_string(length) + " numbers, found " + std::to_string(v->size()));
        for (std::size_t i = 0; i < length; ++i) number((*v)[i], item(k, i), lo, hi);
    }

    // ---- the document ----

    void checkAsset() {
        const json* asset = member(doc_, "asset");
        if (!asset) {
            const json* meshes = member(doc_, "meshes");
            if (meshes && meshes->is_object()) fail("", "this is a glTF 1.0 file: only glTF 2.0 is supported");
            fail("asset", "missing (every glTF 2.0 file has asset.version \"2.0\")");
        }
        expectObject(*asset, "asset");
        const std::optional<std::string> version = optString(*asset, "version", "asset");
        if (!version) fail("asset.version", "missing (required, \"2.0\")");
        if (version->rfind("2.", 0) != 0)
            fail("asset.version", "glTF " + *version + ": only glTF 2.0 is supported");
        if (auto min = optString(*asset, "minVersion", "asset"); min && *min != "2.0")
            fail("asset.minVersion", "the file needs glTF " + *min + ": only glTF 2.0 is supported");
        optString(*asset, "generator", "asset");
        optString(*asset, "copyright", "asset");
    }

    void checkExtensionLists() {
        for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
            const json* names = optArray(doc_, list, "");
            if (!names) continue;
            for (std::size_t i = 0; i < names->size(); ++i) {
                const json& name = (*names)[i];
                if (!name.is_string()) fail(item(list, i), "expected a string, found " + typeName(name));
                if (std::strcmp(list, "extensionsRequired") == 0 && !kImplementedExtensions.count(name.get<std::string>())) {
                    std::string implemented;
                    for (const std::string& e : kImplementedExtensions) implemented += (implemented.empty() ? "" : ", ") + e;
                    fail(item(list, i), "the file requires " + describeExtension(name.get<std::string>()) +
                                            ", which Speculum does not implement (it implements " + implemented + ")");
                }
            }
        }
    }

    void checkTopLevelArray(const char* name) {
        const json* a = member(doc_, name);
        if (!a) return;
        if (!a->is_array()) {
            if (a->is_object()) fail(name, "expected an array, found an object (glTF 1.0? only glTF 2.0 is supported)");
            expectArray(*a, name);
        }
        for (std::size_t i = 0; i < a->size(); ++i) expectObject((*a)[i], item(name, i));
    }

    // §3.6.1 Buffers: byteLength is required; without a uri only the GLB's BIN chunk can hold it.
    void checkBuffer(const json& o, const std::string& key, std::size_t i) {
        const std::int64_t length = requiredInteger(o, "byteLength", key, 1);
        buffer_lengths_.push_back(std::uint64_t(length));
        if ((buffer_bytes_ += std::uint64_t(length)) > kMaxBufferBytes)
            fail(child(key, "byteLength"), "the buffers hold more than " + withThousands(kMaxBufferBytes) +
                                               " bytes (2 GiB) together, the most supported");
        const std::optional<std::string> uri = optString(o, "uri", key);
        if (!uri) {
            if (!glb_ || i != 0) fail(key, "has no uri (only the first buffer of a .glb lives in its BIN chunk)");
            if (!glb_->has_bin) fail(key, "has no uri, and the .glb has no BIN chunk");
            // The BIN chunk may be padded by up to 3 bytes (§4.4.3.3).
            if (std::uint64_t(length) > glb_->bin_size)
                fail(child(key, "byteLength"), withThousands(std::uint64_t(length)) + " bytes, but the BIN chunk holds " +
                                                   withThousands(glb_->bin_size));
            return;
        }
        if (uri->rfind("data:", 0) != 0) {
            // Checked last (checkBufferFiles), so that the file's own errors come first.
            external_buffers_.push_back({child(key, "uri"), *uri});
        } else {
            const std::size_t comma = uri->find(',');
            const std::string header = uri->substr(0, comma);
            if (comma == std::string::npos || header.size() < 7 || header.compare(header.size() - 7, 7, ";base64") != 0)
                fail(child(key, "uri"), "only base64 data URIs are supported");
            if (header != "data:application/octet-stream;base64" && header != "data:application/gltf-buffer;base64")
                fail(child(key, "uri"), "data URI of type '" + header.substr(5, header.size() - 12) +
                                            "': a buffer is application/octet-stream");
            std::size_t chars = uri->size() - comma - 1;
            std::size_t padding = 0;
            while (padding < 2 && chars > padding && (*uri)[uri->size() - 1 - padding] == '=') ++padding;
            const std::uint64_t decoded = chars / 4 * 3 + (chars % 4 ? chars % 4 - 1 : 0) - padding;
            if (decoded != std::uint64_t(length))
                fail(child(key, "byteLength"), withThousands(std::uint64_t(length)) + " bytes, but the data URI holds " +
                                                   withThousands(decoded));
        }
    }

    void checkBufferFiles() const {
        for (const auto& [key, uri] : external_buffers_)
            if (!fileExists(resolvePath(base_dir_, decodeUri(uri)))) fail(key, "'" + uri + "' not found");
    }

    // §3.6.2 Buffer views lie inside their buffer.
    void checkBufferView(const json& o, const std::string& key) {
        if (!member(o, "buffer")) fail(child(key, "buffer"), "missing (required)");
        const std::size_t buffer = *optIndex(o, "buffer", key, "buffers", "buffer");
        const std::uint64_t offset = std::uint64_t(optInteger(o, "byteOffset", key, 0).value_or(0));
        const std::uint64_t length = std::uint64_t(requiredInteger(o, "byteLength", key, 1));
        const std::optional<std::int64_t> stride = optInteger(o, "byteStride", key, 4, 252);
        if (stride && *stride % 4 != 0) fail(child(key, "byteStride"), std::to_string(*stride) + " is not a multiple of 4");
        optEnum(o, "target", key, {34962, 34963});
        if (offset + length > buffer_lengths_[buffer])
            fail(key, "bytes " + withThousands(offset) + " to " + withThousands(offset + length) +
                          " lie outside buffer " + std::to_string(buffer) + " (" +
                          withThousands(buffer_lengths_[buffer]) + " bytes)");
        views_.push_back({length, std::uint64_t(stride.value_or(0))});
    }

    // §3.6.2 Accessors: every element lies inside the buffer view.
    void checkAccessor(const json& o, const std::string& key) {
        AccessorInfo info;
        if (!member(o, "componentType")) fail(child(key, "componentType"), "missing (required)");
        optEnum(o, "componentType", key, {5120, 5121, 5122, 5123, 5125, 5126});
        info.component_type = integer(o["componentType"], child(key, "componentType"));
        const std::optional<std::string> type = optString(o, "type", key);
        if (!type) fail(child(key, "type"), "missing (required)");
        if (components(*type) == 0)
            fail(child(key, "type"), "'" + *type + "' is not one of SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4");
        info.type = *type;
        info.count = std::uint64_t(requiredInteger(o, "count", key, 1));
        optBool(o, "normalized", key);
        info.normalized = member(o, "normalized") && o["normalized"].get<bool>();
        for (const char* bound : {"min", "max"})
            if (const json* values = optArray(o, bound, key))
                for (std::size_t i = 0; i < values->size(); ++i)
                    number((*values)[i], item(child(key, bound), i), -HUGE_VAL, HUGE_VAL);
        const std::uint64_t offset = std::uint64_t(optInteger(o, "byteOffset", key, 0).value_or(0));
        const int size = componentSize(info.component_type);
        if (offset % std::uint64_t(size) != 0)
            fail(child(key, "byteOffset"), withThousands(offset) + " is not a multiple of the component size " +
                                               std::to_string(size));
        // Matrix columns start on 4-byte boundaries (§3.6.2.4).
        const int n = components(*type);
        const int columns = type->rfind("MAT", 0) == 0 ? (n == 4 ? 2 : n == 9 ? 3 : 4) : 1;
        std::uint64_t column_bytes = std::uint64_t(n / columns * size);
        if (columns > 1) column_bytes = (column_bytes + 3) / 4 * 4;
        const std::uint64_t element = column_bytes * std::uint64_t(columns);
        if (const json* sparse = optObject(o, "sparse", key)) {
            info.sparse = true;
            checkSparse(*sparse, info.count, element, child(key, "sparse"));
        }
        if (const std::optional<std::size_t> view = optIndex(o, "bufferView", key, "bufferViews", "bufferView")) {
            info.has_view = true;
            const std::uint64_t stride = views_[*view].stride ? views_[*view].stride : element;
            // count < 2^53 and stride ≤ 252: the product stays below 2^61, no overflow.
            const std::uint64_t end = offset + (info.count - 1) * stride + element;
            if (end > views_[*view].length)
                fail(key, withThousands(info.count) + " elements of " + std::to_string(element) + " bytes" +
                              (stride != element ? " every " + std::to_string(stride) + " bytes" : "") +
                              " from byte " + withThousands(offset) + " need " + withThousands(end) +
                              " bytes, bufferView " + std::to_string(*view) + " has " +
                              withThousands(views_[*view].length));
        }
        accessors_.push_back(info);
    }

    // §3.6.2.3 Sparse accessors: `count` elements replaced, their indices (unsigned integers) and
    // values (elements of the accessor's type), both tightly packed, inside their buffer views.
    // That each index is below the accessor's count is checked where the buffer is read.
    void checkSparse(const json& o, std::uint64_t accessor_count, std::uint64_t element, const std::string& key) {
        const std::uint64_t n = std::uint64_t(requiredInteger(o, "count", key, 1, std::int64_t(accessor_count)));
        auto part = [&](const char* name, std::uint64_t element_bytes) {
            const std::string k = child(key, name);
            const json* p = optObject(o, name, key);
            if (!p) fail(k, "missing (required)");
            if (!member(*p, "bufferView")) fail(child(k, "bufferView"), "missing (required)");
            const std::size_t view = *optIndex(*p, "bufferView", k, "bufferViews", "bufferView");
            const std::uint64_t offset = std::uint64_t(optInteger(*p, "byteOffset", k, 0).value_or(0));
            // n ≤ 2^53 and an element ≤ 64 bytes: no overflow.
            const std::uint64_t end = offset + n * element_bytes;
            if (end > views_[view].length)
                fail(k, withThousands(n) + " elements of " + std::to_string(element_bytes) + " bytes from byte " +
                            withThousands(offset) + " need " + withThousands(end) + " bytes, bufferView " +
                            std::to_string(view) + " has " + withThousands(views_[view].length));
        };
        if (const json* indices = optObject(o, "indices", key)) {
            const std::string ik = child(key, "indices");
            if (!member(*indices, "componentType")) fail(child(ik, "componentType"), "missing (required)");
            optEnum(*indices, "componentType", ik, {5121, 5123, 5125});
            part("indices", std::uint64_t(componentSize(integer((*indices)["componentType"], child(ik, "componentType")))));
        } else {
            fail(child(key, "indices"), "missing (required)");
        }
        part("values", element);
    }

    // §3.8 Images: PNG or JPEG, from a uri or a buffer view.
    void checkImage(const json& o, const std::string& key) {
        const std::optional<std::string> uri = optString(o, "uri", key);
        const std::optional<std::string> mime = optString(o, "mimeType", key);
        const std::optional<std::size_t> view = optIndex(o, "bufferView", key, "bufferViews", "bufferView");
        if (uri && view) fail(key, "give either uri or bufferView, not both");
        if (!uri && !view) fail(key, "has neither uri nor bufferView");
        if (mime && *mime != "image/png" && *mime != "image/jpeg")
            fail(child(key, "mimeType"), "'" + *mime + "': only PNG and JPEG images are supported");
        if (view && !mime) fail(child(key, "mimeType"), "missing (required with bufferView)");
        if (uri && uri->rfind("data:", 0) == 0 && uri->rfind("data:image/png;base64,", 0) != 0 &&
            uri->rfind("data:image/jpeg;base64,", 0) != 0)
            fail(child(key, "uri"), "data URI of type '" + uri->substr(5, uri->find_first_of(";,") - 5) +
                                        "': only base64 PNG and JPEG images are supported");
    }

    // §3.8.3 Samplers: filters and wrap modes are GL enumerations.
    void checkSampler(const json& o, const std::string& key) {
        optEnum(o, "magFilter", key, {9728, 9729});
        optEnum(o, "minFilter", key, {9728, 9729, 9984, 9985, 9986, 9987});
        optEnum(o, "wrapS", key, {33071, 33648, 10497});
        optEnum(o, "wrapT", key, {33071, 33648, 10497});
    }

    void checkTexture(const json& o, const std::string& key) {
        optIndex(o, "sampler", key, "samplers", "sampler");
        optIndex(o, "source", key, "images", "image");
    }

    // §3.9.2 textureInfo, with the KHR_texture_transform extension.
    void checkTextureInfo(const json& o, const char* name, const std::string& key) {
        const json* info = optObject(o, name, key);
        if (!info) return;
        const std::string k = child(key, name);
        if (!member(*info, "index")) fail(child(k, "index"), "missing (required)");
        optIndex(*info, "index", k, "textures", "texture");
        optInteger(*info, "texCoord", k, 0);
        if (const json* ext = optObject(*info, "extensions", k)) {
            const std::string ek = child(k, "extensions");
            if (const json* t = optObject(*ext, "KHR_texture_transform", ek)) {
                const std::string tk = child(ek, "KHR_texture_transform");
                numberArray(*t, "offset", tk, 2, -HUGE_VAL, HUGE_VAL);
                optNumber(*t, "rotation", tk, -HUGE_VAL, HUGE_VAL);
                numberArray(*t, "scale", tk, 2, -HUGE_VAL, HUGE_VAL);
                optInteger(*t, "texCoord", tk, 0);
            }
        }
    }

    // §3.9 Materials: factors within the ranges the specification gives.
    void checkMaterial(const json& o, const std::string& key) {
        if (const json* pbr = optObject(o, "pbrMetallicRoughness", key)) {
            const std::string k = child(key, "pbrMetallicRoughness");
            numberArray(*pbr, "baseColorFactor", k, 4, 0, 1);
            optNumber(*pbr, "metallicFactor", k, 0, 1);
            optNumber(*pbr, "roughnessFactor", k, 0, 1);
            checkTextureInfo(*pbr, "baseColorTexture", k);
            checkTextureInfo(*pbr, "metallicRoughnessTexture", k);
        }
        checkTextureInfo(o, "normalTexture", key);
        if (const json* normal = member(o, "normalTexture"))
            optNumber(*normal, "scale", child(key, "normalTexture"), -HUGE_VAL, HUGE_VAL);
        checkTextureInfo(o, "occlusionTexture", key);
        if (const json* occlusion = member(o, "occlusionTexture"))
            optNumber(*occlusion, "strength", child(key, "occlusionTexture"), 0, 1);
        checkTextureInfo(o, "emissiveTexture", key);
        numberArray(o, "emissiveFactor", key, 3, 0, 1);
        if (auto mode = optString(o, "alphaMode", key); mode && *mode != "OPAQUE" && *mode != "MASK" && *mode != "BLEND")
            fail(child(key, "alphaMode"), "'" + *mode + "' is not one of OPAQUE, MASK, BLEND");
        optNumber(o, "alphaCutoff", key, 0, HUGE_VAL);
        optBool(o, "doubleSided", key);
        if (const json* ext = member(o, "extensions")) {
            const std::string ek = child(key, "extensions");
            optObject(*ext, "KHR_materials_unlit", ek);
            if (const json* e = optObject(*ext, "KHR_materials_clearcoat", ek)) {
                const std::string ck = child(ek, "KHR_materials_clearcoat");
                optNumber(*e, "clearcoatFactor", ck, 0, 1);
                optNumber(*e, "clearcoatRoughnessFactor", ck, 0, 1);
                checkTextureInfo(*e, "clearcoatTexture", ck);
                checkTextureInfo(*e, "clearcoatRoughnessTexture", ck);
                checkTextureInfo(*e, "clearcoatNormalTexture", ck);
                if (const json* normal = member(*e, "clearcoatNormalTexture"))
                    optNumber(*normal, "scale", child(ck, "clearcoatNormalTexture"), -HUGE_VAL, HUGE_VAL);
            }
            if (const json* e = optObject(*ext, "KHR_materials_ior", ek))
                optNumber(*e, "ior", child(ek, "KHR_materials_ior"), 0, 1e3);
            if (const json* e = optObject(*ext, "KHR_materials_specular", ek)) {
                const std::string sk = child(ek, "KHR_materials_specular");
                optNumber(*e, "specularFactor", sk, 0, 1);
                numberArray(*e, "specularColorFactor", sk, 3, 0, kMaxEmissiveStrength);
                checkTextureInfo(*e, "specularTexture", sk);
                checkTextureInfo(*e, "specularColorTexture", sk);
            }
            if (const json* e = optObject(*ext, "KHR_materials_emissive_strength", ek))
                optNumber(*e, "emissiveStrength", child(ek, "KHR_materials_emissive_strength"), 0, kMaxEmissiveStrength);
        }
    }

    // §3.7.2 Meshes and their primitives.
    void checkMesh(const json& o, const std::string& key) {
        const json* primitives = optArray(o, "primitives", key);
        if (!primitives) fail(child(key, "primitives"), "missing (required)");
        if (primitives->empty()) fail(child(key, "primitives"), "is empty");
        if (const json* weights = optArray(o, "weights", key))
            for (std::size_t i = 0; i < weights->size(); ++i)
                number((*weights)[i], item(child(key, "weights"), i), -HUGE_VAL, HUGE_VAL);
        for (std::size_t p = 0; p < primitives->size(); ++p) {
            const std::string pk = item(child(key, "primitives"), p);
            expectObject((*primitives)[p], pk);
            checkPrimitive((*primitives)[p], pk);
        }
    }

    const AccessorInfo& attribute(const json& attributes, const char* name, const std::string& key) const {
        return accessors_[index(attributes[name], child(key, name), "accessors", "accessor")];
    }

    // The accessors Speculum reads must hold what it reads (§3.7.2.1 attribute types).
    void checkReadable(const AccessorInfo& a, const json& v, const std::string& key, bool draco) const {
        const std::string name = "accessor " + v.dump();
        // A sparse accessor without a bufferView starts from zeros (§3.6.2.3).
        if (a.sparse) return;
        if (!a.has_view && draco)
            fail(key, name + " has no bufferView: the primitive is Draco-compressed (KHR_draco_mesh_compression), "
                             "which Speculum does not implement");
        if (!a.has_view) fail(key, name + " has no bufferView; zero-filled accessors are not supported");
    }

    void checkPrimitive(const json& o, const std::string& key) {
        const json* attributes = optObject(o, "attributes", key);
        if (!attributes) fail(child(key, "attributes"), "missing (required)");
        const std::string ak = child(key, "attributes");
        // All attributes of a primitive have the same count (§3.7.2.1): POSITION's, if given.
        std::optional<std::uint64_t> common_count;
        std::string first_attribute;
        if (const json* pos = member(*attributes, "POSITION")) {
            common_count = accessors_[index(*pos, child(ak, "POSITION"), "accessors", "accessor")].count;
            first_attribute = "POSITION";
        }
        for (auto it = attributes->begin(); it != attributes->end(); ++it) {
            const std::string k = child(ak, it.key());
            const AccessorInfo& a = accessors_[index(it.value(), k, "accessors", "accessor")];
            if (!common_count) {
                common_count = a.count;
                first_attribute = it.key();
            } else if (a.count != *common_count) {
                fail(k, "accessor " + it.value().dump() + " has " + withThousands(a.count) + " elements, " +
                            first_attribute + " has " + withThousands(*common_count) +
                            " (all attributes of a primitive must have the same count)");
            }
        }
        const std::int64_t mode = optInteger(o, "mode", key, 0, 6).value_or(4);
        const json* extensions = member(o, "extensions");
        const bool draco = extensions && extensions->is_object() && extensions->contains("KHR_draco_mesh_compression");
        if (const json* pos = member(*attributes, "POSITION")) {
            const AccessorInfo& a = attribute(*attributes, "POSITION", ak);
            if (a.type != "VEC3" || a.component_type != 5126)
                fail(child(ak, "POSITION"), "accessor " + pos->dump() + " is " + a.type + " of " +
                                                componentName(a.component_type) + "; POSITION must be VEC3 of FLOAT");
            checkReadable(a, *pos, child(ak, "POSITION"), draco);
        } else if (mode >= 4) {
            fail(ak, "has no POSITION");
        }
        if (const json* nrm = member(*attributes, "NORMAL")) {
            const AccessorInfo& a = attribute(*attributes, "NORMAL", ak);
            if (a.type != "VEC3" || a.component_type != 5126)
                fail(child(ak, "NORMAL"), "accessor " + nrm->dump() + " is " + a.type + " of " +
                                              componentName(a.component_type) + "; NORMAL must be VEC3 of FLOAT");
            checkReadable(a, *nrm, child(ak, "NORMAL"), draco);
        }
        if (const json* uv = member(*attributes, "TEXCOORD_0")) {
            const AccessorInfo& a = attribute(*attributes, "TEXCOORD_0", ak);
            const bool float_uv = a.component_type == 5126;
            const bool normalized_uv = a.normalized && (a.component_type == 5121 || a.component_type == 5123);
            if (a.type != "VEC2" || !(float_uv || normalized_uv))
                fail(child(ak, "TEXCOORD_0"),
                     "accessor " + uv->dump() + " is " + a.type + " of " + componentName(a.component_type) +
                         (a.normalized ? " (normalized)" : "") +
                         "; TEXCOORD_0 must be VEC2 of FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
            checkReadable(a, *uv, child(ak, "TEXCOORD_0"), draco);
        }
        std::uint64_t element_count = common_count.value_or(0);
        if (const std::optional<std::size_t> indices = optIndex(o, "indices", key, "accessors", "accessor")) {
            const AccessorInfo& a = accessors_[*indices];
            const std::string ik = child(key, "indices");
            if (a.type != "SCALAR" || (a.component_type != 5121 && a.component_type != 5123 && a.component_type != 5125))
                fail(ik, "accessor " + std::to_string(*indices) + " is " + a.type + " of " +
                             componentName(a.component_type) +
                             "; indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
            checkReadable(a, o["indices"], ik, draco);
            // tinygltf (2.7) refuses indices without a bufferView, sparse or not: say so clearly.
            if (!a.has_view)
                fail(ik, "accessor " + std::to_string(*indices) +
                             " has no bufferView; indices need one (a sparse accessor may change them)");
            element_count = a.count;
        }
        optIndex(o, "material", key, "materials", "material");
        if (const json* targets = optArray(o, "targets", key))
            for (std::size_t t = 0; t < targets->size(); ++t) {
                const std::string tk = item(child(key, "targets"), t);
                expectObject((*targets)[t], tk);
                for (auto it = (*targets)[t].begin(); it != (*targets)[t].end(); ++it)
                    index(it.value(), child(tk, it.key()), "accessors", "accessor");
            }
        if (mode < 4) return;  // points and lines: not drawn, reported by the importer if nothing else is
        // §3.7.2.1: a triangle list holds whole triangles; strips and fans at least one.
        if (mode == 4 && element_count % 3 != 0)
            fail(key, withThousands(element_count) + (member(o, "indices") ? " indices" : " vertices") +
                          " do not make whole triangles (mode 4, TRIANGLES)");
        const std::uint64_t triangles = mode == 4 ? element_count / 3 : element_count >= 2 ? element_count - 2 : 0;
        total_vertices_ += common_count.value_or(0);
        total_triangles_ += triangles;
        if (total_vertices_ > kMaxVertices)
            fail(key, "the model's meshes hold more than " + withThousands(kMaxVertices) +
                          " vertices, the most Speculum loads");
        if (total_triangles_ > kMaxTriangles)
            fail(key, "the model's meshes hold more than " + withThousands(kMaxTriangles) +
                          " triangles (" + modeName(mode) + "), the most Speculum loads");
    }

    // §3.5 Nodes: transforms of the right sizes, and a hierarchy of disjoint strict trees.
    void checkNodes() {
        const std::size_t n = count("nodes");
        parents_.assign(n, -1);
        forEach("nodes", [&](const json& o, const std::string& key, std::size_t i) {
            optIndex(o, "camera", key, "cameras", "camera");
            optIndex(o, "skin", key, "skins", "skin");
            optIndex(o, "mesh", key, "meshes", "mesh");
            numberArray(o, "matrix", key, 16, -HUGE_VAL, HUGE_VAL);
            numberArray(o, "translation", key, 3, -HUGE_VAL, HUGE_VAL);
            numberArray(o, "rotation", key, 4, -1, 1);
            numberArray(o, "scale", key, 3, -HUGE_VAL, HUGE_VAL);
            if (member(o, "matrix") && (member(o, "translation") || member(o, "rotation") || member(o, "scale")))
                fail(key, "give either matrix or translation/rotation/scale, not both (glTF 2.0 §3.5.3)");
            if (const json* weights = optArray(o, "weights", key))
                for (std::size_t w = 0; w < weights->size(); ++w)
                    number((*weights)[w], item(child(key, "weights"), w), -HUGE_VAL, HUGE_VAL);
            const json* children = optArray(o, "children", key);
            if (!children) return;
            for (std::size_t c = 0; c < children->size(); ++c) {
                const std::string ck = item(child(key, "children"), c);
                const std::size_t node = index((*children)[c], ck, "nodes", "node");
                if (node == i) fail(key, "the node hierarchy has a cycle (node " + std::to_string(i) + " is its own child)");
                if (parents_[node] >= 0)
                    fail(ck, "node " + std::to_string(node) + " is already a child of node " +
                                 std::to_string(parents_[node]) + " (a node has one parent, glTF 2.0 §3.5.2)");
                parents_[node] = std::int64_t(i);
            }
        });
        checkDepths();
    }

    // Walks up from every node; depths are remembered, so each node is climbed once. A climb
    // longer than the node count is a cycle.
    void checkDepths() {
        const std::size_t n = parents_.size();
        std::vector<std::size_t> depth(n, 0);  // 0: not known yet; a root has depth 1
        std::vector<std::size_t> chain;
        for (std::size_t start = 0; start < n; ++start) {
            chain.clear();
            std::size_t node = start;
            while (depth[node] == 0) {
                chain.push_back(node);
                if (chain.size() > n)
                    fail(item("nodes", start), "the node hierarchy has a cycle");
                if (parents_[node] < 0) break;
                node = std::size_t(parents_[node]);
            }
            std::size_t d = depth[node] ? depth[node] : 0;
            for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
                depth[*it] = ++d;
                if (d > kMaxNodeDepth)
                    fail(item("nodes", *it), "the node hierarchy is deeper than " + withThousands(kMaxNodeDepth) +
                                                 " levels, the most Speculum loads");
            }
        }
    }

    void checkScene(const json& o, const std::string& key) {
        const json* nodes = optArray(o, "nodes", key);
        if (!nodes) return;
        std::set<std::size_t> seen;
        for (std::size_t r = 0; r < nodes->size(); ++r) {
            const std::string rk = item(child(key, "nodes"), r);
            const std::size_t node = index((*nodes)[r], rk, "nodes", "node");
            if (parents_[node] >= 0)
                fail(rk, "node " + std::to_string(node) + " is a child of node " + std::to_string(parents_[node]) +
                             "; a scene lists root nodes only (glTF 2.0 §3.5.1)");
            if (!seen.insert(node).second) fail(rk, "node " + std::to_string(node) + " is listed twice");
        }
    }

    struct ViewInfo {
        std::uint64_t length;
        std::uint64_t stride;  // 0: tightly packed
    };

    const json& doc_;
    const GlbChunks* glb_;
    const std::string& file_;
    const std::string& base_dir_;
    std::vector<std::uint64_t> buffer_lengths_;
    std::uint64_t buffer_bytes_ = 0;
    std::vector<std::pair<std::string, std::string>> external_buffers_;  // key, uri
    std::vector<ViewInfo> views_;
    std::vector<AccessorInfo> accessors_;
    std::vector<std::int64_t> parents_;
    std::uint64_t total_vertices_ = 0;
    std::uint64_t total_triangles_ = 0;
};

// Linear in the text: refuses duplicate keys and overflowing numbers by key path, syntax errors
// by line and column, and nesting past kMaxJsonDepth (nlohmann's callback parser was quadratic
// in an array of objects: 100,000 empty nodes took about a minute).
json parseJson(std::string_view text, const std::string& file) {
    StrictJsonOptions options;
    options.max_depth = kMaxJsonDepth;
    return parseStrictJson(text, file, options);
}

}  // namespace

void checkGltfJson(std::string_view json_text, const GlbChunks* glb, const std::string& file,
                   const std::string& base_dir) {
    const json doc = parseJson(json_text, file);
    Checker(doc, glb, file, base_dir).run();
}

bool implementsExtension(const std::string& name) { return kImplementedExtensions.count(name) > 0; }

}  // namespace speculum::gltf
