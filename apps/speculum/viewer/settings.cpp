// The viewer's editable values and the one function that changes them.
#include "viewer/settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string_view>
#include <type_traits>

#include "speculum/error.hpp"
#include "viewer/camera_controller.hpp"

namespace speculum::viewer {

namespace {

using nlohmann::json;

constexpr std::string_view kRenderPrefix = "render.";

// The named values of each enum setting, from the library's schema.
template <class E>
std::span<const schema::EnumName<E>> choices(E*) {
    return schema::enumSchema(E{}).names;
}

template <class T>
constexpr bool kIsChoice = std::is_enum_v<std::remove_pointer_t<T>>;

// Calls f(pointer, table) for an enum setting; false for any other.
template <class F>
bool visitChoice(const Setting& s, F&& f) {
    return std::visit(
        [&](auto* p) {
            if constexpr (kIsChoice<decltype(p)>) {
                f(p, choices(p));
                return true;
            } else {
                return false;
            }
        },
        s.value);
}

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
        const std::span<const schema::IntValue> allowed = intChoices(s);
        if (!allowed.empty() && std::none_of(allowed.begin(), allowed.end(), [x](const auto& n) { return n.value == x; }))
            throw Error("", s.key, "expected " + schema::allowedValues(*renderSwitch(s)));
        **i = x;
    } else if (auto* f = std::get_if<float*>(&s.value)) {
        const float x = number(v, s.key);
        checkRange(s, x);
        // A range open at its minimum (render.ssr_thickness: above 0), as the loader has it.
        if (const schema::RenderSwitch* sw = renderSwitch(s); sw && sw->min_exclusive && !(x > sw->fmin))
            throw Error("", s.key, "expected a number above " + std::to_string(sw->fmin) + ", got " + std::to_string(x));
        **f = x;
    } else if (auto* c = std::get_if<glm::vec3*>(&s.value)) {
        const glm::vec3 x = vec3(v, s.key, s.key.ends_with(".scale"));
        for (int k = 0; k < 3; ++k) checkRange(s, x[k]);
        **c = x;
    } else {
        visitChoice(s, [&](auto* e, auto table) {
            std::string expected;
            for (const auto& option : table) {
                if (v == std::string(option.name)) {
                    *e = option.value;
                    return;
                }
                expected += std::string(expected.empty() ? "" : " or ") + "\"" + std::string(option.name) + "\"";
            }
            throw Error("", s.key, "expected " + expected + ", got " + v.dump());
        });
    }
}

// The object `key` names: the longest object name that "objects." + name + "." starts the key
// with (names may hold dots). Null when none does.
Object* objectForKey(Scene& scene, const std::string& key) {
    Object* best = nullptr;
    for (Object& o : scene.objects) {
        const std::string head = "objects." + o.name + ".";
        if (key.starts_with(head) && (!best || o.name.size() > best->name.size())) best = &o;
    }
    return best;
}


// The field a mirror key names ("roughness" of "objects.floor.mirror.roughness").
std::string_view mirrorField(const std::string& key) {
    const std::size_t at = key.rfind(".mirror.");
    return at == std::string::npos ? std::string_view() : std::string_view(key).substr(at + 8);
}

// A mirror setting on `mirror`, as the loader checks it: texture-only keys need the texture
// method, resolution_scale lies in (0, 1]. The first blur or bend gives a mirror without a
// margin the loader's default one (0.1), so that the edited mirror draws as the file would.
void assignMirror(const Setting& s, const nlohmann::json& v, Mirror& mirror) {
    if (needsTextureMethod(s) && mirror.method != MirrorMethod::Texture) throw Error("", s.key, std::string(schema::kNeedsTextureMethod));
    if (mirrorField(s.key) == "resolution_scale") {
        const float x = number(v, s.key);
        if (!(x > 0.0f && x <= 1.0f))
            throw Error("", s.key, "expected a number above 0 and at most 1 (the reflection's pixels per screen pixel: "
                                   "1, 0.5, 0.25), found " + v.dump());
    }
    const Mirror before = mirror;
    assign(s, v);
    const bool was_sharp = before.roughness == 0.0f && before.distortion == 0.0f;
    const bool now_sharp = mirror.roughness == 0.0f && mirror.distortion == 0.0f;
    if (was_sharp && !now_sharp && mirror.guard_band == 0.0f) mirror.guard_band = 0.1f;
}

bool validBox(const Aabb& b) { return !glm::any(glm::greaterThanEqual(b.min, b.max)); }

// After a probe setting changed: a box turned on without corners gets the scene's bounds (the
// room around the probe, widened to hold it); corners that cross, or near ≥ far, are refused.
void checkProbe(const Scene& scene, const Object& object, Probe& probe, const Probe& before, const std::string& key) {
    if (probe.near >= probe.far) {
        probe = before;
        throw Error("", key, "the probe's near distance must be less than its far distance");
    }
    if (!probe.box_projection) return;
    if (key.ends_with(".box_projection") && !validBox(probe.box)) {
        Aabb box;
        for (const Object& o : scene.objects) {
            const Aabb b = transformBox(scene.objectBounds(o), o.modelMatrix());
            if (!b.empty()) {
                box.extend(b.min);
                box.extend(b.max);
            }
        }
        const glm::vec3 c = scene.worldCentre(object);
        box.extend(c - glm::vec3(0.5f));
        box.extend(c + glm::vec3(0.5f));
        probe.box = box;
    }
    if (!validBox(probe.box)) {
        probe = before;
        throw Error("", key, "the box's min must be less than its max on every axis");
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
    std::vector<Setting> out;
    for (const schema::RenderSwitch& sw : schema::renderSwitches()) {
        Setting s{std::string(kRenderPrefix) + std::string(sw.key), std::string(sw.label), {}, Widget::Check};
        std::visit([&](auto field) { s.value = &(o.*field); }, sw.field);
        if (sw.kind == schema::SwitchKind::IntRange) {
            s.widget = Widget::Slider;
            s.min = float(sw.min);
            s.max = float(sw.max);
        } else if (sw.kind == schema::SwitchKind::IntChoice) {
            s.widget = Widget::Choice;
            s.min = float(sw.int_values.front().value);
            s.max = float(sw.int_values.back().value);
        } else if (sw.kind == schema::SwitchKind::Enum) {
            s.widget = Widget::Choice;
        } else if (sw.kind == schema::SwitchKind::FloatRange) {
            s.widget = Widget::Slider;
            s.min = sw.fmin;
            s.max = sw.fmax;
        }
        out.push_back(std::move(s));
    }
    return out;
}

const schema::RenderSwitch* renderSwitch(const Setting& s) {
    if (!s.key.starts_with(kRenderPrefix)) return nullptr;
    return schema::findRenderSwitch(std::string_view(s.key).substr(kRenderPrefix.size()));
}

std::span<const schema::IntValue> intChoices(const Setting& s) {
    const schema::RenderSwitch* sw = renderSwitch(s);
    if (!sw || sw->kind != schema::SwitchKind::IntChoice) return {};
    return sw->int_values;
}

std::vector<Setting> mirrorSettings(Mirror& m, const std::string& prefix) {
    const std::string p = prefix + ".";
    return {
        {p + "reflectivity", "reflectivity", &m.reflectivity, Widget::Slider, 0.0f, 1.0f},
        {p + "tint", "tint", &m.tint, Widget::Color, 0.0f, 1.0f},
        {p + "two_sided", "two sided", &m.two_sided, Widget::Check},
        {p + "fresnel", "fresnel", &m.fresnel, Widget::Check},
        {p + "method", "method", &m.method, Widget::Choice},
        // (0, 1]: 0 is refused by assignMirror, as the loader refuses it.
        {p + "resolution_scale", "resolution", &m.resolution_scale, Widget::Choice, 0.0f, 1.0f},
        {p + "roughness", "roughness", &m.roughness, Widget::Slider, 0.0f, 1.0f},
        {p + "blur", "blur", &m.blur, Widget::Choice},
        {p + "distortion", "distortion", &m.distortion, Widget::Slider, 0.0f, 4.0f},
        {p + "guard_band", "guard band", &m.guard_band, Widget::Slider, 0.0f, 1.0f},
    };
}

bool needsTextureMethod(const Setting& s) {
    if (s.key.find(".mirror.") == std::string::npos) return false;
    const std::string_view field = mirrorField(s.key);
    return std::any_of(std::begin(schema::kTextureMirrorKeys), std::end(schema::kTextureMirrorKeys),
                       [&](std::string_view k) { return field == k; });
}

std::vector<Setting> probeSettings(Probe& probe, const std::string& prefix) {
    const std::string p = prefix + ".";
    return {
        {p + "resolution", "resolution", &probe.resolution, Widget::Choice, 4.0f, 2048.0f},
        {p + "update", "update", &probe.update, Widget::Choice},
        {p + "near", "near", &probe.near, Widget::Drag, 1e-4f, 1e3f},
        {p + "far", "far", &probe.far, Widget::Drag, 1e-2f, 1e6f},
        {p + "box_projection", "box projection", &probe.box_projection, Widget::Check},
        {p + "box_projection.min", "box min", &probe.box.min, Widget::Drag},
        {p + "box_projection.max", "box max", &probe.box.max, Widget::Drag},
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
        // objects.NAME.(mirror|transform|probe).FIELD; NAME may hold dots, so it is matched
        // against the scene's names, the longest first.
        Object* object = objectForKey(scene, key);
        if (!object) {
            const std::size_t dot = key.find('.', 8);
            throw Error("", key, "no object named \"" + key.substr(8, dot == std::string::npos ? dot : dot - 8) + "\"");
        }
        const std::string& name = object->name;
        const std::string rest = key.substr(8 + name.size() + 1);
        const std::string group = rest.substr(0, rest.find('.'));
        const std::string prefix = "objects." + name + "." + group;
        if (group == "transform") {
            // The file's transform is the pose at time 0: an animated object's is edited there
            // (its pose follows at the next Scene::animate()), any other's in place.
            if (object->animation) {
                candidates = transformSettings(object->rest_transform, prefix);
            } else {
                for (const Setting& s : transformSettings(object->transform, prefix)) {
                    if (s.key != key) continue;
                    assign(s, value);
                    object->rest_transform = object->transform;
                    return;
                }
                throw Error("", key, "not a setting the viewer can change");
            }
        } else if (group == "mirror") {
            if (!object->mirror) throw Error("", key, name + " is not a mirror");
            for (const Setting& s : mirrorSettings(*object->mirror, prefix))
                if (s.key == key) return assignMirror(s, value, *object->mirror);
            throw Error("", key, "not a setting the viewer can change");
        } else if (group == "probe") {
            if (!object->probe) throw Error("", key, name + " has no probe");
            const Probe before = *object->probe;
            for (const Setting& s : probeSettings(*object->probe, prefix)) {
                if (s.key != key) continue;
                assign(s, value);
                checkProbe(scene, *object, *object->probe, before, key);
                return;
            }
            throw Error("", key, "not a setting the viewer can change");
        } else {
            throw Error("", key, "expected mirror, transform or probe after the object's name, got \"" + group + "\"");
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
    json out;
    visitChoice(s, [&](auto* e, auto table) {
        for (const auto& c : table)
            if (c.value == *e) out = std::string(c.name);
    });
    return out;
}

std::vector<std::string> choiceNames(const Setting& s) {
    std::vector<std::string> out;
    visitChoice(s, [&](auto*, auto table) {
        for (const auto& c : table) out.emplace_back(c.name);
    });
    return out;
}

std::vector<std::string> choiceLabels(const Setting& s) {
    std::vector<std::string> out;
    visitChoice(s, [&](auto*, auto table) {
        for (const auto& c : table) out.emplace_back(c.label);
    });
    return out;
}

int choiceIndex(const Setting& s) {
    int index = -1;
    visitChoice(s, [&](auto* e, auto table) {
        for (std::size_t i = 0; i < table.size(); ++i)
            if (table[i].value == *e) index = int(i);
    });
    return index;
}

void setChoiceIndex(const Setting& s, int index) {
    visitChoice(s, [&](auto* e, auto table) {
        if (index >= 0 && std::size_t(index) < table.size()) *e = table[std::size_t(index)].value;
    });
}

std::string cameraJson(const Camera& c) {
    return "\"camera\": {\"position\": " + str(c.position) + ", \"target\": " + str(c.target) +
           ", \"up\": " + str(c.up) + ",\n           \"fov_y\": " + str(c.fov_y_deg) + ", \"near\": " + str(c.near) +
           ", \"far\": " + str(c.far) + "}";
}

}  // namespace speculum::viewer
