// Scene documents to validated Scenes: each reader checks types, ranges and unknown keys, names
// the key path, and builds the meshes, mirrors and probes (format in docs/scene-format.md).
#include "scene/scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <glm/glm.hpp>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "math/srgb.hpp"
#include "scene/files.hpp"
#include "scene/json_document.hpp"
#include "scene/model_import.hpp"
#include "scene/shapes.hpp"
#include "shaders/common.glsl"
#include "speculum/error.hpp"
#include "speculum/image.hpp"
#include "speculum/schema.hpp"

namespace speculum {
namespace {

using nlohmann::json;
using scene_json::childKey;
using scene_json::indexKey;
using scene_json::inQuotes;
using scene_json::typeName;

// Levenshtein distance, to suggest the key a typo meant.
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// Validation: each reader checks types, ranges and unknown keys, and names the key path.

// Numeric bounds where float precision or the renderer ends (docs/scene-format.md, "Resource
// bounds"). Coordinates: float32 steps are 1/16 at 1e6, and lengths of such vectors still square
// without overflow. Colours: the probes and the environment are RGBA16F (largest 65504).
// Light intensity times colour stays below 1e10, which the ACES tone map squares well inside a
// float (its x² overflows past 1.8e19 and the pixel turns black). Depth: a 24-bit depth buffer
// and float32 depth keep 1 - near/z distinct from 1 only while far/near < 2^24.
constexpr float kMaxCoordinate = 1e6f;  // |any component of a vector|, |any rate|
constexpr float kMinSize = 1e-6f;       // sizes, radii and |scale| components
constexpr float kMaxSize = 1e6f;
constexpr float kMaxColor = 1e4f;       // colour components, emissive included
constexpr float kMaxIntensity = 1e6f;
constexpr float kMinNear = 1e-6f;
constexpr float kMaxFar = 1e7f;
constexpr float kMaxFarOverNear = 1e7f;
constexpr std::size_t kMaxLights = static_cast<std::size_t>(gpu::kMaxLights);  // what the shaders light with
constexpr std::size_t kMaxObjects = 4096;

// The base of a mirror given no material (docs/scene-format.md, "mirror").
constexpr float kMirrorBaseColor = 0.02f;
constexpr float kMirrorBaseRoughness = 0.1f;

// What the scene gives for a material; only the keys it sets replace a model's values.
struct MaterialSettings {
    std::optional<glm::vec3> color;
    std::optional<float> metallic;
    std::optional<float> roughness;
    std::optional<glm::vec3> emissive;
    std::optional<bool> unlit;
    std::optional<bool> double_sided;
    std::optional<int> normal_texture;  // index into Scene::textures, decoded by readMaterial
    std::optional<float> normal_scale;
    std::optional<glm::vec2> uv_scale;
    std::optional<float> alpha, alpha_cutoff, ior, clearcoat, clearcoat_roughness;
    std::optional<AlphaMode> alpha_mode;

    void applyTo(Material& m) const {
        if (alpha) m.alpha = *alpha;
        if (alpha_mode) m.alpha_mode = *alpha_mode;
        if (alpha_cutoff) m.alpha_cutoff = *alpha_cutoff;
        if (ior) m.ior = *ior;
        if (clearcoat) m.clearcoat = *clearcoat;
        if (clearcoat_roughness) m.clearcoat_roughness = *clearcoat_roughness;
        if (color) m.color = *color;
        if (metallic) m.metallic = *metallic;
        if (roughness) m.roughness = *roughness;
        if (emissive) m.emissive = *emissive;
        // Switching a model's material to or from unlit without a colour keeps what its colour
        // means: an unlit colour is a display value, a lit one linear.
        if (unlit && *unlit != m.unlit && !color)
            m.color = *unlit ? srgbEncode(glm::clamp(m.color, 0.0f, 1.0f)) : srgbDecode(m.color);
        if (unlit) m.unlit = *unlit;
        if (double_sided) m.double_sided = *double_sided;
        if (normal_texture) m.normal_texture = *normal_texture;
        if (normal_scale) m.normal_scale = *normal_scale;
        if (uv_scale) m.uv_scale = *uv_scale;
    }
};

class SceneReader {
  public:
    SceneReader(std::string source, std::string base_dir)
        : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

    Scene read(const json& root) {
        Scene scene;
        scene.source = source_;
        if (!root.is_object())
            fail("", "expected a JSON object at the top level, found " + typeName(root));
        checkKeys(root, "", {"camera", "environment", "lights", "objects", "render"});
        if (const json* v = find(root, "camera")) scene.camera = readCamera(*v, "camera");
        if (const json* v = find(root, "environment"))
            scene.environment = readEnvironment(*v, "environment");
        if (const json* v = find(root, "lights")) {
            expectArray(*v, "lights");
            if (v->size() > kMaxLights)
                fail("lights", "has " + std::to_string(v->size()) + " lights; the renderer lights with at most " +
                                   std::to_string(kMaxLights));
            for (std::size_t i = 0; i < v->size(); ++i)
                scene.lights.push_back(readLight((*v)[i], indexKey("lights", i)));
        }
        const json* objects = find(root, "objects");
        if (!objects) fail("objects", "missing required key (an array of objects, may be empty)");
        expectArray(*objects, "objects");
        if (objects->size() > kMaxObjects)
            fail("objects", "has " + std::to_string(objects->size()) + " objects, more than the limit of " +
                                std::to_string(kMaxObjects));
        std::map<std::string, std::size_t> index_of_name;
        for (std::size_t i = 0; i < objects->size(); ++i) {
            const std::string key = indexKey("objects", i);
            Object object = readObject((*objects)[i], key, scene);
            const auto [it, inserted] = index_of_name.emplace(object.name, i);
            if (!inserted)
                fail(childKey(key, "name"), "duplicate name " + inQuotes(object.name) + " (also " +
                                                indexKey("objects", it->second) + ")");
            scene.objects.push_back(std::move(object));
        }
        if (const json* v = find(root, "render")) scene.render = readRender(*v, "render");
        return scene;
    }

  private:
    [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
        throw Error(source_, key, reason);
    }

    static const json* find(const json& object, const char* key) {
        const auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    void expectObject(const json& value, const std::string& key) const {
        if (!value.is_object()) fail(key, "expected an object, found " + typeName(value));
    }

    void expectArray(const json& value, const std::string& key) const {
        if (!value.is_array()) fail(key, "expected an array, found " + typeName(value));
    }

    // Unknown keys are errors, so that a typo is not silently ignored.
    void checkKeys(const json& object, const std::string& path,
                   std::initializer_list<std::string_view> known) const {
        checkKeys(object, path, std::span<const std::string_view>(known.begin(), known.size()));
    }

    void checkKeys(const json& object, const std::string& path, std::span<const std::string_view> known) const {
        for (const auto& [key, value] : object.items()) {
            if (std::find(known.begin(), known.end(), key) != known.end()) continue;
            std::string known_list;
            std::string_view closest;
            std::size_t closest_distance = 3;  // suggest only near misses
            for (std::string_view k : known) {
                known_list += (known_list.empty() ? "" : ", ") + std::string(k);
                const std::size_t d = editDistance(key, k);
                if (d < closest_distance) {
                    closest_distance = d;
                    closest = k;
                }
            }
            std::string reason = "unknown key";
            if (!closest.empty()) reason += " (did you mean " + inQuotes(closest) + "?)";
            fail(childKey(path, key), reason + "; known keys here: " + known_list);
        }
    }

    float number(const json& value, const std::string& key) const {
        if (!value.is_number()) fail(key, "expected a number, found " + typeName(value));
        const double d = value.get<double>();
        if (!std::isfinite(d) || std::abs(d) > std::numeric_limits<float>::max())
            fail(key, "number out of range (not finite as a float)");
        return static_cast<float>(d);
    }

    float numberInRange(const json& value, const std::string& key, float lo, float hi) const {
        const float x = number(value, key);
        if (x < lo || x > hi)
            fail(key, "expected a number from " + format(lo) + " to " + format(hi));
        return x;
    }

    // A size, radius or scale magnitude: from kMinSize to kMaxSize.
    void expectSize(float x, const std::string& key, const std::string& what) const {
        if (std::abs(x) < kMinSize || std::abs(x) > kMaxSize)
            fail(key, what + " must be from " + format(kMinSize) + " to " + format(kMaxSize) +
                          (x < 0.0f || what == "scale components" ? " in magnitude" : "") +
                          " (float precision ends beyond)");
    }

    // Each component within ±kMaxCoordinate.
    float boundedNumber(const json& value, const std::string& key) const {
        const float x = number(value, key);
        if (std::abs(x) > kMaxCoordinate)
            fail(key, "expected a number from -" + format(kMaxCoordinate) + " to " + format(kMaxCoordinate) +
                          " (float precision ends beyond)");
        return x;
    }

    float positiveNumber(const json& value, const std::string& key) const {
        const float x = number(value, key);
        if (!(x > 0.0f)) fail(key, "must be greater than 0");
        return x;
    }

    float nonNegativeNumber(const json& value, const std::string& key) const {
        const float x = number(value, key);
        if (x < 0.0f) fail(key, "must be 0 or greater");
        return x;
    }

    // Integral values only: 4 and 4.0 are integers, 2.5 is not.
    int integer(const json& value, const std::string& key) const {
        if (!value.is_number()) fail(key, "expected an integer, found " + typeName(value));
        const double d = value.get<double>();
        if (!std::isfinite(d) || d != std::floor(d))
            fail(key, "expected an integer, found " + value.dump());
        if (std::abs(d) > 1e9) fail(key, "integer out of range");
        return static_cast<int>(d);
    }

    bool boolean(const json& value, const std::string& key) const {
        if (!value.is_boolean()) fail(key, "expected true or false, found " + typeName(value));
        return value.get<bool>();
    }

    // One of an enum's names (speculum/schema.hpp): "unknown <what> "x"; expected "a", "b" or "c"".
    template <typename Enum>
    Enum choice(const json& value, const std::string& key) const {
        const schema::EnumSchema<Enum>& names = schema::enumSchema(Enum{});
        const std::string given = string(value, key);
        for (const auto& n : names.names)
            if (given == n.name) return n.value;
        std::vector<std::string> quoted;
        for (const auto& n : names.names) quoted.push_back(inQuotes(n.name));
        fail(key, "unknown " + std::string(names.what) + " " + inQuotes(given) + "; expected " + listWithOr(quoted));
    }

    // "a", "a or b", "a, b or c".
    static std::string listWithOr(const std::vector<std::string>& items) {
        std::string out;
        for (std::size_t i = 0; i < items.size(); ++i) {
            if (i > 0) out += i + 1 == items.size() ? " or " : ", ";
            out += items[i];
        }
        return out;
    }

    std::string string(const json& value, const std::string& key) const {
        if (!value.is_string()) fail(key, "expected a string, found " + typeName(value));
        return value.get<std::string>();
    }

    // A file name: a non-empty string (an empty one would name the scene's own directory).
    std::string filePath(const json& value, const std::string& key) const {
        std::string path = string(value, key);
        if (path.empty()) fail(key, "must not be empty (expected a file name)");
        return path;
    }

    template <int N>
    glm::vec<N, float> vector(const json& value, const std::string& key, float limit = kMaxCoordinate) const {
        const std::string expected = "expected an array of " + std::to_string(N) + " numbers";
        if (!value.is_array() || value.size() != N)
            fail(key, expected + ", found " + describe(value));
        glm::vec<N, float> v;
        for (int i = 0; i < N; ++i) {
            if (!value[i].is_number())
                fail(key,
                     expected + ", element " + std::to_string(i) + " is " + typeName(value[i]));
            v[i] = number(value[i], key);
            if (std::abs(v[i]) > limit)
                fail(key, "element " + std::to_string(i) + " is out of range: components must be from -" +
                              format(limit) + " to " + format(limit) + " (float precision ends beyond)");
        }
        return v;
    }

    glm::vec3 vec3(const json& value, const std::string& key) const {
        return vector<3>(value, key);
    }

    // Colours are linear RGB; above 1 is allowed (bright lights), negative is not.
    glm::vec3 color(const json& value, const std::string& key) const {
        const glm::vec3 c = vector<3>(value, key, std::numeric_limits<float>::max());
        if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f)
            fail(key, "color components must be 0 or greater");
        if (c.x > kMaxColor || c.y > kMaxColor || c.z > kMaxColor)
            fail(key, "color components must be at most " + format(kMaxColor) +
                          " (the HDR buffers hold at most 65504)");
        return c;
    }

    static std::string describe(const json& value) {
        return value.is_array() ? "an array of " + std::to_string(value.size()) : typeName(value);
    }

    static std::string format(float x) {
        if (x != 0.0f && std::abs(x) < 1e-3f) {  // 1e-06, not 0.000001
            char text[32];
            std::snprintf(text, sizeof text, "%g", double(x));
            return text;
        }
        std::string s = std::to_string(x);
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') s.pop_back();
        return s;
    }

    // near and far of a perspective projection onto a 24-bit depth buffer.
    void checkDepthRange(float near, float far, const std::string& key) const {
        if (near < kMinNear)
            fail(childKey(key, "near"), "must be at least " + format(kMinNear) + " (depth precision ends below)");
        if (!(far > near)) fail(childKey(key, "far"), "must be greater than near (" + format(near) + ")");
        if (far > kMaxFar) fail(childKey(key, "far"), "must be at most " + format(kMaxFar));
        if (far / near > kMaxFarOverNear)
            fail(childKey(key, "far"), "is more than " + format(kMaxFarOverNear) + " times near (" + format(near) +
                                           "): the depth buffer cannot tell distances apart over that range");
    }

    Camera readCamera(const json& j, const std::string& key) const {
        expectObject(j, key);
        checkKeys(j, key, {"position", "target", "up", "fov_y", "near", "far"});
        Camera camera;
        if (const json* v = find(j, "position"))
            camera.position = vec3(*v, childKey(key, "position"));
        if (const json* v = find(j, "target")) camera.target = vec3(*v, childKey(key, "target"));
        if (const json* v = find(j, "up")) camera.up = vec3(*v, childKey(key, "up"));
        if (const json* v = find(j, "fov_y")) {
            camera.fov_y_deg = number(*v, childKey(key, "fov_y"));
            if (!(camera.fov_y_deg > 0.0f && camera.fov_y_deg < 180.0f))
                fail(childKey(key, "fov_y"), "expected degrees between 0 and 180 (exclusive)");
        }
        if (const json* v = find(j, "near"))
            camera.near = positiveNumber(*v, childKey(key, "near"));
        if (const json* v = find(j, "far")) camera.far = number(*v, childKey(key, "far"));
        checkDepthRange(camera.near, camera.far, key);

        // glm::lookAt needs a view direction and an up vector that is not along it.
        const glm::vec3 view = camera.target - camera.position;
        const float scale =
            std::max({1.0f, glm::length(camera.position), glm::length(camera.target)});
        if (glm::length(view) <= 1e-6f * scale)
            fail(childKey(key, "target"), "equals the camera position: there is no view direction");
        if (glm::length(camera.up) <= 1e-12f) fail(childKey(key, "up"), "is a zero vector");
        const float sine = glm::length(glm::cross(glm::normalize(view), glm::normalize(camera.up)));
        if (sine < 1e-4f)
            fail(childKey(key, "up"), "is parallel to the view direction (target - position)");
        return camera;
    }

    Environment readEnvironment(const json& j, const std::string& key) const {
        expectObject(j, key);
        checkKeys(j, key, {"color", "cubemap", "equirect"});
        const int given = (find(j, "color") ? 1 : 0) + (find(j, "cubemap") ? 1 : 0) + (find(j, "equirect") ? 1 : 0);
        if (given > 1) fail(key, "give one of \"color\", \"cubemap\" or \"equirect\", not several");
        Environment environment;
        if (const json* v = find(j, "color")) environment.color = color(*v, childKey(key, "color"));
        if (const json* v = find(j, "cubemap")) {
            const std::string cube_key = childKey(key, "cubemap");
            if (!v->is_array() || v->size() != 6)
                fail(cube_key, "expected an array of 6 image files in the order +X, -X, +Y, -Y, +Z, -Z, found " +
                                   describe(*v));
            environment.kind = EnvironmentKind::Cubemap;
            for (std::size_t i = 0; i < 6; ++i) {
                const std::string face_key = indexKey(cube_key, i);
                const std::string path = resolvePath(base_dir_, filePath((*v)[i], face_key));
                Image image;
                try {
                    image = readImage(path);
                } catch (const Error& e) {
                    fail(face_key, e.what());
                }
                if (image.width != image.height)
                    fail(face_key, path + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                       ": cube map faces must be square");
                if (i > 0 && image.width != environment.faces[0].width)
                    fail(face_key, path + " is " + std::to_string(image.width) + " pixels a side, face 0 is " +
                                       std::to_string(environment.faces[0].width) + ": faces must be of one size");
                environment.faces.push_back({image.width, image.height, std::move(image.rgba)});
            }
        }
        if (const json* v = find(j, "equirect")) {
            const std::string eq_key = childKey(key, "equirect");
            const std::string path = resolvePath(base_dir_, filePath(*v, eq_key));
            environment.kind = EnvironmentKind::Equirect;
            try {
                environment.equirect = readHdrImage(path);
            } catch (const Error& e) {
                fail(eq_key, e.what());
            }
        }
        return environment;
    }

    Probe readProbe(const json& j, const std::string& key, const Scene& scene, const Object& object) const {
        expectObject(j, key);
        checkKeys(j, key, {"resolution", "update", "near", "far", "box_projection"});
        Probe probe;
        if (const json* v = find(j, "resolution")) {
            probe.resolution = integer(*v, childKey(key, "resolution"));
            if (probe.resolution < 4 || probe.resolution > 2048)
                fail(childKey(key, "resolution"), "expected pixels a face side from 4 to 2048, got " +
                                                      std::to_string(probe.resolution));
        }
        if (const json* v = find(j, "update"))
            probe.update = choice<ProbeUpdate>(*v, childKey(key, "update"));
        if (const json* v = find(j, "near")) probe.near = positiveNumber(*v, childKey(key, "near"));
        if (const json* v = find(j, "far")) probe.far = number(*v, childKey(key, "far"));
        checkDepthRange(probe.near, probe.far, key);
        if (const json* v = find(j, "box_projection")) {
            const std::string box_key = childKey(key, "box_projection");
            expectObject(*v, box_key);
            checkKeys(*v, box_key, {"min", "max"});
            const json* lo = find(*v, "min");
            const json* hi = find(*v, "max");
            if (!lo || !hi) fail(box_key, "needs both \"min\" and \"max\" corners");
            probe.box.min = vec3(*lo, childKey(box_key, "min"));
            probe.box.max = vec3(*hi, childKey(box_key, "max"));
            probe.box_projection = true;
            const glm::vec3 c = scene.worldCentre(object);
            if (glm::any(glm::greaterThanEqual(probe.box.min, probe.box.max)))
                fail(box_key, "min must be less than max on every axis");
            if (glm::any(glm::lessThanEqual(c, probe.box.min)) || glm::any(glm::greaterThanEqual(c, probe.box.max)))
                fail(box_key, "the box does not contain the probe at " + object.name + "'s centre (" + format(c.x) +
                                  ", " + format(c.y) + ", " + format(c.z) + ")");
        }
        return probe;
    }

    Animation readAnimation(const json& j, const std::string& key) const {
        expectObject(j, key);
        checkKeys(j, key, {"rotate_deg_per_s", "orbit", "normal_scroll"});
        Animation a;
        if (const json* v = find(j, "rotate_deg_per_s")) a.rotate_deg_per_s = vec3(*v, childKey(key, "rotate_deg_per_s"));
        // UV units a second; the offset wraps (Scene::animate), so any rate stays precise.
        if (const json* v = find(j, "normal_scroll")) a.normal_scroll_per_s = vector<2>(*v, childKey(key, "normal_scroll"));
        if (const json* v = find(j, "orbit")) {
            const std::string orbit_key = childKey(key, "orbit");
            expectObject(*v, orbit_key);
            checkKeys(*v, orbit_key, {"center", "axis", "deg_per_s"});
            a.orbit = true;
            if (const json* c = find(*v, "center")) a.orbit_center = vec3(*c, childKey(orbit_key, "center"));
            if (const json* ax = find(*v, "axis")) {
                a.orbit_axis = vec3(*ax, childKey(orbit_key, "axis"));
                if (glm::length(a.orbit_axis) <= 1e-12f) fail(childKey(orbit_key, "axis"), "is a zero vector");
            }
            if (const json* d = find(*v, "deg_per_s")) a.orbit_deg_per_s = boundedNumber(*d, childKey(orbit_key, "deg_per_s"));
        }
        return a;
    }

    // KHR_lights_punctual's three kinds: point and spot at a position, directional and spot
    // along a direction; range and the cone only where the kind has them.
    Light readLight(const json& j, const std::string& key) const {
        expectObject(j, key);
        checkKeys(j, key, {"type", "position", "direction", "color", "intensity", "range", "inner_cone_deg",
                           "outer_cone_deg", "shadows"});
        Light light;
        const json* type = find(j, "type");
        if (!type)
            fail(childKey(key, "type"), "missing required key (\"point\", \"spot\" or \"directional\")");
        const std::string type_name = string(*type, childKey(key, "type"));
        if (type_name == "point") {
            light.type = LightType::Point;
        } else if (type_name == "spot") {
            light.type = LightType::Spot;
        } else if (type_name == "directional") {
            light.type = LightType::Directional;
        } else {
            fail(childKey(key, "type"), "unknown light type " + inQuotes(type_name) +
                                            "; expected \"point\", \"spot\" or \"directional\"");
        }
        const std::string a_light = "a " + type_name + " light";
        const bool has_direction = light.type != LightType::Point;
        if (light.positional()) {
            const json* position = find(j, "position");
            if (!position) fail(childKey(key, "position"), "missing required key for " + a_light);
            light.position = vec3(*position, childKey(key, "position"));
        } else if (find(j, "position")) {
            fail(childKey(key, "position"), "a directional light has a direction, not a position");
        }
        if (has_direction) {
            const json* direction = find(j, "direction");
            if (!direction) fail(childKey(key, "direction"), "missing required key for " + a_light);
            const glm::vec3 d = vec3(*direction, childKey(key, "direction"));
            if (glm::length(d) <= 1e-12f) fail(childKey(key, "direction"), "is a zero vector");
            light.direction = glm::normalize(d);
        } else if (find(j, "direction")) {
            fail(childKey(key, "direction"), "a point light has a position, not a direction");
        }
        if (const json* v = find(j, "range")) {
            const std::string range_key = childKey(key, "range");
            if (!light.positional())
                fail(range_key, "a directional light has no range (it lights everything equally)");
            light.range = positiveNumber(*v, range_key);
            expectSize(light.range, range_key, "the range");
        }
        for (const char* cone : {"inner_cone_deg", "outer_cone_deg"})
            if (find(j, cone) && light.type != LightType::Spot)
                fail(childKey(key, cone), std::string("only a spot light has a cone; ") + a_light + " has none");
        if (light.type == LightType::Spot) {
            // KHR_lights_punctual: 0 <= inner < outer <= π/2.
            if (const json* v = find(j, "outer_cone_deg")) {
                light.outer_cone_deg = number(*v, childKey(key, "outer_cone_deg"));
                if (!(light.outer_cone_deg > 0.0f && light.outer_cone_deg <= 90.0f))
                    fail(childKey(key, "outer_cone_deg"),
                         "expected degrees above 0 and at most 90 (the cone's half angle), found " +
                             format(light.outer_cone_deg));
            }
            if (const json* v = find(j, "inner_cone_deg")) {
                light.inner_cone_deg = number(*v, childKey(key, "inner_cone_deg"));
                if (!(light.inner_cone_deg >= 0.0f && light.inner_cone_deg < light.outer_cone_deg))
                    fail(childKey(key, "inner_cone_deg"),
                         "expected degrees from 0 to less than outer_cone_deg (" + format(light.outer_cone_deg) +
                             "), found " + format(light.inner_cone_deg));
            }
        }
        if (const json* v = find(j, "color")) light.color = color(*v, childKey(key, "color"));
        if (const json* v = find(j, "shadows")) light.cast_shadows = boolean(*v, childKey(key, "shadows"));
        if (const json* v = find(j, "intensity")) {
            light.intensity = nonNegativeNumber(*v, childKey(key, "intensity"));
            if (light.intensity > kMaxIntensity)
                fail(childKey(key, "intensity"), "must be at most " + format(kMaxIntensity) +
                                                     " (brighter overflows the tone map to black)");
        }
        return light;
    }

    Object readObject(const json& j, const std::string& key, Scene& scene) const {
        expectObject(j, key);
        checkKeys(j, key,
                  {"name", "shape", "size", "radius", "model", "scene", "transform", "material", "mirror",
                   "probe", "animate"});
        Object object;
        const json* name = find(j, "name");
        if (!name) fail(childKey(key, "name"), "missing required key (a unique, non-empty name)");
        object.name = string(*name, childKey(key, "name"));
        if (object.name.empty()) fail(childKey(key, "name"), "must not be empty");

        const json* shape = find(j, "shape");
        if (!shape)
            fail(childKey(key, "shape"), "missing required key (quad, box, sphere or mesh)");
        object.shape = string(*shape, childKey(key, "shape"));
        // Each shape's own parameter; the others' are errors (a radius on a box is a mistake).
        const std::map<std::string, std::string> parameter_of_shape = {
            {"quad", "size"}, {"box", "size"}, {"sphere", "radius"}, {"mesh", "model"}};
        // `scene` goes with `model` (a glTF's scene to import): a mesh's parameter too.
        const auto parameterOf = [&](const std::string& parameter) { return parameter == "scene" ? std::string("model") : parameter; };
        const auto own = parameter_of_shape.find(object.shape);
        if (own == parameter_of_shape.end())
            fail(childKey(key, "shape"), "unknown shape " + inQuotes(object.shape) +
                                             "; expected quad, box, sphere or mesh");
        for (const char* parameter : {"size", "radius", "model", "scene"})
            if (find(j, parameter) && own->second != parameterOf(parameter))
                fail(childKey(key, parameter), inQuotes(parameter) + " is not a parameter of a " +
                                                   object.shape + "; " + object.shape + " " +
                                                   inQuotes(object.name) + " takes " +
                                                   inQuotes(own->second));

        if (const json* v = find(j, "transform"))
            object.transform = readTransform(*v, childKey(key, "transform"));
        MaterialSettings material;
        if (const json* v = find(j, "material"))
            material = readMaterial(*v, childKey(key, "material"), scene);

        if (object.shape == "mesh") {
            object.parts = importMeshParts(j, key, scene);
            // The model brings its own materials; the scene's keys replace factors, textures stay.
            for (MeshPart& part : object.parts) material.applyTo(part.material);
        } else {
            Mesh mesh;
            if (object.shape == "quad") {
                glm::vec2 size{1.0f};
                if (const json* v = find(j, "size")) size = vector<2>(*v, childKey(key, "size"));
                if (!(size.x > 0.0f && size.y > 0.0f))
                    fail(childKey(key, "size"), "sizes must be greater than 0");
                for (int i = 0; i < 2; ++i) expectSize(size[i], childKey(key, "size"), "sizes");
                mesh = makeQuad(size);
            } else if (object.shape == "box") {
                glm::vec3 size{1.0f};
                if (const json* v = find(j, "size")) size = vec3(*v, childKey(key, "size"));
                if (!(size.x > 0.0f && size.y > 0.0f && size.z > 0.0f))
                    fail(childKey(key, "size"), "sizes must be greater than 0");
                for (int i = 0; i < 3; ++i) expectSize(size[i], childKey(key, "size"), "sizes");
                mesh = makeBox(size);
            } else {
                float radius = 0.5f;
                if (const json* v = find(j, "radius")) {
                    radius = positiveNumber(*v, childKey(key, "radius"));
                    expectSize(radius, childKey(key, "radius"), "the radius");
                }
                mesh = makeSphere(radius);
            }
            scene.meshes.push_back(std::move(mesh));
            MeshPart part;
            part.mesh = static_cast<int>(scene.meshes.size() - 1);
            // A mirror's base shows through at 1 − reflectivity on every level of a mirror
            // corridor: without a material of its own it is dark and smooth, so that deep
            // reflections stay clear rather than turning milky grey.
            if (find(j, "mirror") && !find(j, "material")) {
                part.material.color = glm::vec3(kMirrorBaseColor);
                part.material.roughness = kMirrorBaseRoughness;
            }
            material.applyTo(part.material);
            object.parts.push_back(part);
        }

        if (const json* v = find(j, "mirror")) {
            const std::string mirror_key = childKey(key, "mirror");
            object.mirror = readMirror(*v, mirror_key);
            // A texture mirror's blur defaults to its material's roughness, as a glossy floor's would.
            if (object.mirror->method == MirrorMethod::Texture && v->is_object() && !find(*v, "roughness") &&
                material.roughness) {
                object.mirror->roughness = *material.roughness;
                if (!find(*v, "guard_band") && object.mirror->roughness > 0.0f) object.mirror->guard_band = 0.1f;
            }
            PlaneFitFailure why{};
            const std::optional<Plane> plane = fitPlane(scene, object, &why);
            if (!plane && why == PlaneFitFailure::NoArea)
                fail(mirror_key, object.name + " is degenerate (its " + object.shape +
                                     " has zero area): a mirror needs flat geometry with an area");
            if (!plane)
                fail(mirror_key, object.name + " is not planar (it is a " + object.shape +
                                     "): a mirror needs flat geometry, a quad or a mesh whose "
                                     "triangles all lie in one plane");
            object.mirror->local_plane = *plane;
        }
        object.rest_transform = object.transform;
        if (const json* v = find(j, "probe")) object.probe = readProbe(*v, childKey(key, "probe"), scene, object);
        if (const json* v = find(j, "animate")) object.animation = readAnimation(*v, childKey(key, "animate"));
        return object;
    }

    // A mesh object's parts: its `model` (`key` is the object's), `scene` choosing a glTF's scene.
    std::vector<MeshPart> importMeshParts(const json& j, const std::string& object_key,
                                          Scene& scene) const {
        const std::string key = childKey(object_key, "model");
        const json* model = find(j, "model");
        if (!model) fail(key, "missing required key for a mesh (a .gltf, .glb or .obj file)");
        const std::string relative = filePath(*model, key);
        // `scene`: which of a glTF's scenes (glTF 2.0 §3.5.1); without it the file's `scene`.
        int gltf_scene = -1;
        const std::string scene_key = childKey(object_key, "scene");
        if (const json* v = find(j, "scene")) {
            gltf_scene = integer(*v, scene_key);
            if (gltf_scene < 0) fail(scene_key, "expected a scene index of 0 or more, got " + std::to_string(gltf_scene));
        }
        // importModel checks the format, the file and its contents; its message names the file.
        try {
            return importModel(resolvePath(base_dir_, relative), scene, warnOnStderr, nullptr, gltf_scene);
        } catch (const NoSuchGltfScene& e) {
            fail(scene_key, e.reason());
        } catch (const Error& e) {
            fail(key, e.what());
        }
    }

    Transform readTransform(const json& j, const std::string& key) const {
        expectObject(j, key);
        checkKeys(j, key, {"translate", "rotate", "scale"});
        Transform transform;
        if (const json* v = find(j, "translate"))
            transform.translate = vec3(*v, childKey(key, "translate"));
        if (const json* v = find(j, "rotate"))
            transform.rotate_deg = vec3(*v, childKey(key, "rotate"));
        if (const json* v = find(j, "scale")) {
            const std::string scale_key = childKey(key, "scale");
            if (v->is_number()) {
                transform.scale = glm::vec3(number(*v, scale_key));
            } else if (v->is_array()) {
                transform.scale = vec3(*v, scale_key);
            } else {
                fail(scale_key,
                     "expected a number or an array of 3 numbers, found " + typeName(*v));
            }
            // Negative scales mirror the object and are allowed; zero flattens it away.
            if (transform.scale.x == 0.0f || transform.scale.y == 0.0f || transform.scale.z == 0.0f)
                fail(scale_key, "a zero scale component makes a zero-size object");
            for (int i = 0; i < 3; ++i) expectSize(transform.scale[i], scale_key, "scale components");
        }
        return transform;
    }

    MaterialSettings readMaterial(const json& j, const std::string& key, Scene& scene) const {
        expectObject(j, key);
        checkKeys(j, key, {"color", "metallic", "roughness", "emissive", "unlit", "double_sided", "normal_texture",
                           "normal_scale", "uv_scale", "alpha", "alpha_mode", "alpha_cutoff", "ior", "clearcoat",
                           "clearcoat_roughness"});
        MaterialSettings m;
        if (const json* v = find(j, "color")) m.color = color(*v, childKey(key, "color"));
        if (const json* v = find(j, "metallic"))
            m.metallic = numberInRange(*v, childKey(key, "metallic"), 0, 1);
        if (const json* v = find(j, "roughness"))
            m.roughness = numberInRange(*v, childKey(key, "roughness"), 0, 1);
        if (const json* v = find(j, "emissive")) m.emissive = color(*v, childKey(key, "emissive"));
        if (const json* v = find(j, "unlit")) m.unlit = boolean(*v, childKey(key, "unlit"));
        if (const json* v = find(j, "double_sided"))
            m.double_sided = boolean(*v, childKey(key, "double_sided"));
        if (const json* v = find(j, "normal_texture")) {
            const std::string texture_key = childKey(key, "normal_texture");
            scene.textures.push_back(readNormalMap(resolvePath(base_dir_, filePath(*v, texture_key)), texture_key));
            m.normal_texture = static_cast<int>(scene.textures.size()) - 1;
        }
        if (const json* v = find(j, "normal_scale"))
            m.normal_scale = numberInRange(*v, childKey(key, "normal_scale"), 0, 10);
        if (const json* v = find(j, "uv_scale")) {
            const std::string scale_key = childKey(key, "uv_scale");
            const glm::vec2 scale = v->is_number() ? glm::vec2(number(*v, scale_key)) : vector<2>(*v, scale_key);
            if (!(scale.x > 0.0f && scale.y > 0.0f && scale.x <= 1e4f && scale.y <= 1e4f))
                fail(scale_key, "expected a number or [u, v] above 0 and at most 10000 (how often textures repeat)");
            m.uv_scale = scale;
        }
        // glTF's alphaMode, KHR_materials_ior and KHR_materials_clearcoat (docs/scene-format.md).
        if (const json* v = find(j, "alpha")) m.alpha = numberInRange(*v, childKey(key, "alpha"), 0, 1);
        if (const json* v = find(j, "alpha_mode")) m.alpha_mode = choice<AlphaMode>(*v, childKey(key, "alpha_mode"));
        if (const json* v = find(j, "alpha_cutoff"))
            m.alpha_cutoff = numberInRange(*v, childKey(key, "alpha_cutoff"), 0, 1);
        if (const json* v = find(j, "ior")) m.ior = numberInRange(*v, childKey(key, "ior"), 1, 10);
        if (const json* v = find(j, "clearcoat")) m.clearcoat = numberInRange(*v, childKey(key, "clearcoat"), 0, 1);
        if (const json* v = find(j, "clearcoat_roughness"))
            m.clearcoat_roughness = numberInRange(*v, childKey(key, "clearcoat_roughness"), 0, 1);
        return m;
    }

    // A tangent-space normal map is an 8-bit RGB image (glTF 2.0 §3.9.3); HDR and EXR images are
    // radiance, not normals, and are refused by name before anything is decoded.
    Image readNormalMap(const std::string& path, const std::string& key) const {
        std::string extension = path.substr(std::min(path.size(), path.find_last_of('.')));
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (extension == ".hdr" || extension == ".exr" || extension == ".pic")
            fail(key, path + " is an HDR image; a normal map is an 8-bit RGB image (PNG, JPEG, BMP or TGA)");
        try {
            return readImage(path);
        } catch (const Error& e) {
            fail(key, std::string(e.what()) + " (a normal map is an 8-bit RGB image: PNG, JPEG, BMP or TGA)");
        }
    }

    Mirror readMirror(const json& j, const std::string& key) const {
        expectObject(j, key);
        checkKeys(j, key, {"reflectivity", "tint", "two_sided", "fresnel", "method", "resolution_scale", "roughness",
                           "blur", "distortion", "guard_band"});
        Mirror mirror;
        if (const json* v = find(j, "method")) mirror.method = choice<MirrorMethod>(*v, childKey(key, "method"));
        // What only an offscreen texture can do: named, so that a stencil mirror does not
        // silently ignore it.
        const auto texture_only = [&](const char* name) {
            if (mirror.method != MirrorMethod::Texture)
                fail(childKey(key, name), std::string(schema::kNeedsTextureMethod));
            return childKey(key, name);
        };
        if (const json* v = find(j, "resolution_scale")) {
            const std::string scale_key = texture_only("resolution_scale");
            mirror.resolution_scale = number(*v, scale_key);
            if (!(mirror.resolution_scale > 0.0f && mirror.resolution_scale <= 1.0f))
                fail(scale_key, "expected a number above 0 and at most 1 (the reflection's pixels per screen pixel: "
                                "1, 0.5, 0.25), found " + format(mirror.resolution_scale));
        }
        if (const json* v = find(j, "roughness"))
            mirror.roughness = numberInRange(*v, texture_only("roughness"), 0, 1);
        if (const json* v = find(j, "blur")) mirror.blur = choice<MirrorBlur>(*v, texture_only("blur"));
        if (const json* v = find(j, "distortion"))
            mirror.distortion = numberInRange(*v, texture_only("distortion"), 0, 4);
        // By default a margin only where lookups leave the rectangle: blurred or bent ones.
        if (mirror.method == MirrorMethod::Texture && (mirror.roughness > 0.0f || mirror.distortion > 0.0f))
            mirror.guard_band = 0.1f;
        if (const json* v = find(j, "guard_band"))
            mirror.guard_band = numberInRange(*v, texture_only("guard_band"), 0, 1);
        if (const json* v = find(j, "reflectivity"))
            mirror.reflectivity = numberInRange(*v, childKey(key, "reflectivity"), 0, 1);
        if (const json* v = find(j, "tint")) mirror.tint = color(*v, childKey(key, "tint"));
        if (const json* v = find(j, "two_sided"))
            mirror.two_sided = boolean(*v, childKey(key, "two_sided"));
        if (const json* v = find(j, "fresnel"))
            mirror.fresnel = boolean(*v, childKey(key, "fresnel"));
        return mirror;
    }

    // Each key and its kind, range and names come from the schema (speculum/schema.hpp).
    RenderOptions readRender(const json& j, const std::string& key) const {
        expectObject(j, key);
        std::vector<std::string_view> known;
        for (const schema::RenderSwitch& s : schema::renderSwitches()) known.push_back(s.key);
        checkKeys(j, key, known);
        RenderOptions r;
        for (const schema::RenderSwitch& s : schema::renderSwitches()) {
            const json* v = find(j, std::string(s.key).c_str());
            if (!v) continue;
            const std::string switch_key = childKey(key, s.key);
            std::visit([&](auto field) { readSwitch(s, *v, switch_key, r.*field); }, s.field);
        }
        return r;
    }

    void readSwitch(const schema::RenderSwitch&, const json& v, const std::string& key, bool& out) const {
        out = boolean(v, key);
    }

    void readSwitch(const schema::RenderSwitch& s, const json& v, const std::string& key, int& out) const {
        const int x = integer(v, key);
        if (s.kind == schema::SwitchKind::IntRange && (x < s.min || x > s.max))
            fail(key, "expected an integer from " + std::to_string(s.min) + " to " + std::to_string(s.max));
        if (s.kind == schema::SwitchKind::IntChoice &&
            std::none_of(s.int_values.begin(), s.int_values.end(), [x](const auto& n) { return n.value == x; })) {
            fail(key, "expected " + schema::allowedValues(s));
        }
        out = x;
    }

    void readSwitch(const schema::RenderSwitch& s, const json& v, const std::string& key, float& out) const {
        const float x = number(v, key);
        if (s.min_exclusive ? !(x > s.fmin && x <= s.fmax) : !(x >= s.fmin && x <= s.fmax))
            fail(key, std::string("expected a number ") + (s.min_exclusive ? "above " : "from ") + format(s.fmin) +
                          (s.min_exclusive ? " and at most " : " to ") + format(s.fmax) + ", found " + format(x));
        out = x;
    }

    template <typename Enum>
    void readSwitch(const schema::RenderSwitch&, const json& v, const std::string& key, Enum& out) const {
        out = choice<Enum>(v, key);
    }

    std::string source_;
    std::string base_dir_;
};

}  // namespace

Scene readScene(const json& root, const std::string& source, const std::string& base_dir) {
    return SceneReader(source, base_dir).read(root);
}

}  // namespace speculum
