// A model file as the scene: the document modelSceneJson writes around it, then the ordinary
// loader (so that `--set`, the checks and the messages are those of any scene file).
#include "speculum/model_scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "scene/files.hpp"
#include "scene/gltf_nodes.hpp"
#include "scene/model_import.hpp"
#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"

namespace speculum {
namespace {

using nlohmann::json;

// The bundled environment, embedded in the library (src/CMakeLists.txt) so that an installed
// speculum needs no asset directory.
constexpr const char* kEnvironment = "builtin:/environments/venice_sunset_1k.hdr";

// The framing camera: a 45° vertical field of view, 15° above the model's centre, from the +z
// side (glTF's front, §3.4), far enough that the bounding sphere fits with a margin, aimed a
// little below the centre to leave room for the reflection.
constexpr float kFramingFovDeg = 45.0f;
constexpr float kFramingElevationDeg = 15.0f;
constexpr float kFramingMargin = 1.3f;
constexpr float kFramingDrop = 0.25f;  // bounding radii below the centre
// The floor: a square this many bounding radii a side, under the model by a thousandth of the
// radius, so that faces lying at the lowest point do not fight the floor for depth.
constexpr float kFloorRadii = 6.0f;
constexpr float kFloorGap = 1e-3f;
// The key light when the file has none: directional, from above, left and front, at the key
// light's intensity in docs/scene-format.md's table.
const glm::vec3 kKeyDirection{-0.4f, -1.0f, -0.6f};
constexpr float kKeyIntensity = 2.5f;

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string cameraLabel(const ModelCamera& c) {
    std::string label = std::to_string(c.index);
    const std::string& name = c.name.empty() ? c.node_name : c.name;
    if (!name.empty()) label += " (\"" + name + "\")";
    return label;
}

std::string cameraList(const ModelNodes& nodes) {
    if (nodes.cameras.empty()) return "the file places no cameras";
    std::string list;
    for (const ModelCamera& c : nodes.cameras)
        list += (list.empty() ? "" : ", ") + cameraLabel(c) + (c.orthographic ? " orthographic" : "");
    return "the file's cameras: " + list;
}

// The camera `wanted` names (an index into `cameras`, else a camera's or its node's name).
const ModelCamera& chooseCamera(const ModelNodes& nodes, const std::string& wanted, const std::string& path) {
    const bool is_index = !wanted.empty() && wanted.size() < 10 &&
                          std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); });
    const ModelCamera* found = nullptr;
    for (const ModelCamera& c : nodes.cameras)
        if (is_index ? c.index == std::stoi(wanted) : (c.name == wanted || c.node_name == wanted)) {
            found = &c;
            break;
        }
    if (!found)
        throw Error("--camera", "", path + " has no camera " + (is_index ? wanted : "named \"" + wanted + "\"") + "; " +
                                        cameraList(nodes));
    if (found->orthographic)
        throw Error("--camera", "", path + ": camera " + cameraLabel(*found) +
                                        " is orthographic; Speculum's cameras are perspective only");
    return *found;
}

json cameraJson(const Camera& c) {
    return {{"position", vec(c.position)}, {"target", vec(c.target)}, {"up", vec(c.up)},
            {"fov_y", c.fov_y_deg},        {"near", c.near},          {"far", c.far}};
}

json lightJson(const Light& l) {
    json j = {{"color", vec(l.color)}, {"intensity", l.intensity}};
    j["type"] = l.type == LightType::Point ? "point" : l.type == LightType::Spot ? "spot" : "directional";
    if (l.positional()) j["position"] = vec(l.position);
    if (l.type != LightType::Point) j["direction"] = vec(l.direction);
    if (l.positional() && l.range > 0.0f) j["range"] = l.range;
    if (l.type == LightType::Spot) {
        j["inner_cone_deg"] = l.inner_cone_deg;
        j["outer_cone_deg"] = l.outer_cone_deg;
    }
    return j;
}

}  // namespace

bool isModelFile(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".gltf" || ext == ".glb" || ext == ".obj";
}

FloorKind parseFloorKind(const std::string& text) {
    if (text == "mirror") return FloorKind::Mirror;
    if (text == "plain") return FloorKind::Plain;
    if (text == "none") return FloorKind::None;
    throw Error("--floor", "", "unknown floor \"" + text + "\"; expected \"mirror\", \"plain\" or \"none\"");
}

std::string modelSceneJson(const std::string& path, const ModelSceneOptions& options) {
    // The model is read here for its bounds, cameras and lights, and again by the loader from the
    // document: its warnings are left to that second reading, so that each is said once.
    Scene scratch;
    ModelNodes nodes;
    Object model;
    try {
        model.parts = importModel(path, scratch, [](const std::string&) {}, &nodes, options.scene);
    } catch (const NoSuchGltfScene& e) {
        throw Error("--scene", "", e.reason());
    }
    for (const std::string& w : nodes.warnings) warnOnStderr(w);
    const Aabb bounds = scratch.objectBounds(model);
    const glm::vec3 centre = 0.5f * (bounds.min + bounds.max);
    const float radius = std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-3f);

    if (!options.camera.empty() && lowerExtension(path) == ".obj")
        throw Error("--camera", "", path + " is an OBJ file, which holds no cameras");
    const ModelCamera* chosen = nullptr;
    if (!options.camera.empty()) {
        chosen = &chooseCamera(nodes, options.camera, path);
    } else {
        for (const ModelCamera& c : nodes.cameras)
            if (!c.orthographic) {
                chosen = &c;
                break;
            }
        if (!chosen && !nodes.cameras.empty())
            warnOnStderr(path + ": the file's cameras are orthographic, which Speculum cannot show (perspective "
                                "only); a camera framing the model is used");
    }

    Camera camera;
    if (chosen) {
        camera = chosen->camera;
        // zfar absent is an infinite projection (§3.10.2): bounded here past the floor's far edge.
        if (chosen->infinite_far)
            camera.far = std::clamp(2.0f * (glm::distance(camera.position, centre) + kFloorRadii * radius),
                                    10.0f * camera.near, 1e6f * camera.near);
        // Files ask for more than a depth buffer holds (2CylinderEngine: znear 0.05, zfar 10⁶);
        // the scene format refuses far/near over 10⁷, so the model's scene takes the nearer far.
        if (camera.far > 1e6f * camera.near) {
            const float far = 1e6f * camera.near;
            warnOnStderr(path + ": camera " + std::to_string(chosen->index) + ": zfar/znear is " +
                         std::to_string(camera.far / camera.near) + ", more than a depth buffer holds; far set to " +
                         std::to_string(far));
            camera.far = far;
        }
    } else {
        const float distance = kFramingMargin * radius / std::sin(glm::radians(kFramingFovDeg / 2.0f));
        const float elevation = glm::radians(kFramingElevationDeg);
        camera.position = centre + distance * glm::vec3(0.0f, std::sin(elevation), std::cos(elevation));
        camera.target = centre - glm::vec3(0.0f, kFramingDrop * radius, 0.0f);
        camera.up = {0.0f, 1.0f, 0.0f};
        camera.fov_y_deg = kFramingFovDeg;
        camera.near = 0.02f * distance;
        camera.far = 2.0f * (distance + kFloorRadii * radius);
    }

    json document = {{"camera", cameraJson(camera)}, {"environment", {{"equirect", kEnvironment}}}};
    json lights = json::array();
    for (const Light& l : nodes.lights) lights.push_back(lightJson(l));
    if (lights.empty())
        lights.push_back({{"type", "directional"}, {"direction", vec(kKeyDirection)}, {"intensity", kKeyIntensity}});
    document["lights"] = lights;
    json objects = json::array();
    json model_object = {{"name", "model"}, {"shape", "mesh"}, {"model", std::filesystem::path(path).filename().string()}};
    if (options.scene >= 0) model_object["scene"] = options.scene;
    objects.push_back(model_object);
    if (options.floor != FloorKind::None) {
        const float side = kFloorRadii * radius;
        json floor = {{"name", "floor"},
                      {"shape", "quad"},
                      {"size", {side, side}},
                      {"transform",
                       {{"translate", vec({centre.x, bounds.min.y - kFloorGap * radius, centre.z})},
                        {"rotate", {-90, 0, 0}}}}};
        if (options.floor == FloorKind::Mirror)
            floor["mirror"] = {{"reflectivity", 0.8}};  // its base: a mirror's default, dark and smooth
        else
            floor["material"] = {{"color", {0.5, 0.5, 0.5}}, {"roughness", 0.8}};
        objects.push_back(floor);
    }
    document["objects"] = objects;
    // A model shows its own shape best with its shadows (render.shadows is off by default).
    document["render"] = {{"shadows", true}};
    return document.dump(2);
}

Scene loadModelScene(const std::string& path, const ModelSceneOptions& options,
                     const std::vector<std::string>& overrides) {
    if (!isModelFile(path))
        throw Error(path, "", "not a model file (expected .gltf, .glb or .obj)");
    if (!fileExists(path)) throw Error(path, "", "model file not found");
    return parseScene(modelSceneJson(path, options), path, parentDirectory(path), overrides);
}

}  // namespace speculum
