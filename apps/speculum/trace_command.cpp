// `speculum trace`: the reference image of a scene, ray traced on the CPU (src/trace). Checks
// every argument before any work, shows progress on a terminal, writes PNG or linear OpenEXR.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "commands.hpp"
#include "speculum/error.hpp"
#include "speculum/image.hpp"
#include "speculum/trace.hpp"

namespace speculum::cli {

namespace {

std::string lowerExtension(const std::string& path) {
    const std::size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// .exr is linear radiance; .png and .jpg are displayed; no extension is a device (PNG).
bool checkTraceOutput(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".exr") {
        checkExrOutput(path);
        return true;
    }
    if (!ext.empty() && ext != ".png" && ext != ".jpg" && ext != ".jpeg")
        throw Error("-o", "", "expected a .png, .jpg or .exr file name, got '" + path + "'");
    checkOutput("-o", path);
    return false;
}

// One line, rewritten in place, at most a hundred times over the trace.
class ProgressBar {
public:
    void operator()(long long done, long long total) {
        const int percent = total ? int(done * 100 / total) : 100;
        if (percent == shown_) return;
        shown_ = percent;
        constexpr int kWidth = 40;
        const int filled = percent * kWidth / 100;
        std::fprintf(stderr, "\r[%s%s] %3d%% traced", std::string(std::size_t(filled), '#').c_str(),
                     std::string(std::size_t(kWidth - filled), '.').c_str(), percent);
        if (done == total) std::fputc('\n', stderr);
        std::fflush(stderr);
    }

private:
    int shown_ = -1;
};

}  // namespace

int runTrace(const TraceArgs& args) {
    // All input checked before any work, so that nothing is written on a mistake.
    const auto [width, height] = parseSize(args.size);
    checkCount("--spp", args.spp, 1, kMaxTraceSamples);
    checkCount("--threads", args.threads, 0, 1024);
    // Deeper than the rasterizer's 8 levels (render.max_depth), to show what they would add.
    checkCount("--max-depth", args.max_depth, -1, 16);
    if (args.exr_float && lowerExtension(args.output) != ".exr")
        throw Error("--exr-float", "", "applies to an .exr output only, got '" + args.output + "'");
    const bool exr = checkTraceOutput(args.output);
    const Scene scene = loadFromArgs(args);

    TraceOptions options;
    options.samples_per_pixel = args.spp;
    options.seed = static_cast<std::uint64_t>(args.seed);
    options.max_depth = args.max_depth;
    options.threads = args.threads;
    ProgressBar bar;
    if (::isatty(2)) options.progress = [&bar](long long done, long long total) { bar(done, total); };
    const TraceResult result = traceImage(scene, width, height, options);

    if (exr)
        writeExr(result.radiance, args.output, /*half=*/!args.exr_float);
    else
        writeImage(displayImage(result.radiance), args.output);
    const int threads = result.threads;
    std::fprintf(stderr, "speculum: wrote %s (%dx%d, %d spp, %.3g M rays in %.3g s, %.3g M rays/s, %d thread%s)\n",
                 args.output.c_str(), width, height, args.spp, double(result.rays) / 1e6, result.seconds,
                 result.seconds > 0 ? double(result.rays) / 1e6 / result.seconds : 0.0, threads,
                 threads == 1 ? "" : "s");
    return 0;
}

}  // namespace speculum::cli
