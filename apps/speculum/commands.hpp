// The speculum command line: each subcommand parses its arguments, calls libspeculum and
// reports. Errors reach main() as exceptions; main() alone decides the exit code.
#pragma once

#include <string>
#include <vector>

#include "speculum/model_scene.hpp"
#include "speculum/scene.hpp"

namespace speculum::cli {

struct SceneArgs {
    std::string scene_file;  // empty: the built-in default scene
    std::string size = "1280x720";
    std::vector<std::string> overrides;
    std::string camera;  // a model file's camera (--camera); empty: its first, else one framing it
    std::string floor;   // under a model file (--floor): mirror, plain or none; empty: mirror
    int scene = -1;      // a glTF model's scene (--scene); −1: the file's default
};

// --camera, --floor and --scene as the options of a scene built around a model; throws
// speculum::Error when they are given for a scene file, or --floor is no floor kind.
ModelSceneOptions modelOptionsFromArgs(const SceneArgs& args);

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

struct TraceArgs : SceneArgs {
    std::string output = "reference.png";  // .png (display-transformed) or .exr (linear)
    int spp = 16;                          // samples per pixel
    long long seed = 0;
    int max_depth = -1;                    // -1: the scene's render.max_depth
    int threads = 0;                       // 0: every core
    bool exr_float = false;                // .exr in 32-bit float instead of half
};

struct CompareArgs : SceneArgs {
    std::string output = "compare";         // the directory written
    std::vector<std::string> variants;      // NAME:KEY=VALUE, repeatable; a NAME again adds keys
    int spp = 16;
    long long seed = 0;
    int frames = 5;                         // raster frames timed per variant (median)
};

int runRender(const RenderArgs& args);
// The reference ray tracer (src/trace): trace_command.cpp.
int runTrace(const TraceArgs& args);
// Reference once, rasterizer per variant, metrics and pictures: compare_command.cpp.
int runCompare(const CompareArgs& args);
int runBench(const BenchArgs& args);
// The windowed viewer (apps/speculum/viewer/); says so and fails when built without it.
int runView(const ViewArgs& args);

// The scene a command names (or the built-in default), with its --set overrides applied.
Scene loadFromArgs(const SceneArgs& args);

// Throws speculum::Error(option, ...) unless lo <= value <= hi.
void checkCount(const char* option, long long value, long long lo, long long hi);

// Throws speculum::Error(option, ...) unless `path` names an image file that can be written.
void checkOutput(const std::string& option, const std::string& path);

// "1280x720" → {1280, 720}; throws speculum::Error("--size", ...) for anything else or for an
// absurd size.
std::pair<int, int> parseSize(const std::string& text);

// out_%04d.png and frame 7 → out_0007.png. The pattern must hold exactly one %d or %0Nd;
// throws speculum::Error("-o", ...) otherwise.
std::string frameFileName(const std::string& pattern, int frame);

}  // namespace speculum::cli
