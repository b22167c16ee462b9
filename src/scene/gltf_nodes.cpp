// glTF cameras (glTF 2.0 §3.10) and KHR_lights_punctual lights placed by the node hierarchy.
#include "scene/gltf_nodes.hpp"

#include <cmath>
#include <cstddef>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "shaders/common.glsl"
#include "speculum/error.hpp"

namespace speculum {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string item(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

// glTF 2.0 §3.5.2: a node's matrix, or T · R · S from its translation, rotation and scale.
glm::dmat4 localMatrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3) m = glm::translate(m, glm::make_vec3(node.translation.data()));
    if (node.rotation.size() == 4)  // stored (x, y, z, w); glm's constructor takes w first
        m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.scale.size() == 3) m = glm::scale(m, glm::make_vec3(node.scale.data()));
    return m;
}

// Where a node's local axis points in world space; the node's scale does not matter.
glm::vec3 worldAxis(const glm::dmat4& world, glm::dvec3 local) {
    const glm::dvec3 v = glm::dmat3(world) * local;
    const double length = glm::length(v);
    return length > 0.0 && std::isfinite(length) ? glm::vec3(v / length) : glm::vec3(0.0f);
}

class NodeReader {
public:
    NodeReader(const tinygltf::Model& model, const std::string& path) : model_(model), path_(path) {}

    ModelNodes run(const std::vector<int>& roots) {
        struct Pending {
            int node;
            glm::dmat4 parent;
        };
        std::vector<Pending> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
        std::map<int, ModelCamera> cameras;  // by glTF index: the first node that places each
        std::vector<std::pair<Light, std::string>> lights;
        while (!stack.empty()) {
            const Pending pending = stack.back();
            stack.pop_back();
            const tinygltf::Node& node = model_.nodes.at(std::size_t(pending.node));
            const std::string key = item("nodes", std::size_t(pending.node));
            const glm::dmat4 world = pending.parent * localMatrix(node);
            if (node.camera >= 0 && !cameras.count(node.camera)) cameras[node.camera] = camera(node, key, world);
            if (const int light = lightOf(node, key); light >= 0) lights.push_back(placeLight(light, node, world));
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, world});
        }

        ModelNodes out;
        for (auto& [index, c] : cameras) out.cameras.push_back(std::move(c));
        for (std::size_t i = 0; i < model_.cameras.size(); ++i)
            if (!cameras.count(int(i)))
                out.warnings.push_back(Error(path_, item("cameras", i), "no node places this camera; it cannot be chosen").what());
        const std::size_t limit = std::size_t(gpu::kMaxLights);
        for (std::size_t i = 0; i < lights.size(); ++i) {
            if (i < limit) {
                out.lights.push_back(lights[i].first);
                out.light_names.push_back(lights[i].second);
            }
        }
        if (lights.size() > limit) {
            std::string dropped;
            for (std::size_t i = limit; i < lights.size(); ++i)
                dropped += (dropped.empty() ? "" : ", ") + (lights[i].second.empty() ? "unnamed" : lights[i].second);
            out.warnings.push_back(Error(path_, "extensions.KHR_lights_punctual",
                                         "the nodes place " + std::to_string(lights.size()) +
                                             " lights; the renderer lights with at most " + std::to_string(limit) +
                                             ", so the first " + std::to_string(limit) +
                                             " in node order are used and these are not: " + dropped)
                                       .what());
        }
        return out;
    }

private:
    [[noreturn]] void fail(const std::string& key, const std::string& reason) const { throw Error(path_, key, reason); }

    // glTF 2.0 §3.10.1: a camera looks along its node's −Z with +Y up; §5.12: yfov in radians,
    // znear > 0, zfar > znear or absent (infinite). aspectRatio is not used: the image's wins.
    ModelCamera camera(const tinygltf::Node& node, const std::string& node_key, const glm::dmat4& world) const {
        if (std::size_t(node.camera) >= model_.cameras.size())
            fail(node_key + ".camera", "camera " + std::to_string(node.camera) + " does not exist (the file has " +
                                           std::to_string(model_.cameras.size()) + " cameras)");
        const tinygltf::Camera& src = model_.cameras[std::size_t(node.camera)];
        const std::string key = item("cameras", std::size_t(node.camera));
        ModelCamera c;
        c.index = node.camera;
        c.name = src.name;
        c.node_name = node.name;
        if (src.type == "orthographic") {
            c.orthographic = true;
            return c;
        }
        if (src.type != "perspective")
            fail(key + ".type", "'" + src.type + "': expected \"perspective\" or \"orthographic\"");
        const tinygltf::PerspectiveCamera& p = src.perspective;
        if (!(p.yfov > 0.0 && p.yfov < kPi))
            fail(key + ".perspective.yfov", "must be radians above 0 and below pi, found " + std::to_string(p.yfov));
        if (!(p.znear > 0.0) || !std::isfinite(p.znear))
            fail(key + ".perspective.znear", "must be greater than 0, found " + std::to_string(p.znear));
        if (p.zfar != 0.0 && !(p.zfar > p.znear && std::isfinite(p.zfar)))
            fail(key + ".perspective.zfar", "must be greater than znear (" + std::to_string(p.znear) + ")");
        const glm::vec3 position = glm::vec3(world[3]);
        const glm::vec3 forward = worldAxis(world, {0.0, 0.0, -1.0});
        const glm::vec3 up = worldAxis(world, {0.0, 1.0, 0.0});
        if (glm::length(forward) == 0.0f || glm::length(up) == 0.0f || !std::isfinite(position.x + position.y + position.z))
            fail(node_key, "the transform of camera " + std::to_string(node.camera) + "'s node is degenerate");
        c.camera.position = position;
        c.camera.target = position + forward;
        c.camera.up = up;
        c.camera.fov_y_deg = static_cast<float>(p.yfov * 180.0 / kPi);
        c.camera.near = static_cast<float>(p.znear);
        c.infinite_far = p.zfar == 0.0;
        if (!c.infinite_far) c.camera.far = static_cast<float>(p.zfar);
        return c;
    }

    // KHR_lights_punctual: a node names its light in extensions.KHR_lights_punctual.light.
    int lightOf(const tinygltf::Node& node, const std::string& node_key) const {
        const auto ext = node.extensions.find("KHR_lights_punctual");
        if (ext == node.extensions.end()) return -1;
        const std::string key = node_key + ".extensions.KHR_lights_punctual.light";
        if (!ext->second.IsObject() || !ext->second.Has("light") || !ext->second.Get("light").IsNumber())
            fail(key, "expected the index of a light");
        const double index = ext->second.Get("light").GetNumberAsDouble();
        if (index != std::floor(index) || index < 0 || index >= double(model_.lights.size()))
            fail(key, "light " + std::to_string(index) + " does not exist (the file has " +
                          std::to_string(model_.lights.size()) + " lights)");
        return static_cast<int>(index);
    }

    // The extension's units are Speculum's: candela for point and spot lights, lux for
    // directional ones; a light shines along its node's −Z.
    std::pair<Light, std::string> placeLight(int index, const tinygltf::Node& node, const glm::dmat4& world) const {
        const tinygltf::Light& src = model_.lights[std::size_t(index)];
        const std::string key = "extensions.KHR_lights_punctual." + item("lights", std::size_t(index));
        Light light;
        if (src.type == "point") light.type = LightType::Point;
        else if (src.type == "spot") light.type = LightType::Spot;
        else if (src.type == "directional") light.type = LightType::Directional;
        else fail(key + ".type", "'" + src.type + "': expected \"point\", \"spot\" or \"directional\"");
        if (!src.color.empty()) {
            if (src.color.size() != 3) fail(key + ".color", "expected 3 numbers");
            for (int i = 0; i < 3; ++i)
                if (!(src.color[std::size_t(i)] >= 0.0 && src.color[std::size_t(i)] <= 1e4))
                    fail(key + ".color", "components must be from 0 to 10000");
            light.color = glm::vec3(float(src.color[0]), float(src.color[1]), float(src.color[2]));
        }
        if (!(src.intensity >= 0.0 && src.intensity <= 1e6))
            fail(key + ".intensity", "must be from 0 to 1000000, found " + std::to_string(src.intensity));
        light.intensity = static_cast<float>(src.intensity);
        // tinygltf reads an absent range as 0; the extension requires a given one to be above 0.
        if (src.range < 0.0 || !std::isfinite(src.range)) fail(key + ".range", "must be greater than 0");
        if (light.positional()) light.range = static_cast<float>(src.range);
        if (light.type == LightType::Spot) {
            const double inner = src.spot.innerConeAngle, outer = src.spot.outerConeAngle;
            if (!(outer > 0.0 && outer <= kPi / 2.0 + 1e-9))
                fail(key + ".spot.outerConeAngle", "must be radians above 0 and at most pi/2, found " + std::to_string(outer));
            if (!(inner >= 0.0 && inner < outer))
                fail(key + ".spot.innerConeAngle", "must be radians from 0 to less than outerConeAngle (" +
                                                      std::to_string(outer) + "), found " + std::to_string(inner));
            light.inner_cone_deg = static_cast<float>(inner * 180.0 / kPi);
            light.outer_cone_deg = std::min(90.0f, static_cast<float>(outer * 180.0 / kPi));
        }
        light.position = glm::vec3(world[3]);
        light.direction = worldAxis(world, {0.0, 0.0, -1.0});
        if (light.type != LightType::Point && glm::length(light.direction) == 0.0f)
            fail(item("nodes", std::size_t(&node - model_.nodes.data())), "the transform of a light's node is degenerate");
        return {light, src.name.empty() ? node.name : src.name};
    }

    const tinygltf::Model& model_;
    const std::string& path_;
};

}  // namespace

ModelNodes readGltfNodes(const tinygltf::Model& model, const std::vector<int>& roots, const std::string& path) {
    return NodeReader(model, path).run(roots);
}

}  // namespace speculum
