// The speculum command line: each subcommand parses its arguments, calls libspeculum and
// reports. Errors reach main() as exceptions; main() alone decides the exit code.
#pragma once

#include <string>
#include <vector>

namespace speculum::cli {

struct SceneArgs {
    std::string scene_file;  // empty: the built-in default scene
    std::string size = "1280x720";
    std::vector<std::string> overrides;
};

struct RenderArgs : SceneArgs {
    std::string output = "speculum.png";  // with --frames > 1, a pattern such as out_%04d.png
    int frames = 1;                       // an animation: frame i shows time i / fps
    double fps = 30.0;
    std::string dump_probes;              // directory for each probe's cube map (cross and faces)
};

struct BenchArgs : SceneArgs {
    int frames = 60;
    int warmup = 3;
};

struct ViewArgs : SceneArgs {
    std::string script;      // event script file (docs/viewer.md)
    std::string screenshot;  // write the 3D view after `frames` frames, then exit
    int frames = 3;
    bool no_vsync = false;
};

int runRender(const RenderArgs& args);
int runBench(const BenchArgs& args);
// The windowed viewer (apps/speculum/viewer/); says so and fails when built without it.
int runView(const ViewArgs& args);

// "1280x720" → {1280, 720}; throws speculum::Error("--size", ...) for anything else or for an
// absurd size.
std::pair<int, int> parseSize(const std::string& text);

// out_%04d.png and frame 7 → out_0007.png. The pattern must hold exactly one %d or %0Nd;
// throws speculum::Error("-o", ...) otherwise.
std::string frameFileName(const std::string& pattern, int frame);

}  // namespace speculum::cli
