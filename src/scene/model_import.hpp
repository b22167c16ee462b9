// Model files (glTF 2.0 .gltf/.glb with tinygltf, Wavefront .obj with tinyobjloader) into meshes,
// materials and textures of a Scene.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "speculum/error.hpp"
#include "speculum/scene.hpp"

namespace speculum {

// What an import dropped while the model still loads, one call each: a missing or undecodable
// texture (the material's factors are used), a missing mtllib file, a primitive of points or
// lines. The message names the file, the key or line, and what was dropped.
using ImportWarning = std::function<void(const std::string& message)>;

// Writes "speculum: warning: MESSAGE" to stderr: importModel's default, since the scene loader
// that calls it has no channel of its own for warnings.
void warnOnStderr(const std::string& message);

struct ModelNodes;  // scene/gltf_nodes.hpp

// importModel's error when `gltf_scene` is past the file's scenes. Its reason names the model and
// how many scenes it has; the caller names the key or option that asked.
class NoSuchGltfScene : public Error {
public:
    using Error::Error;
};

// Appends the model's meshes and textures to `scene` and returns its parts (node transforms and
// materials applied). Throws speculum::Error naming `path` when the file is missing or broken
// (a bad index, a wrong type, not a model at all); what it can do without is reported to `warn`.
// With `nodes`, a glTF's cameras and KHR_lights_punctual lights are read into it too (an OBJ
// has none); a scene file's mesh objects do not ask for them. `gltf_scene` ≥ 0 picks which of a
// glTF's scenes is imported (glTF 2.0 §3.5.1), −1 the file's `scene` (or its first); an OBJ has one.
std::vector<MeshPart> importModel(const std::string& path, Scene& scene, const ImportWarning& warn = warnOnStderr,
                                  ModelNodes* nodes = nullptr, int gltf_scene = -1);

}  // namespace speculum
