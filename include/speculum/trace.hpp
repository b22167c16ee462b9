// The reference: the same scene ray traced on the CPU (Embree for the rays, oneTBB for the
// tiles), with exact reflections. Speculum's shading model, its lights, materials, textures and
// environment, with every reflection computed by rays instead of approximated: the ground truth
// that `speculum compare` scores each real-time technique against. No GL needed.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "speculum/image.hpp"
#include "speculum/scene.hpp"

namespace speculum {

struct TraceOptions {
    int samples_per_pixel = 16;  // stratified over the pixel; 1 to kMaxTraceSamples
    std::uint64_t seed = 0;      // the same seed gives the same image, whatever the threads
    int max_depth = -1;          // levels of reflection; -1: the scene's render.max_depth
    int threads = 0;             // 0: every core
    // Called as work completes (done of total), possibly from worker threads, never two at once.
    std::function<void(long long done, long long total)> progress;
};

inline constexpr int kMaxTraceSamples = 65536;

struct TraceResult {
    HdrImage radiance;  // linear RGB, what `render` displays through toDisplay; row 0 at the top
    // Per pixel, 0 to 1: the share of the pixel's samples whose value depends on a reflection
    // (its primary hit is a reflecting mirror, or a lit surface whose specular environment term
    // is at least 2 % of its radiance's luminance; the diffuse environment term is no reflection).
    std::vector<float> reflection;
    long long rays = 0;     // rays traced, all kinds
    double seconds = 0.0;   // wall time of the trace, scene build included
    int threads = 0;        // worker threads it ran on
};

// Traces `scene` as its camera sees it at width × height. Throws speculum::Error on bad
// options (naming them) or when the scene cannot be built.
TraceResult traceImage(const Scene& scene, int width, int height, const TraceOptions& options = {});

// The display transform of the rasterizer (ACES fit, then sRGB), applied to each pixel.
Image displayImage(const HdrImage& radiance);

}  // namespace speculum
