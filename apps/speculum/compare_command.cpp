// speculum compare: the reference traced once, the rasterizer once per variant, each scored
// against the reference over the whole image and the reflection mask; pictures, report.json
// and a Markdown table.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <regex>
#include <utility>

#include <unistd.h>

#include "commands.hpp"
#include "speculum/speculum.hpp"

namespace speculum::cli {

namespace {

constexpr int kMaxCompareFrames = 1000;
constexpr int kWarmupFrames = 2;
// A reference pixel belongs to the reflection mask when at least half its samples depend on a
// reflection: edges shared with a non-reflecting surface count for the side that dominates.
constexpr float kMaskThreshold = 0.5f;

struct Variant {
    std::string name;
    std::vector<std::string> sets;  // KEY=VALUE, applied after --set
    Scene scene;
};

// NAME:KEY=VALUE, split at the first colon (a JSON value may hold colons). Repeating a NAME
// adds its keys to the variant already named.
std::vector<Variant> parseVariants(const std::vector<std::string>& specs) {
    static const std::regex name_pattern("^[A-Za-z0-9_.-]+$");
    std::vector<Variant> variants;
    variants.push_back({"scene", {}, {}});
    for (const std::string& spec : specs) {
        const std::size_t colon = spec.find(':');
        if (colon == std::string::npos)
            throw Error("--variant", "", "expected NAME:KEY=VALUE such as probes_off:render.probes=false, got '" + spec + "'");
        const std::string name = spec.substr(0, colon), set = spec.substr(colon + 1);
        if (name.empty())
            throw Error("--variant", "", "'" + spec + "' has no name before the colon: expected NAME:KEY=VALUE");
        if (!std::regex_match(name, name_pattern))
            throw Error("--variant", "", "the name '" + name + "' may hold only letters, digits, '_', '.' and '-'");
        if (name == "scene")
            throw Error("--variant", "", "the name 'scene' is the scene as given (change it with --set); pick another");
        if (set.find('=') == std::string::npos)
            throw Error("--variant", "", "'" + spec + "': expected KEY=VALUE after the name, such as render.probes=false");
        auto it = std::find_if(variants.begin(), variants.end(), [&](const Variant& v) { return v.name == name; });
        if (it == variants.end()) {
            variants.push_back({name, {}, {}});
            it = variants.end() - 1;
        }
        it->sets.push_back(set);
    }
    return variants;
}

// The output directory may exist (as a directory) or be creatable; it is created only once
// every other input has been checked.
void checkOutputDirectory(const std::string& dir) {
    if (dir.empty()) throw Error("-o", "", "the output directory name is empty");
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path existing = fs::absolute(dir, ec);
    if (fs::exists(existing, ec)) {
        if (!fs::is_directory(existing, ec)) throw Error("-o", "", dir + " exists and is not a directory");
        if (::access(existing.c_str(), W_OK | X_OK) != 0) throw Error("-o", "", dir + " is not writable");
        return;
    }
    // The nearest ancestor that exists must be a writable directory, for create_directories.
    while (!existing.empty() && !fs::exists(existing, ec) && existing != existing.root_path())
        existing = existing.parent_path();
    if (!fs::is_directory(existing, ec))
        throw Error("-o", "", "cannot create " + dir + ": " + existing.string() + " is not a directory");
    if (::access(existing.c_str(), W_OK | X_OK) != 0)
        throw Error("-o", "", "cannot create " + dir + ": " + existing.string() + " is not writable");
}

// One line, rewritten in place, when stderr is a terminal; each percent once.
std::function<void(long long, long long)> traceProgress() {
    if (!::isatty(2)) return {};
    return [last = -1](long long done, long long total) mutable {
        const int percent = total > 0 ? int(done * 100 / total) : 100;
        if (percent == last) return;
        last = percent;
        constexpr int kWidth = 40;
        const int filled = percent * kWidth / 100;
        std::fprintf(stderr, "\rreference [%s%s] %3d%%", std::string(filled, '#').c_str(),
                     std::string(kWidth - filled, '.').c_str(), percent);
        if (done >= total) std::fputc('\n', stderr);
        std::fflush(stderr);
    };
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct RasterResult {
    Image image;
    double frame_ms = 0.0;
};

// Warm-up frames first (shader compilation, probe capture), then `frames` timed frames, each
// finished before the next; the image is the last frame's.
RasterResult rasterize(const Scene& scene, int width, int height, int frames) {
    Renderer renderer;
    renderer.upload(scene);
    renderer.setTimer(TimerKind::None);
    for (int i = 0; i < kWarmupFrames; ++i) {
        renderer.render(scene, width, height);
        renderer.finish();
    }
    std::vector<double> frame_ms;
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(scene, width, height);
        renderer.finish();
        frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    return {renderer.readImage(), median(frame_ms)};
}

std::string fixed(const char* pattern, double value) {
    if (!std::isfinite(value)) return std::isinf(value) ? "inf" : "-";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

std::string joined(const std::vector<std::string>& sets) {
    std::string out;
    for (const std::string& s : sets) out += (out.empty() ? "" : " ") + s;
    return out;
}

// The reference with the pixels outside the reflection mask dimmed to a quarter.
Image maskPicture(const Image& reference, const std::vector<std::uint8_t>& mask) {
    Image out = reference;
    for (std::size_t i = 0; i < mask.size(); ++i)
        if (!mask[i])
            for (int c = 0; c < 3; ++c) out.rgba[i * 4 + c] = std::uint8_t(out.rgba[i * 4 + c] / 4);
    return out;
}

}  // namespace

int runCompare(const CompareArgs& args) {
    // Every input is checked before any work, and nothing is written until all of it holds.
    const auto [width, height] = parseSize(args.size);
    checkCount("--spp", args.spp, 1, kMaxTraceSamples);
    checkCount("--frames", args.frames, 1, kMaxCompareFrames);
    if (args.seed < 0) throw Error("--seed", "", "expected a seed of 0 or more, got " + std::to_string(args.seed));
    checkOutputDirectory(args.output);
    std::vector<Variant> variants = parseVariants(args.variants);
    variants[0].scene = loadFromArgs(args);
    for (std::size_t i = 1; i < variants.size(); ++i) {
        SceneArgs scene_args = args;
        scene_args.overrides.insert(scene_args.overrides.end(), variants[i].sets.begin(), variants[i].sets.end());
        try {
            variants[i].scene = loadFromArgs(scene_args);
        } catch (const Error& e) {
            throw Error("--variant", "", variants[i].name + ": " + e.what());
        }
    }
    // Time 0 of any animation, as `speculum render` shows its first frame.
    for (Variant& v : variants) v.scene.animate(0.0);

    const std::filesystem::path dir(args.output);
    const auto file = [&](const std::string& name) { return (dir / name).string(); };
    if (std::filesystem::is_directory(dir)) {
        checkImageOutput(file("reference.png"));
        checkImageOutput(file("compare.png"));
        for (const Variant& v : variants) {
            checkImageOutput(file("raster-" + v.name + ".png"));
            checkImageOutput(file("error-" + v.name + ".png"));
        }
    }

    // The GL context before the long trace: a machine without one fails in a moment.
    HeadlessContext context;

    // The reference: the scene as given; probes and raster switches do not exist for it.
    TraceOptions options;
    options.samples_per_pixel = args.spp;
    options.seed = static_cast<std::uint64_t>(args.seed);
    options.progress = traceProgress();
    const TraceResult trace = traceImage(variants[0].scene, width, height, options);
    const Image reference = displayImage(trace.radiance);
    std::vector<std::uint8_t> mask(trace.reflection.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = trace.reflection[i] >= kMaskThreshold;
    const long long mask_pixels = std::count(mask.begin(), mask.end(), std::uint8_t(1));

    // Every picture is made before the first is written: a failure on the way writes nothing.
    std::vector<std::pair<std::string, Image>> pictures{{"reference.png", reference}};
    CompareReport report;
    report.reference = {args.spp, options.seed, trace.seconds, trace.rays, width, height, trace.threads};
    report.mask_threshold = kMaskThreshold;
    report.renderer = context.renderer();
    std::vector<std::vector<CaptionedImage>> grid;
    grid.push_back({{reference, "reference: " + std::to_string(args.spp) + " spp, " + fixed("%.1f", trace.seconds) + " s"},
                    {maskPicture(reference, mask), "reflection mask: " + std::to_string(mask_pixels) + " px"}});
    for (const Variant& v : variants) {
        const RasterResult raster = rasterize(v.scene, width, height, args.frames);
        const std::vector<float> delta_e = deltaEMap(reference, raster.image);
        VariantScore score{v.name, v.sets, raster.frame_ms, compareImages(reference, raster.image, delta_e, {}),
                           compareImages(reference, raster.image, delta_e, mask)};
        Image error = errorMapImage(delta_e, width, height);
        const std::string label = v.sets.empty() ? v.name : v.name + " (" + joined(v.sets) + ")";
        grid.push_back({{raster.image, label + ": raster " + fixed("%.1f", raster.frame_ms) + " ms"},
                        {error, v.name + ": dE mean " + fixed("%.2f", score.image.delta_e_mean) + ", p99 " +
                                    fixed("%.1f", score.image.delta_e_p99) + ", PSNR " +
                                    fixed("%.1f", score.image.psnr) + " dB"}});
        pictures.emplace_back("raster-" + v.name + ".png", raster.image);
        pictures.emplace_back("error-" + v.name + ".png", std::move(error));
        report.variants.push_back(std::move(score));
    }
    pictures.emplace_back("compare.png", compareGrid(grid));

    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error("-o", "", "cannot create the directory " + args.output + ": " + ec.message());
    for (const auto& [name, image] : pictures) writePng(image, file(name));
    writeTextFile(file("report.json"), reportJson(report));
    std::cout << reportMarkdown(report) << std::flush;
    std::fprintf(stderr, "speculum: wrote %s (reference %dx%d, %d spp, %.1f s; %zu variant%s; %s)\n",
                 args.output.c_str(), width, height, args.spp, trace.seconds, variants.size(),
                 variants.size() > 1 ? "s" : "", context.renderer().c_str());
    return 0;
}

}  // namespace speculum::cli
