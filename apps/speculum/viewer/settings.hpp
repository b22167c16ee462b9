// The viewer's editable values, named by the scene file's dotted keys ("render.stencil",
// "objects.wall_mirror.mirror.tint", "objects.suzanne.transform.rotate", "camera.fov_y",
// "objects.chrome_ball.probe.resolution", "objects.chrome_ball.probe.box_projection.min",
// "objects.floor_mirror.mirror.roughness").
// The panel and the event script both change the scene through setSetting(), so that a script
// exercises exactly what a click in the panel does. No GL, no ImGui.
#pragma once

#include <span>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "speculum/scene.hpp"
#include "speculum/schema.hpp"

namespace speculum::viewer {

enum class Widget { Check, Slider, Drag, Color, Choice };

struct Setting {
    std::string key;    // dotted path, as in a scene file
    std::string label;  // for the panel
    std::variant<bool*, int*, float*, glm::vec3*, ClipMode*, ProbeMode*, ProbeUpdate*, DebugView*, MirrorMethod*,
                 MirrorBlur*>
        value;
    Widget widget = Widget::Drag;
    float min = 0.0f, max = 0.0f;  // for sliders and drags; min == max: unbounded
};

// Every field of RenderOptions, from the library's schema (speculum/schema.hpp), in its order.
std::vector<Setting> renderSettings(RenderOptions& options);
// The schema entry of a "render.*" setting; null for any other.
const schema::RenderSwitch* renderSwitch(const Setting& setting);
// The values an integer setting is limited to (render.msaa: 1, 2, 4, 8), with panel labels;
// empty when it takes a range.
std::span<const schema::IntValue> intChoices(const Setting& setting);
// A mirror's reflectivity, tint, two_sided, fresnel, method and the texture method's
// resolution_scale, roughness, blur, distortion, guard_band; `prefix` is "objects.NAME.mirror".
std::vector<Setting> mirrorSettings(Mirror& mirror, const std::string& prefix);
// Whether a setting is one only a texture mirror has (the loader refuses it on a stencil mirror,
// and so does setSetting; the panel greys it out).
bool needsTextureMethod(const Setting& setting);
// The panel's resolution_scale choices (1, 1/2, 1/4); a value from the file shows as is.
inline constexpr float kResolutionScales[] = {1.0f, 0.5f, 0.25f};
// A probe's resolution, update mode, near, far, box projection on/off and the box's corners
// (box_projection.min, box_projection.max); `prefix` is "objects.NAME.probe".
std::vector<Setting> probeSettings(Probe& probe, const std::string& prefix);
// translate, rotate, scale; `prefix` is "objects.NAME.transform".
std::vector<Setting> transformSettings(Transform& transform, const std::string& prefix);
// position, target, fov_y, near, far.
std::vector<Setting> cameraSettings(Camera& camera);

// Finds `key` among the settings of `scene` and assigns `value` (JSON: true, 0.5, [1,0,0],
// "oblique"), checking its type and range. Throws speculum::Error(key, reason) when the key is
// unknown or the value does not fit, or when a texture-only mirror key is set on a stencil
// mirror (the loader's message). Switching a mirror to "stencil" keeps its texture values. An
// animated object's transform keys set its rest_transform (the pose at time 0, as in the file);
// Scene::animate() then poses it.
void setSetting(Scene& scene, const std::string& key, const nlohmann::json& value);

// A choice among named values (an enum setting): the names the scene file uses, labels for the
// panel, the current value's index, and assignment by index. Empty/-1 for other settings.
std::vector<std::string> choiceNames(const Setting& setting);
std::vector<std::string> choiceLabels(const Setting& setting);
int choiceIndex(const Setting& setting);
void setChoiceIndex(const Setting& setting, int index);

// The current value of a setting as JSON, for messages and tests.
nlohmann::json settingValue(const Setting& setting);

// The camera as a scene file's "camera" entry, pasteable into a scene file.
std::string cameraJson(const Camera& camera);

}  // namespace speculum::viewer
