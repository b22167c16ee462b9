// The viewer's loop: a window showing libspeculum's Renderer, the panel over it, controls and
// an optional event script. Owns the pieces and wires them; each piece does one job (window.hpp,
// controls.hpp, session.hpp, panel.hpp, script.hpp).
#pragma once

#include <string>
#include <vector>

#include "speculum/model_scene.hpp"

namespace speculum::viewer {

struct ViewOptions {
    std::string scene_file;               // empty: the built-in default scene
    std::vector<std::string> overrides;   // --set KEY=VALUE
    ModelSceneOptions model;              // --camera, --floor: when scene_file is a model
    int width = 1280, height = 720;
    std::string script;                   // event script file; empty: none
    std::string screenshot;               // after the script: `frames N`, screenshot, quit
    int frames = 3;
    bool vsync = true;
};

// Runs until the window closes, the script ends or Escape. Returns the exit code. Throws
// speculum::Error when the scene cannot load, the window cannot open, or a script line fails.
int runViewer(const ViewOptions& options);

}  // namespace speculum::viewer
