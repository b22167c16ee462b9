// A model file as a whole scene: `speculum render model.glb`. The model, the file's camera or
// one that frames it, the file's lights or a key light, the bundled HDR environment and a floor
// mirror under it, written as an ordinary scene document so that `--set` and every check of
// the scene format apply to it as to any scene file (docs/scene-format.md, "A model as the scene").
#pragma once

#include <string>
#include <vector>

#include "speculum/scene.hpp"

namespace speculum {

enum class FloorKind {
    Mirror,  // a planar stencil mirror at the model's lowest point
    Plain,   // the same quad, a grey diffuse floor
    None,
};

struct ModelSceneOptions {
    // A glTF camera by name (the camera's or its node's) or by index into the file's `cameras`;
    // empty: the file's first perspective camera, else one that frames the model.
    std::string camera;
    FloorKind floor = FloorKind::Mirror;
    // Which of a glTF's scenes to show (its `scenes` index, glTF 2.0 §3.5.1); −1: the file's `scene`.
    int scene = -1;
};

// Whether `path` names a model file (.gltf, .glb or .obj, any case) rather than a scene file.
bool isModelFile(const std::string& path);

// "mirror", "plain" or "none"; throws speculum::Error("--floor", ...) for anything else.
FloorKind parseFloorKind(const std::string& text);

// The scene document built around the model at `path`, as JSON text (relative paths resolve
// against the model's directory). Reads the model once for its bounds, cameras and lights;
// throws speculum::Error when it cannot, or when `options.camera` names no usable camera.
// What the file places that cannot be used (lights past 8, cameras no node places,
// orthographic cameras) is a warning on stderr.
std::string modelSceneJson(const std::string& path, const ModelSceneOptions& options = {});

// modelSceneJson, with `overrides` applied, loaded like a scene file (speculum/scene_loader.hpp).
Scene loadModelScene(const std::string& path, const ModelSceneOptions& options = {},
                     const std::vector<std::string>& overrides = {});

}  // namespace speculum
