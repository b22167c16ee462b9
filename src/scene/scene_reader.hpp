// Validation and building: a parsed scene document to a Scene, every type, range and unknown key
// checked and reported at its key path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "speculum/scene.hpp"

namespace speculum {

// `source` names the document in messages; `base_dir` resolves the files it names.
Scene readScene(const nlohmann::json& root, const std::string& source, const std::string& base_dir);

}  // namespace speculum
