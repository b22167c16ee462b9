// Watches a scene file and the model files it names for changes on disk, by polling their
// modification times and sizes (no inotify: works the same on every platform). No GL.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace speculum::viewer {

class SceneWatcher {
public:
    SceneWatcher() = default;
    explicit SceneWatcher(std::string scene_path);

    // True when any watched file changed (appeared, vanished, new time or size) since the last
    // call or since refresh(). Re-reads the scene file's model list when it did.
    bool changed();
    // Takes the files' current state as the reference and re-reads the model list.
    void refresh();

    const std::vector<std::string>& files() const { return files_; }

private:
    struct Stamp {
        std::optional<std::filesystem::file_time_type> time;
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stamp(const std::string& path);
    void readModelList();

    std::string scene_path_;
    std::vector<std::string> files_;  // the scene first, then its models
    std::vector<Stamp> stamps_;
};

// The model files a scene file names ("model" keys of its objects, resolved against the file's
// directory); empty when the file is not valid JSON.
std::vector<std::string> modelFilesOf(const std::string& scene_path);

}  // namespace speculum::viewer
