// Frame-time benchmarks (Google Benchmark, wall time of finished frames): the default scene with
// reflections off and on at each mirror depth, and frame time against triangle count.
// On llvmpipe run with GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824 (see README).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "scene/shapes.hpp"
#include "speculum/speculum.hpp"

namespace {

using namespace speculum;

struct Gl {
    HeadlessContext context;
    Renderer renderer;
};

Gl& gl() {
    static auto instance = std::make_unique<Gl>();
    return *instance;
}

void renderFrames(benchmark::State& state, const Scene& scene, int width, int height) {
    Renderer& r = gl().renderer;
    r.upload(scene);
    r.render(scene, width, height);
    r.finish();
    FrameStats stats;
    for (auto _ : state) {
        stats = r.render(scene, width, height);
        r.finish();
    }
    state.counters["triangles"] = static_cast<double>(stats.triangles);
    state.counters["draw_calls"] = stats.draw_calls;
    state.counters["mirrors"] = stats.mirrors_drawn;
}

// Arguments: reflections on (1) or off (0), max_depth.
void BM_DefaultScene(benchmark::State& state) {
    Scene scene = loadDefaultScene();
    scene.render.reflections = state.range(0) != 0;
    scene.render.max_depth = static_cast<int>(state.range(1));
    renderFrames(state, scene, 1280, 720);
}
BENCHMARK(BM_DefaultScene)->ArgNames({"reflections", "depth"})
    ->Args({0, 0})->Args({1, 1})->Args({1, 2})->Args({1, 3})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// A floor mirror under one sphere of about `triangles` triangles; reflections off (0) or on (1).
void BM_Triangles(benchmark::State& state) {
    Scene scene = parseScene(R"({
        "camera": {"position": [0, 1.6, 4], "target": [0, 0.4, 0]},
        "lights": [{"type": "point", "position": [2, 4, 3], "intensity": 15}],
        "objects": [
          {"name": "floor", "shape": "quad", "size": [6, 6], "transform": {"rotate": [-90, 0, 0]},
           "mirror": {"reflectivity": 0.7}},
          {"name": "ball", "shape": "sphere", "radius": 0.7, "transform": {"translate": [0, 0.9, 0]}}
        ]})", "triangles", ".");
    // A UV sphere of s segments and s/2 rings has about s² triangles.
    const int segments = static_cast<int>(std::sqrt(static_cast<double>(state.range(0))));
    scene.meshes[static_cast<std::size_t>(scene.objects[1].parts[0].mesh)] = makeSphere(0.7f, segments, segments / 2);
    scene.render.reflections = state.range(1) != 0;
    renderFrames(state, scene, 1280, 720);
}
BENCHMARK(BM_Triangles)->ArgNames({"triangles", "reflections"})
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
