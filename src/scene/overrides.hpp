// `--set key.path=value`: one assignment applied to a scene's JSON document before validation,
// so that an override is checked exactly like the file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace speculum::scene_json {

// Sets the value at the dotted path (array elements by index or by "name"; missing object keys
// are created). Throws speculum::Error("--set", path, reason) when the path or value is bad.
void applyOverride(nlohmann::json& root, const std::string& assignment);

}  // namespace speculum::scene_json
