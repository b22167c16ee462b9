// speculum: render scenes with real-time reflections headless to PNG, benchmark them, view them.
// A thin front end over libspeculum: parse, call the library, report.
#include <cstdio>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "speculum/error.hpp"

namespace {
constexpr const char* kSceneHelp =
    "Scene file (JSON), or a model (.gltf, .glb, .obj) to show on a floor mirror; the built-in default scene if omitted";
}  // namespace

int main(int argc, char** argv) {
    using namespace speculum::cli;
    CLI::App app{"Speculum: real-time reflections (planar mirrors) rendered with OpenGL 4.5"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("speculum ") + SPECULUM_VERSION);

    // A model file in place of a scene: the scene built around it (speculum/model_scene.hpp).
    const auto add_model_options = [](CLI::App* command, SceneArgs& args) {
        command->add_option("--camera", args.camera,
                            "A model file's camera, by NAME or INDEX (default: its first, else one framing the model)");
        command->add_option("--floor", args.floor, "Under a model file: mirror, plain or none (default: mirror)");
        command->add_option("--scene", args.scene, "A glTF model's scene, by INDEX (default: the file's \"scene\", else its first)");
    };

    RenderArgs render;
    CLI::App* render_cmd = app.add_subcommand("render", "Render a scene headless to a PNG file");
    render_cmd->add_option("scene", render.scene_file, kSceneHelp);
    add_model_options(render_cmd, render);
    render_cmd->add_option("-o,--output", render.output, "Output PNG file")->capture_default_str();
    render_cmd->add_option("--size", render.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    render_cmd->add_option("--frames", render.frames, "Render an animation of N frames (-o then holds %04d)")
        ->capture_default_str();
    render_cmd->add_option("--fps", render.fps, "Frames per second of the animation")->capture_default_str();
    render_cmd->add_option("--dump-probes", render.dump_probes,
                           "Write each probe's cube map to DIR (cross layout and six faces)");
    render_cmd->add_option("--set", render.overrides, "Override a scene key: KEY.PATH=JSON (repeatable)")
        ->allow_extra_args(false);

    BenchArgs bench;
    CLI::App* bench_cmd = app.add_subcommand("bench", "Time frames and passes; prints JSON");
    bench_cmd->add_option("scene", bench.scene_file, kSceneHelp);
    add_model_options(bench_cmd, bench);
    bench_cmd->add_option("--size", bench.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    bench_cmd->add_option("--frames", bench.frames, "Frames to time")->capture_default_str();
    bench_cmd->add_option("--warmup", bench.warmup, "Frames rendered before timing")->capture_default_str();
    bench_cmd->add_option("--set", bench.overrides, "Override a scene key: KEY.PATH=JSON (repeatable)")
        ->allow_extra_args(false);

    ViewArgs view;
    view.size = "1280x720";
    CLI::App* view_cmd = app.add_subcommand("view", "Open a window on a scene: orbit, fly, flip the switches live");
    view_cmd->add_option("scene", view.scene_file, kSceneHelp);
    add_model_options(view_cmd, view);
    view_cmd->add_option("--size", view.size, "Window size WIDTHxHEIGHT")->capture_default_str();
    view_cmd->add_option("--set", view.overrides, "Override a scene key: KEY.PATH=JSON (repeatable)")
        ->allow_extra_args(false);
    view_cmd->add_option("--script", view.script, "Event script to run (see docs/viewer.md); exits at its end");
    view_cmd->add_option("--screenshot", view.screenshot, "Write the 3D view (no panel) to a PNG after --frames, then exit");
    view_cmd->add_option("--frames", view.frames, "Frames to render before --screenshot")->capture_default_str();
    view_cmd->add_flag("--no-vsync", view.no_vsync, "Render as fast as possible");

    TraceArgs trace;
    CLI::App* trace_cmd = app.add_subcommand("trace", "Ray trace the reference image of a scene on the CPU (exact reflections)");
    trace_cmd->add_option("scene", trace.scene_file, kSceneHelp);
    add_model_options(trace_cmd, trace);
    trace_cmd->add_option("-o,--output", trace.output, "Output file: .png (display) or .exr (linear radiance)")
        ->capture_default_str();
    trace_cmd->add_option("--size", trace.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    trace_cmd->add_option("--spp", trace.spp, "Samples per pixel (stratified)")->capture_default_str();
    trace_cmd->add_option("--seed", trace.seed, "Random seed: the same seed gives the same image")->capture_default_str();
    trace_cmd->add_option("--max-depth", trace.max_depth, "Levels of reflection (default: the scene's render.max_depth)");
    trace_cmd->add_option("--threads", trace.threads, "Worker threads (0: every core)")->capture_default_str();
    trace_cmd->add_flag("--exr-float", trace.exr_float, "Write .exr as 32-bit float (default: half)");
    trace_cmd->add_option("--set", trace.overrides, "Override a scene key: KEY.PATH=JSON (repeatable)")
        ->allow_extra_args(false);

    CompareArgs compare;
    compare.size = "640x360";
    CLI::App* compare_cmd = app.add_subcommand(
        "compare", "Score the rasterizer against the reference tracer, per variant: images, report.json, a table");
    compare_cmd->add_option("scene", compare.scene_file, kSceneHelp);
    add_model_options(compare_cmd, compare);
    compare_cmd->add_option("-o,--output", compare.output, "Directory to write into")->capture_default_str();
    compare_cmd->add_option("--size", compare.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    compare_cmd->add_option("--spp", compare.spp, "Reference samples per pixel")->capture_default_str();
    compare_cmd->add_option("--seed", compare.seed, "Reference random seed")->capture_default_str();
    compare_cmd->add_option("--frames", compare.frames, "Raster frames timed per variant")->capture_default_str();
    compare_cmd->add_option("--set", compare.overrides, "Override a scene key for every variant: KEY.PATH=JSON (repeatable)")
        ->allow_extra_args(false);
    compare_cmd->add_option("--variant", compare.variants,
                            "A variant: NAME:KEY.PATH=JSON (repeatable; the same NAME adds keys)")
        ->allow_extra_args(false);

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line in the form of every other error, and the documented exit code 1 (CLI11's
        // own codes, 104 to 114, say nothing to a script that CLI11's documentation does not).
        std::fprintf(stderr, "speculum: error: %s (see speculum --help)\n", e.what());
        return 1;
    }

    try {
        if (*render_cmd) return runRender(render);
        if (*bench_cmd) return runBench(bench);
        if (*view_cmd) return runView(view);
        if (*trace_cmd) return runTrace(trace);
        if (*compare_cmd) return runCompare(compare);
    } catch (const speculum::Error& e) {
        std::fprintf(stderr, "speculum: error: %s\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "speculum: error: out of memory\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "speculum: internal error: %s\n", e.what());
        return 3;
    }
    return 2;
}
