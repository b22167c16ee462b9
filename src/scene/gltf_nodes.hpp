// What a glTF's node hierarchy places besides meshes: cameras (glTF 2.0 §3.10) and
// KHR_lights_punctual lights, in world space. Read by importModel when asked; a scene built
// around a model (speculum/model_scene.hpp) uses them, a scene file's mesh object does not.
#pragma once

#include <string>
#include <vector>

#include "speculum/scene.hpp"

namespace tinygltf {
class Model;
}

namespace speculum {

// A camera some node instantiates: the glTF camera's parameters at the node's world transform.
struct ModelCamera {
    int index = -1;             // into the glTF's `cameras`
    std::string name;           // the camera's name, else empty
    std::string node_name;      // the first node that places it
    bool orthographic = false;  // Speculum's Camera is perspective only: such a camera is listed, not usable
    Camera camera;              // perspective: from the node's world matrix, yfov, znear, zfar
    bool infinite_far = false;  // zfar absent: an infinite projection, which the caller bounds
};

struct ModelNodes {
    std::vector<ModelCamera> cameras;  // in the order of the glTF's `cameras`, each placed once
    std::vector<Light> lights;         // one per node that references a light, at most kMaxLights
    std::vector<std::string> light_names;
    std::vector<std::string> warnings;  // lights past the limit, cameras no node places
};

// Walks the node trees under `roots` (validated by the caller's own traversal: indices in range,
// no cycles) and reads the cameras and lights they place. Throws speculum::Error naming `path`
// and the JSON key of a camera or light whose values the specifications forbid.
ModelNodes readGltfNodes(const tinygltf::Model& model, const std::vector<int>& roots, const std::string& path);

}  // namespace speculum
