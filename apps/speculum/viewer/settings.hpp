// The viewer's editable values, named by the scene file's dotted keys ("render.stencil",
// "objects.wall_mirror.mirror.tint", "objects.suzanne.transform.rotate", "camera.fov_y").
// The panel and the event script both change the scene through setSetting(), so that a script
// exercises exactly what a click in the panel does. No GL, no ImGui.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "speculum/scene.hpp"

namespace speculum::viewer {

enum class Widget { Check, Slider, Drag, Color, Choice };

struct Setting {
    std::string key;    // dotted path, as in a scene file
    std::string label;  // for the panel
    std::variant<bool*, int*, float*, glm::vec3*, ClipMode*> value;
    Widget widget = Widget::Drag;
    float min = 0.0f, max = 0.0f;  // for sliders and drags; min == max: unbounded
};

// Every field of RenderOptions, in panel order.
std::vector<Setting> renderSettings(RenderOptions& options);
// A mirror's reflectivity, tint, two_sided, fresnel; `prefix` is "objects.NAME.mirror".
std::vector<Setting> mirrorSettings(Mirror& mirror, const std::string& prefix);
// translate, rotate, scale; `prefix` is "objects.NAME.transform".
std::vector<Setting> transformSettings(Transform& transform, const std::string& prefix);
// position, target, fov_y, near, far.
std::vector<Setting> cameraSettings(Camera& camera);

// Finds `key` among the settings of `scene` and assigns `value` (JSON: true, 0.5, [1,0,0],
// "oblique"), checking its type and range. Throws speculum::Error(key, reason) when the key is
// unknown or the value does not fit.
void setSetting(Scene& scene, const std::string& key, const nlohmann::json& value);

// The current value of a setting as JSON, for messages and tests.
nlohmann::json settingValue(const Setting& setting);

// The camera as a scene file's "camera" entry, pasteable into a scene file.
std::string cameraJson(const Camera& camera);

}  // namespace speculum::viewer
