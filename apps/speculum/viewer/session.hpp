// What the viewer is showing and every way it can change: the scene, the camera, the selection,
// reloads from disk, dropped models and scene time. The panel, the controls and the event script all edit
// through this class. No GL: the loop uploads when needsUpload() says so.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "speculum/model_scene.hpp"
#include "speculum/scene.hpp"
#include "viewer/camera_controller.hpp"
#include "viewer/scene_watch.hpp"

namespace speculum::viewer {

class Session {
public:
    // Loads the scene (the built-in default when `scene_file` is empty). Throws speculum::Error
    // when the first load fails: with nothing to show, the front end reports and exits.
    // A model file (.gltf, .glb, .obj) is shown in the scene built around it, with `model`'s
    // camera and floor (speculum/model_scene.hpp).
    Session(std::string scene_file, std::vector<std::string> overrides, ModelSceneOptions model = {});

    // The scene to render this frame, the controller's camera in it.
    const Scene& scene();
    CameraController& camera() { return camera_; }
    const CameraController& camera() const { return camera_; }

    // The one path by which values change (panel widgets and `set` script lines): a dotted key of
    // the scene file and a JSON value. camera.* keys move the controller's camera. Throws
    // speculum::Error for an unknown key or a bad value.
    void set(const std::string& key, const nlohmann::json& value);

    int selected() const { return selected_; }
    const Object* selectedObject() const;
    void select(int index);             // -1: none
    void select(const std::string& name);  // throws speculum::Error when no object has the name
    // Selects the nearest object under a window pixel of a width × height view (none: clears).
    void pick(glm::vec2 pixel, int width, int height);
    // Frames the selected object (all objects when none is selected).
    void frameSelected();

    // Polls the scene file and its models at most every `interval`; reloads when one changed.
    // Returns true when a reload was attempted.
    bool pollFiles(std::chrono::steady_clock::time_point now,
                   std::chrono::milliseconds interval = std::chrono::milliseconds(500));
    // Reloads now, keeping the camera and the selection (by name). A failure keeps the previous
    // scene and records the message in loadError().
    void reload();
    const std::string& loadError() const { return load_error_; }
    int reloadAttempts() const { return reload_attempts_; }
    const std::string& sceneFile() const { return scene_file_; }
    const SceneWatcher& watcher() const { return watcher_; }

    // Adds a .glb/.gltf/.obj model in front of the camera, about a metre across, selected.
    // Throws speculum::Error for another file type or a broken model.
    void addModel(const std::string& path);

    // True once after the meshes or textures changed (a reload, a drop).
    bool takeUploadRequest();

    // Scene time, in seconds from 0: the scene is posed by Scene::animate() at time(), kept
    // across reloads. Playing at the start when any object has an `animate` block.
    double time() const { return time_; }
    bool playing() const { return playing_; }
    bool animated() const;  // any object with an `animate` block
    // Poses the scene at `seconds` (≥ 0); throws speculum::Error for a negative or non-finite time.
    void setTime(double seconds);
    void setPlaying(bool playing) { playing_ = playing; }
    // Moves time on by `seconds` while playing (the frame's wall-clock delta).
    void advance(double seconds);

private:
    Scene load() const;

    std::string scene_file_;
    std::vector<std::string> overrides_;
    ModelSceneOptions model_;
    Scene scene_;
    CameraController camera_;
    SceneWatcher watcher_;
    int selected_ = -1;
    std::string load_error_;
    int reload_attempts_ = 0;
    bool needs_upload_ = true;
    double time_ = 0.0;
    bool playing_ = false;
    std::chrono::steady_clock::time_point last_poll_{};
};

}  // namespace speculum::viewer
