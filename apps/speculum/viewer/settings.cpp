// The viewer's editable values and the one function that changes them.
#include "viewer/settings.hpp"

#include <cmath>
#include <cstdio>

#include "speculum/error.hpp"

namespace speculum::viewer {

namespace {

using nlohmann::json;

const char* clipModeName(ClipMode mode) { return mode == ClipMode::Oblique ? "oblique" : "clip_distance"; }

float number(const json& v, const std::string& key) {
    if (!v.is_number()) throw Error("", key, "expected a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw Error("", key, "expected a finite number");
    return static_cast<float>(d);
}

glm::vec3 vec3(const json& v, const std::string& key, bool scalar_allowed) {
    if (scalar_allowed && v.is_number()) return glm::vec3(number(v, key));
    if (!v.is_array() || v.size() != 3) throw Error("", key, "expected [x, y, z], got " + v.dump());
    return {number(v[0], key), number(v[1], key), number(v[2], key)};
}

void checkRange(const Setting& s, float x) {
    if (s.min < s.max && (x < s.min || x > s.max)) {
        char range[64];
        std::snprintf(range, sizeof range, "expected a value from %g to %g", double(s.min), double(s.max));
        throw Error("", s.key, std::string(range) + ", got " + std::to_string(x));
    }
}

void assign(const Setting& s, const json& v) {
    if (auto* b = std::get_if<bool*>(&s.value)) {
        if (!v.is_boolean()) throw Error("", s.key, "expected true or false, got " + v.dump());
        **b = v.get<bool>();
    } else if (auto* i = std::get_if<int*>(&s.value)) {
        if (!v.is_number_integer()) throw Error("", s.key, "expected an integer, got " + v.dump());
        const int x = v.get<int>();
        checkRange(s, float(x));
        if (s.key == "render.msaa" && x != 1 && x != 2 && x != 4 && x != 8)
            throw Error("", s.key, "expected 1, 2, 4 or 8 samples per pixel");
        **i = x;
    } else if (auto* f = std::get_if<float*>(&s.value)) {
        const float x = number(v, s.key);
        checkRange(s, x);
        **f = x;
    } else if (auto* c = std::get_if<glm::vec3*>(&s.value)) {
        const glm::vec3 x = vec3(v, s.key, s.key.ends_with(".scale"));
        for (int k = 0; k < 3; ++k) checkRange(s, x[k]);
        **c = x;
    } else if (auto* m = std::get_if<ClipMode*>(&s.value)) {
        if (v == "clip_distance") **m = ClipMode::ClipDistance;
        else if (v == "oblique") **m = ClipMode::Oblique;
        else throw Error("", s.key, "expected \"clip_distance\" or \"oblique\", got " + v.dump());
    }
}

std::string str(float x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", double(x));
    return buf;
}

std::string str(glm::vec3 v) { return "[" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + "]"; }

}  // namespace

std::vector<Setting> renderSettings(RenderOptions& o) {
    const std::string p = "render.";
    return {
        {p + "reflections", "reflections", &o.reflections, Widget::Check},
        {p + "stencil", "stencil", &o.stencil, Widget::Check},
        {p + "clip_plane", "clip plane", &o.clip_plane, Widget::Check},
        {p + "clip_mode", "clip mode", &o.clip_mode, Widget::Choice},
        {p + "flip_winding", "flip winding", &o.flip_winding, Widget::Check},
        {p + "blend", "blend", &o.blend, Widget::Check},
        {p + "reflect_lights", "reflect lights", &o.reflect_lights, Widget::Check},
        {p + "cull", "cull", &o.cull, Widget::Check},
        {p + "scissor", "scissor", &o.scissor, Widget::Check},
        {p + "max_depth", "max depth", &o.max_depth, Widget::Slider, 0.0f, 8.0f},
        {p + "msaa", "msaa", &o.msaa, Widget::Choice, 1.0f, 8.0f},
    };
}

std::vector<Setting> mirrorSettings(Mirror& m, const std::string& prefix) {
    const std::string p = prefix + ".";
    return {
        {p + "reflectivity", "reflectivity", &m.reflectivity, Widget::Slider, 0.0f, 1.0f},
        {p + "tint", "tint", &m.tint, Widget::Color, 0.0f, 1.0f},
        {p + "two_sided", "two sided", &m.two_sided, Widget::Check},
        {p + "fresnel", "fresnel", &m.fresnel, Widget::Check},
    };
}

std::vector<Setting> transformSettings(Transform& t, const std::string& prefix) {
    const std::string p = prefix + ".";
    return {
        {p + "translate", "translate", &t.translate, Widget::Drag},
        {p + "rotate", "rotate (deg)", &t.rotate_deg, Widget::Drag, -360.0f, 360.0f},
        {p + "scale", "scale", &t.scale, Widget::Drag, 1e-4f, 1e4f},
    };
}

std::vector<Setting> cameraSettings(Camera& c) {
    return {
        {"camera.position", "position", &c.position, Widget::Drag},
        {"camera.target", "target", &c.target, Widget::Drag},
        {"camera.fov_y", "fov y (deg)", &c.fov_y_deg, Widget::Slider, 5.0f, 150.0f},
        {"camera.near", "near", &c.near, Widget::Drag, 1e-4f, 1e3f},
        {"camera.far", "far", &c.far, Widget::Drag, 1e-2f, 1e6f},
    };
}

void setSetting(Scene& scene, const std::string& key, const json& value) {
    std::vector<Setting> candidates;
    if (key.starts_with("render.")) {
        candidates = renderSettings(scene.render);
    } else if (key.starts_with("camera.")) {
        candidates = cameraSettings(scene.camera);
    } else if (key.starts_with("objects.")) {
        // objects.NAME.(mirror|transform).FIELD; NAME may hold dots, so split from the right.
        const std::size_t field_dot = key.rfind('.');
        const std::size_t group_dot = field_dot == std::string::npos ? field_dot : key.rfind('.', field_dot - 1);
        if (group_dot == std::string::npos || group_dot <= 8)
            throw Error("", key, "expected objects.NAME.mirror.FIELD or objects.NAME.transform.FIELD");
        const std::string name = key.substr(8, group_dot - 8);
        const std::string group = key.substr(group_dot + 1, field_dot - group_dot - 1);
        Object* object = nullptr;
        for (Object& o : scene.objects)
            if (o.name == name) object = &o;
        if (!object) throw Error("", key, "no object named \"" + name + "\"");
        const std::string prefix = "objects." + name + "." + group;
        if (group == "transform") {
            candidates = transformSettings(object->transform, prefix);
        } else if (group == "mirror") {
            if (!object->mirror) throw Error("", key, name + " is not a mirror");
            candidates = mirrorSettings(*object->mirror, prefix);
        } else {
            throw Error("", key, "expected mirror or transform after the object's name, got \"" + group + "\"");
        }
    }
    for (const Setting& s : candidates)
        if (s.key == key) return assign(s, value);
    throw Error("", key, "not a setting the viewer can change");
}

json settingValue(const Setting& s) {
    if (auto* b = std::get_if<bool*>(&s.value)) return **b;
    if (auto* i = std::get_if<int*>(&s.value)) return **i;
    if (auto* f = std::get_if<float*>(&s.value)) return **f;
    if (auto* c = std::get_if<glm::vec3*>(&s.value)) return json::array({(*c)->x, (*c)->y, (*c)->z});
    return clipModeName(**std::get_if<ClipMode*>(&s.value));
}

std::string cameraJson(const Camera& c) {
    return "\"camera\": {\"position\": " + str(c.position) + ", \"target\": " + str(c.target) +
           ", \"up\": " + str(c.up) + ",\n           \"fov_y\": " + str(c.fov_y_deg) + ", \"near\": " + str(c.near) +
           ", \"far\": " + str(c.far) + "}";
}

}  // namespace speculum::viewer
