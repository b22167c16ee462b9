// The viewer's scene, camera, selection, reloads and drops.
#include "viewer/session.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "speculum/error.hpp"
#include "speculum/model_scene.hpp"
#include "speculum/scene_loader.hpp"
#include "viewer/settings.hpp"

namespace speculum::viewer {

namespace fs = std::filesystem;

Session::Session(std::string scene_file, std::vector<std::string> overrides, ModelSceneOptions model)
    : scene_file_(std::move(scene_file)), overrides_(std::move(overrides)), model_(std::move(model)) {
    scene_ = load();
    camera_ = CameraController(scene_.camera);
    if (!scene_file_.empty()) watcher_ = SceneWatcher(scene_file_);
    playing_ = animated();
}

Scene Session::load() const {
    if (scene_file_.empty()) return loadDefaultScene(overrides_);
    if (isModelFile(scene_file_)) return loadModelScene(scene_file_, model_, overrides_);
    return loadScene(scene_file_, overrides_);
}

const Scene& Session::scene() {
    scene_.camera = camera_.camera();
    return scene_;
}

void Session::set(const std::string& key, const nlohmann::json& value) {
    if (key.starts_with("camera.")) {
        Scene& s = scene_;
        s.camera = camera_.camera();
        setSetting(s, key, value);
        camera_.setCamera(s.camera);
        return;
    }
    setSetting(scene_, key, value);
    // An animated object's transform keys edit its pose at time 0; show the pose at time().
    if (key.starts_with("objects.")) scene_.animate(time_);
}

bool Session::animated() const {
    return std::any_of(scene_.objects.begin(), scene_.objects.end(), [](const Object& o) { return o.animation.has_value(); });
}

void Session::setTime(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0)
        throw Error("", "", "expected a time in seconds, 0 or more, got " + std::to_string(seconds));
    time_ = seconds;
    scene_.animate(time_);
}

void Session::advance(double seconds) {
    if (playing_ && seconds > 0.0) setTime(time_ + seconds);
}

const Object* Session::selectedObject() const {
    return selected_ >= 0 && selected_ < int(scene_.objects.size()) ? &scene_.objects[std::size_t(selected_)] : nullptr;
}

void Session::select(int index) { selected_ = index >= 0 && index < int(scene_.objects.size()) ? index : -1; }

void Session::select(const std::string& name) {
    for (std::size_t i = 0; i < scene_.objects.size(); ++i)
        if (scene_.objects[i].name == name) return select(int(i));
    throw Error("", "", "no object named \"" + name + "\"");
}

void Session::pick(glm::vec2 pixel, int width, int height) {
    const Ray ray = rayThroughPixel(camera_.camera(), width, height, pixel);
    float best = 1e30f;
    int hit = -1;
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
        const Object& o = scene_.objects[i];
        if (auto t = intersect(ray, scene_.objectBounds(o), o.modelMatrix()); t && *t < best) {
            best = *t;
            hit = int(i);
        }
    }
    select(hit);
}

void Session::frameSelected() {
    Aabb box;
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
        if (selected_ >= 0 && int(i) != selected_) continue;
        const Object& o = scene_.objects[i];
        const Aabb b = transformBox(scene_.objectBounds(o), o.modelMatrix());
        if (!b.empty()) {
            box.extend(b.min);
            box.extend(b.max);
        }
    }
    camera_.frame(box);
}

bool Session::pollFiles(std::chrono::steady_clock::time_point now, std::chrono::milliseconds interval) {
    if (scene_file_.empty() || now - last_poll_ < interval) return false;
    last_poll_ = now;
    if (!watcher_.changed()) return false;
    reload();
    return true;
}

void Session::reload() {
    ++reload_attempts_;
    try {
        Scene fresh = load();
        const std::string selected_name = selectedObject() ? selectedObject()->name : "";
        // The camera stays where the user put it; the file's camera becomes the reset target.
        camera_.setHome(fresh.camera);
        scene_ = std::move(fresh);
        scene_.animate(time_);  // the file's poses are those at time 0
        selected_ = -1;
        for (std::size_t i = 0; i < scene_.objects.size(); ++i)
            if (scene_.objects[i].name == selected_name) selected_ = int(i);
        load_error_.clear();
        needs_upload_ = true;
        std::fprintf(stdout, "speculum view: reloaded %s\n", scene_file_.c_str());
    } catch (const Error& e) {
        load_error_ = e.what();
        std::fprintf(stdout, "speculum view: reload failed, still showing the previous scene: %s\n", e.what());
    }
    std::fflush(stdout);
    watcher_.refresh();
}

void Session::addModel(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext != ".glb" && ext != ".gltf" && ext != ".obj")
        throw Error(path, "", "only .glb, .gltf and .obj models can be dropped");

    // The scene loader imports the model, exactly as a scene file naming it would.
    std::string name = fs::path(path).stem().string();
    for (int n = 2; scene_.find(name); ++n) name = fs::path(path).stem().string() + "_" + std::to_string(n);
    const nlohmann::json doc = {{"objects", {{{"name", name}, {"shape", "mesh"}, {"model", fs::absolute(path).string()}}}}};
    Scene dropped = parseScene(doc.dump(), path, fs::absolute(path).parent_path().string());

    // Merge: meshes and textures appended, the parts' indices moved along.
    const int mesh_base = int(scene_.meshes.size()), texture_base = int(scene_.textures.size());
    for (Mesh& m : dropped.meshes) scene_.meshes.push_back(std::move(m));
    // Samplers by texture index: the scene's padded with defaults to its textures, then the model's.
    scene_.samplers.resize(scene_.textures.size());
    for (std::size_t i = 0; i < dropped.textures.size(); ++i) scene_.samplers.push_back(dropped.sampler(int(i)));
    for (Image& t : dropped.textures) scene_.textures.push_back(std::move(t));
    Object object = std::move(dropped.objects.front());
    for (MeshPart& part : object.parts) {
        part.mesh += mesh_base;
        if (part.material.base_color_texture >= 0) part.material.base_color_texture += texture_base;
        if (part.material.metallic_roughness_texture >= 0) part.material.metallic_roughness_texture += texture_base;
    }

    // About a metre across, centred in front of the camera at the orbit distance (1 to 10 m).
    const Aabb bounds = scene_.objectBounds(object);
    const float extent = bounds.empty() ? 1.0f : std::max(glm::length(bounds.max - bounds.min), 1e-6f);
    const float scale = (extent > 3.0f || extent < 0.2f) ? 1.0f / extent : 1.0f;
    const Camera cam = camera_.camera();
    const glm::vec3 point = cam.position + camera_.forward() * std::clamp(camera_.distance(), 1.0f, 10.0f);
    const glm::vec3 centre = bounds.empty() ? glm::vec3(0.0f) : 0.5f * (bounds.min + bounds.max);
    object.transform.scale = glm::vec3(scale);
    object.transform.translate = point - scale * centre;
    object.rest_transform = object.transform;
    scene_.objects.push_back(std::move(object));
    selected_ = int(scene_.objects.size()) - 1;
    needs_upload_ = true;
    std::fprintf(stdout, "speculum view: added %s as \"%s\"\n", path.c_str(), name.c_str());
    std::fflush(stdout);
}

bool Session::takeUploadRequest() { return std::exchange(needs_upload_, false); }

}  // namespace speculum::viewer
