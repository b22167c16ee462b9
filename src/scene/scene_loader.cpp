// Scene files: the public entry points. JSON text to a document (scene/json_document), `--set`
// overrides applied to it (scene/overrides) so that they pass the same validation, and the
// validated Scene built from it (scene/scene_reader); format in docs/scene-format.md.
#include "speculum/scene_loader.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "resources/resources.hpp"
#include "scene/files.hpp"
#include "scene/json_document.hpp"
#include "scene/overrides.hpp"
#include "scene/scene_reader.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

constexpr const char* kDefaultSceneResource = "default_scene.json";

std::string defaultSceneSource() { return std::string(kBuiltinPrefix) + kDefaultSceneResource; }

Resource defaultSceneResource() {
    const std::optional<Resource> resource = findResource(kDefaultSceneResource);
    if (!resource)
        throw Error(defaultSceneSource(), "", "the default scene is not embedded in this build");
    return *resource;
}

}  // namespace

Scene parseScene(const std::string& json_text, const std::string& source_name,
                 const std::string& base_dir, const std::vector<std::string>& overrides) {
    nlohmann::json document = scene_json::parseDocument(json_text, source_name);
    for (const std::string& assignment : overrides) scene_json::applyOverride(document, assignment);
    return readScene(document, source_name, base_dir);
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    return parseScene(readFileText(path, kMaxSceneFileBytes), path, parentDirectory(path), overrides);
}

Scene loadDefaultScene(const std::vector<std::string>& overrides) {
    return parseScene(defaultSceneJson(), defaultSceneSource(), kBuiltinPrefix, overrides);
}

std::string defaultSceneJson() { return std::string(defaultSceneResource().text()); }

}  // namespace speculum
