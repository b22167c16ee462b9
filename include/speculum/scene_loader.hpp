// Reading scenes: JSON scene files (docs/scene-format.md), the built-in default scene, and
// `--set key.path=value` overrides applied before validation.
#pragma once

#include <string>
#include <vector>

#include "speculum/scene.hpp"

namespace speculum {

// Loads a scene file; relative paths inside it are relative to the file.
// Each override is "dotted.key.path=<JSON value>", e.g. "render.stencil=false" or
// "camera.position=[0,2,5]"; array elements are named by index or by their "name".
// Throws speculum::Error naming the file, the key path and the reason.
Scene loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// The built-in default scene, embedded in the library (works from any directory).
Scene loadDefaultScene(const std::vector<std::string>& overrides = {});

// Parses scene JSON text. `source_name` names it in messages; `base_dir` resolves relative paths
// ("builtin:" paths name embedded resources).
Scene parseScene(const std::string& json_text, const std::string& source_name,
                 const std::string& base_dir, const std::vector<std::string>& overrides = {});

// The text of the built-in default scene, for users who want a starting point.
std::string defaultSceneJson();

}  // namespace speculum
