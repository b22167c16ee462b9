// Soak: thousands of frames of an animated scene with probes and nested mirrors, sampling the
// process's resident memory, its heap in use and the number of live GL objects. All three must
// stay flat once the first frames have allocated what the scene needs; a leak of one object or
// a few bytes a frame shows as a slope. Prints one JSON object; exits 1 when a bound is passed.
// Growth is the median of the later half of the samples less that of the earlier half. The heap
// in use steps by about 1 MiB, up or down, for tens of frames at a time with no leak (llvmpipe
// on a loaded machine: 47.2 MiB for frames 10 to 40, 48.2 for 50 to 60, 46.4 at 70, ...), so a
// first-to-last difference moved by 2 MiB and more; a leak moves every later sample.
//
//   speculum_soak [SCENE] [--frames N] [--every K] [--size WxH] [--set KEY=VALUE]...
//                 [--max-heap-growth-mib M] [--max-rss-growth-mib M]
// On llvmpipe run with GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824 (see README).
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gl/objects.hpp"
#include "speculum/speculum.hpp"

namespace {

double residentMib() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double heapInUseMib() { return double(::mallinfo2().uordblks) / (1024.0 * 1024.0); }

struct Sample {
    int frame;
    double rss_mib, heap_mib;
    long gl_objects;
};

// The median of the later half of `values` less the median of the earlier half (an odd middle
// value in neither); 0 for fewer than two.
double medianGrowth(const std::vector<double>& values) {
    const std::size_t half = values.size() / 2;
    if (half == 0) return 0.0;
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    };
    return median({values.end() - std::ptrdiff_t(half), values.end()}) -
           median({values.begin(), values.begin() + std::ptrdiff_t(half)});
}

}  // namespace

int main(int argc, char** argv) {
    std::string scene_file, size = "320x180";
    int frames = 10000, every = 500;
    double max_heap_growth = 8.0, max_rss_growth = 64.0;
    // The default: the probe room with its floor made a mirror, so the wall mirror and the floor
    // see each other three levels deep while two probes update (every frame and round robin).
    std::vector<std::string> overrides = {"objects.floor.mirror={\"reflectivity\": 0.6}", "render.max_depth=3"};
    CLI::App app{"Soak: memory and GL objects over many frames"};
    app.add_option("scene", scene_file, "Scene file (JSON); the probe room with a floor mirror if omitted");
    app.add_option("--frames", frames, "Frames to render")->check(CLI::Range(2, 1000000));
    app.add_option("--every", every, "Sample every K frames")->check(CLI::Range(1, 1000000));
    app.add_option("--size", size, "Image size WIDTHxHEIGHT");
    app.add_option("--set", overrides, "Override a scene key (replaces the default overrides)");
    app.add_option("--max-heap-growth-mib", max_heap_growth, "Allowed heap growth (later half of the samples over the earlier, by median)");
    app.add_option("--max-rss-growth-mib", max_rss_growth, "Allowed resident growth (later half of the samples over the earlier, by median)");
    CLI11_PARSE(app, argc, argv);
    if (scene_file.empty()) scene_file = SPECULUM_SOURCE_DIR "/scenes/probe_room.json";
    int width = 0, height = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 1 || height < 1) {
        std::fprintf(stderr, "speculum_soak: --size: expected WIDTHxHEIGHT, got %s\n", size.c_str());
        return 1;
    }

    try {
        speculum::Scene scene = speculum::loadScene(scene_file, overrides);
        speculum::HeadlessContext context;
        speculum::Renderer renderer;
        renderer.upload(scene);
        std::vector<Sample> samples;
        speculum::FrameStats stats;
        for (int frame = 0; frame < frames; ++frame) {
            scene.animate(frame / 60.0);
            stats = renderer.render(scene, width, height);
            renderer.finish();
            if ((frame + 1) % every == 0 || frame + 1 == frames)
                samples.push_back({frame + 1, residentMib(), heapInUseMib(), speculum::gl::live_objects.load()});
        }
        std::vector<double> heap, rss;
        for (const Sample& s : samples) heap.push_back(s.heap_mib), rss.push_back(s.rss_mib);
        const double heap_growth = medianGrowth(heap), rss_growth = medianGrowth(rss);
        const Sample& first = samples.front();
        long max_objects = first.gl_objects, min_objects = first.gl_objects;
        for (const Sample& s : samples) {
            max_objects = std::max(max_objects, s.gl_objects);
            min_objects = std::min(min_objects, s.gl_objects);
        }
        const bool objects_flat = max_objects == min_objects;
        const bool heap_flat = heap_growth <= max_heap_growth;
        const bool rss_flat = rss_growth <= max_rss_growth;

        nlohmann::ordered_json out;
        out["scene"] = scene_file;
        out["frames"] = frames;
        out["width"] = width;
        out["height"] = height;
        out["mirrors_drawn"] = stats.mirrors_drawn;
        out["renderer"] = context.renderer();
        nlohmann::ordered_json curve = nlohmann::ordered_json::array();
        for (const Sample& s : samples)
            curve.push_back({{"frame", s.frame}, {"rss_mib", s.rss_mib}, {"heap_mib", s.heap_mib},
                             {"gl_objects", s.gl_objects}});
        out["samples"] = curve;
        out["gl_objects_flat"] = objects_flat;
        out["heap_growth_mib"] = heap_growth;  // medianGrowth: later half less earlier half
        out["rss_growth_mib"] = rss_growth;
        std::cout << out.dump(2) << std::endl;
        if (!objects_flat) std::fprintf(stderr, "speculum_soak: live GL objects changed: %ld to %ld\n", min_objects, max_objects);
        if (!heap_flat) std::fprintf(stderr, "speculum_soak: the heap grew by more than %.1f MiB\n", max_heap_growth);
        if (!rss_flat) std::fprintf(stderr, "speculum_soak: resident memory grew by more than %.1f MiB\n", max_rss_growth);
        return objects_flat && heap_flat && rss_flat ? 0 : 1;
    } catch (const speculum::Error& e) {
        std::fprintf(stderr, "speculum_soak: error: %s\n", e.what());
        return 1;
    }
}
