// speculum render and speculum bench.
#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <regex>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "speculum/speculum.hpp"
#ifdef SPECULUM_HAVE_VIEWER
#include "viewer/viewer.hpp"
#endif

namespace speculum::cli {

ModelSceneOptions modelOptionsFromArgs(const SceneArgs& args) {
    const bool model = isModelFile(args.scene_file);
    for (const auto& [option, value] : {std::pair{"--camera", &args.camera}, std::pair{"--floor", &args.floor}})
        if (!value->empty() && !model)
            throw Error(option, "", std::string("applies to a model file (.gltf, .glb or .obj) shown as the scene; ") +
                                        (args.scene_file.empty() ? "no scene was given"
                                                                 : args.scene_file + " is a scene file: set its camera "
                                                                                     "and objects in the file or with --set"));
    if (args.scene != -1 && !model)
        throw Error("--scene", "", std::string("applies to a glTF model file shown as the scene; ") +
                                       (args.scene_file.empty() ? "no scene was given"
                                                                : args.scene_file + " is a scene file: give its mesh objects a \"scene\" key"));
    if (args.scene < -1) throw Error("--scene", "", "expected a scene index of 0 or more, got " + std::to_string(args.scene));
    ModelSceneOptions options;
    options.camera = args.camera;
    options.scene = args.scene;
    if (!args.floor.empty()) options.floor = parseFloorKind(args.floor);
    return options;
}

Scene loadFromArgs(const SceneArgs& args) {
    const ModelSceneOptions model = modelOptionsFromArgs(args);
    if (args.scene_file.empty()) return loadDefaultScene(args.overrides);
    if (isModelFile(args.scene_file)) return loadModelScene(args.scene_file, model, args.overrides);
    return loadScene(args.scene_file, args.overrides);
}

namespace {

constexpr int kMaxSide = 16384;
constexpr int kMaxFrames = 100000;

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const double pos = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(pos);
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

}  // namespace

std::pair<int, int> parseSize(const std::string& text) {
    static const std::regex pattern("^([0-9]{1,9})x([0-9]{1,9})$");
    std::smatch m;
    if (!std::regex_match(text, m, pattern))
        throw Error("--size", "", "expected WIDTHxHEIGHT such as 1280x720, got '" + text + "'");
    const long w = std::stol(m[1]), h = std::stol(m[2]);
    if (w < 1 || h < 1) throw Error("--size", "", "width and height must be at least 1, got " + text);
    if (w > kMaxSide || h > kMaxSide)
        throw Error("--size", "", text + " is too large: at most " + std::to_string(kMaxSide) + " pixels a side");
    return {static_cast<int>(w), static_cast<int>(h)};
}

std::string frameFileName(const std::string& pattern, int frame) {
    static const std::regex number("%(0?)([0-9]?)d");
    std::smatch m;
    if (!std::regex_search(pattern, m, number))
        throw Error("-o", "", "a sequence of frames needs a frame number in the file name, such as out_%04d.png");
    const std::string rest = m.suffix().str();
    if (std::regex_search(rest, number) || rest.find('%') != std::string::npos ||
        m.prefix().str().find('%') != std::string::npos)
        throw Error("-o", "", "the file name pattern must hold exactly one %d or %0Nd, got '" + pattern + "'");
    std::string digits = std::to_string(frame);
    const std::size_t width = m[2].length() ? std::stoul(m[2]) : 0;
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    return m.prefix().str() + digits + rest;
}

namespace {

// One line, rewritten in place, when stderr is a terminal.
void showProgress(int done, int total) {
    if (!::isatty(2)) return;
    constexpr int kWidth = 40;
    const int filled = total ? done * kWidth / total : kWidth;
    std::fprintf(stderr, "\r[%s%s] %d/%d frames", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
}

// The probe dump directory is checked before any rendering, so that a file in its way fails
// the command before the image is written.
void checkProbeDirectory(const std::string& dir) {
    std::error_code ec;
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
        throw Error("--dump-probes", "", dir + " exists and is not a directory");
}

void dumpProbes(Renderer& renderer, const Scene& scene, const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error("--dump-probes", "", "cannot create the directory " + dir + ": " + ec.message());
    static const char* kFaceNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};
    const auto probes = renderer.probeImages(scene);
    for (const ProbeImages& p : probes) {
        const std::string base = (std::filesystem::path(dir) / p.object).string();
        for (int f = 0; f < 6; ++f) writePng(p.faces[f], base + "_" + kFaceNames[f] + ".png");
        writePng(cubeCross(p.faces.data()), base + "_cross.png");
    }
    std::fprintf(stderr, "speculum: wrote %zu probe cube map(s) to %s\n", probes.size(), dir.c_str());
}

}  // namespace

// Every output path of a command is checked before the scene is loaded: a typo in -o fails in
// a moment, not after a long render.
void checkOutput(const std::string& option, const std::string& path) {
    if (path.empty()) throw Error(option, "", "the output file name is empty");
    checkImageOutput(path);
}

void checkCount(const char* option, long long value, long long lo, long long hi) {
    if (value < lo || value > hi)
        throw Error(option, "", "expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                                    std::to_string(value));
}

int runRender(const RenderArgs& args) {
    const auto [width, height] = parseSize(args.size);
    checkCount("--frames", args.frames, 1, kMaxFrames);
    if (!(args.fps > 0.0 && args.fps <= 1000.0)) throw Error("--fps", "", "expected frames per second above 0, at most 1000");
    checkOutput("-o", args.frames > 1 ? frameFileName(args.output, 0) : args.output);
    if (!args.dump_probes.empty()) checkProbeDirectory(args.dump_probes);
    Scene scene = loadFromArgs(args);  // all input checked before any GL work
    HeadlessContext context;
    Renderer renderer;
    renderer.upload(scene);
    for (int frame = 0; frame < args.frames; ++frame) {
        scene.animate(frame / args.fps);
        const Image image = renderer.renderImage(scene, width, height);
        writeImage(image, args.frames > 1 ? frameFileName(args.output, frame) : args.output);
        if (args.frames > 1) showProgress(frame + 1, args.frames);
    }
    if (!args.dump_probes.empty()) dumpProbes(renderer, scene, args.dump_probes);
    std::fprintf(stderr, "speculum: wrote %s (%d frame%s, %dx%d, %s)\n", args.output.c_str(), args.frames,
                 args.frames > 1 ? "s" : "", width, height, context.renderer().c_str());
    return 0;
}

int runBench(const BenchArgs& args) {
    const auto [width, height] = parseSize(args.size);
    checkCount("--frames", args.frames, 1, kMaxFrames);
    checkCount("--warmup", args.warmup, 0, kMaxFrames);
    const Scene scene = loadFromArgs(args);
    HeadlessContext context;
    Renderer renderer;
    renderer.upload(scene);
    const bool software = currentRendererIsSoftware();

    // Frame time: whole frames, each finished before the next begins, no per-pass timing.
    renderer.setTimer(TimerKind::None);
    for (int i = 0; i < args.warmup; ++i) {
        renderer.render(scene, width, height);
        renderer.finish();
    }
    std::vector<double> frame_ms;
    FrameStats stats;
    for (int i = 0; i < args.frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        stats = renderer.render(scene, width, height);
        renderer.finish();
        frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }

    // Pass times in frames of their own: on a software rasteriser the glFinish around each pass
    // serialises the frame, which must not count in frame_ms.
    const TimerKind timer = software ? TimerKind::Wall : TimerKind::Gpu;
    renderer.setTimer(timer);
    std::vector<std::string> names;
    std::vector<std::vector<double>> samples;
    for (int i = 0; i < args.frames; ++i) {
        const FrameStats timed = renderer.render(scene, width, height);
        for (const PassTime& p : timed.pass_times) {
            auto it = std::find(names.begin(), names.end(), p.name);
            if (it == names.end()) {
                names.push_back(p.name);
                samples.emplace_back();
                it = names.end() - 1;
            }
            samples[static_cast<std::size_t>(it - names.begin())].push_back(p.ms);
        }
    }

    nlohmann::ordered_json out;
    out["frames"] = args.frames;
    out["width"] = width;
    out["height"] = height;
    out["timer"] = timer == TimerKind::Gpu ? "gpu" : "wall";
    out["frame_ms"] = {{"median", percentile(frame_ms, 0.5)}, {"p95", percentile(frame_ms, 0.95)}};
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < names.size(); ++i) passes[names[i]] = percentile(samples[i], 0.5);
    out["passes"] = passes;
    out["counts"] = {{"passes", stats.passes},
                     {"draw_calls", stats.draw_calls},
                     {"triangles", stats.triangles},
                     {"culled_objects", stats.culled_objects},
                     {"culled_triangles", stats.culled_triangles},
                     {"mirrors_drawn", stats.mirrors_drawn}};
    // Depth lookups per screen-space reflection ray in the last frame (a read-back after timing).
    if (scene.render.ssr && scene.render.reflections) {
        const std::vector<float> lookups = renderer.ssrLookups();
        const std::vector<double> values(lookups.begin(), lookups.end());
        out["ssr_lookups"] = {{"rays", values.size()},
                              {"median", values.empty() ? 0.0 : percentile(values, 0.5)},
                              {"max", values.empty() ? 0.0 : *std::max_element(values.begin(), values.end())}};
    }
    out["renderer"] = context.renderer();
    std::cout << out.dump(2) << std::endl;
    return 0;
}

int runView(const ViewArgs& args) {
    const auto [width, height] = parseSize(args.size);
    checkCount("--frames", args.frames, 1, kMaxFrames);
    if (!args.screenshot.empty()) checkOutput("--screenshot", args.screenshot);
#ifdef SPECULUM_HAVE_VIEWER
    viewer::ViewOptions options;
    options.scene_file = args.scene_file;
    options.model = modelOptionsFromArgs(args);
    options.overrides = args.overrides;
    options.width = width;
    options.height = height;
    options.script = args.script;
    options.screenshot = args.screenshot;
    options.frames = args.frames;
    options.vsync = !args.no_vsync;
    return viewer::runViewer(options);
#else
    (void)width;
    (void)height;
    throw Error("", "", "this speculum was built without the viewer (SPECULUM_BUILD_VIEWER=OFF); "
                        "use `speculum render` to render headless");
#endif
}

}  // namespace speculum::cli
