// Model files (glTF 2.0 .gltf/.glb with tinygltf, Wavefront .obj with tinyobjloader) into meshes,
// materials and textures of a Scene.
#pragma once

#include <string>
#include <vector>

#include "speculum/scene.hpp"

namespace speculum {

// Appends the model's meshes and textures to `scene` and returns its parts (node transforms and
// materials applied). Throws speculum::Error naming `path` when the file is missing or broken.
std::vector<MeshPart> importModel(const std::string& path, Scene& scene);

}  // namespace speculum
