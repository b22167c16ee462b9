// Polling the scene file and its models for changes.
#include "viewer/scene_watch.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace speculum::viewer {

namespace fs = std::filesystem;

std::vector<std::string> modelFilesOf(const std::string& scene_path) {
    std::ifstream in(scene_path, std::ios::binary);
    if (!in) return {};
    std::ostringstream text;
    text << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, /* allow_exceptions= */ false);
    std::vector<std::string> out;
    if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array()) return out;
    const fs::path base = fs::path(scene_path).parent_path();
    for (const auto& o : j["objects"]) {
        if (!o.is_object() || !o.contains("model") || !o["model"].is_string()) continue;
        const std::string model = o["model"].get<std::string>();
        if (model.starts_with("builtin:")) continue;
        std::string path = (base / model).lexically_normal().string();
        // A .gltf names its buffers and images; they change with it, and its own time is enough
        // for most exporters, which rewrite the .gltf last.
        out.push_back(std::move(path));
    }
    return out;
}

SceneWatcher::SceneWatcher(std::string scene_path) : scene_path_(std::move(scene_path)) { refresh(); }

SceneWatcher::Stamp SceneWatcher::stamp(const std::string& path) {
    std::error_code ec;
    Stamp s;
    const auto time = fs::last_write_time(path, ec);
    if (ec) return s;
    s.time = time;
    s.size = fs::file_size(path, ec);
    return s;
}

void SceneWatcher::readModelList() {
    files_.clear();
    if (scene_path_.empty()) return;
    files_.push_back(scene_path_);
    for (std::string& m : modelFilesOf(scene_path_)) files_.push_back(std::move(m));
}

void SceneWatcher::refresh() {
    readModelList();
    stamps_.clear();
    for (const std::string& f : files_) stamps_.push_back(stamp(f));
}

bool SceneWatcher::changed() {
    bool any = false;
    for (std::size_t i = 0; i < files_.size(); ++i) any = any || !(stamp(files_[i]) == stamps_[i]);
    if (any) refresh();
    return any;
}

}  // namespace speculum::viewer
