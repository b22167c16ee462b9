// The report of a comparison: report.json for scripts, a Markdown table for people.
#include <cmath>
#include <cstdio>
#include <span>

#include <nlohmann/json.hpp>

#include "image/output_file.hpp"
#include "speculum/compare.hpp"

namespace speculum {

namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity or NaN: a figure that is not finite is null (identical images' PSNR,
// an empty mask's figures).
Json number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json metricsJson(const ImageMetrics& m) {
    return Json{{"pixels", m.pixels},
                {"psnr", number(m.psnr)},
                {"ssim", number(m.ssim)},
                {"delta_e_mean", number(m.delta_e_mean)},
                {"delta_e_p99", number(m.delta_e_p99)},
                {"over_jnd", number(m.over_jnd)}};
}

std::string format(const char* pattern, double value) {
    if (std::isnan(value)) return "-";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

// A table cell: '|' would end it early.
std::string cell(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

std::string metricCells(const ImageMetrics& m) {
    return " | " + format("%.2f", m.psnr) + " | " + format("%.4f", m.ssim) + " | " + format("%.2f", m.delta_e_mean) +
           " | " + format("%.2f", m.delta_e_p99) + " | " + format("%.2f", 100.0 * m.over_jnd);
}

}  // namespace

std::string reportJson(const CompareReport& report) {
    Json out;
    out["reference"] = {{"spp", report.reference.spp},
                        {"seed", report.reference.seed},
                        {"seconds", number(report.reference.seconds)},
                        {"rays", report.reference.rays},
                        {"width", report.reference.width},
                        {"height", report.reference.height},
                        {"threads", report.reference.threads}};
    out["mask_threshold"] = report.mask_threshold;
    out["renderer"] = report.renderer;
    Json variants = Json::array();
    for (const VariantScore& v : report.variants)
        variants.push_back({{"name", v.name},
                            {"sets", v.sets},
                            {"frame_ms", number(v.frame_ms)},
                            {"image", metricsJson(v.image)},
                            {"reflection", metricsJson(v.reflection)}});
    out["variants"] = std::move(variants);
    return out.dump(2) + "\n";
}

std::string reportMarkdown(const CompareReport& report) {
    std::string out =
        "| variant | sets | frame ms | PSNR dB | SSIM | ΔE mean | ΔE p99 | >JND % "
        "| refl. pixels | refl. PSNR dB | refl. SSIM | refl. ΔE mean | refl. ΔE p99 | refl. >JND % |\n"
        "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const VariantScore& v : report.variants) {
        std::string sets;
        for (const std::string& s : v.sets) sets += (sets.empty() ? "`" : ", `") + s + "`";
        out += "| " + cell(v.name) + " | " + cell(sets.empty() ? "-" : sets) + " | " + format("%.2f", v.frame_ms) +
               metricCells(v.image) + " | " + std::to_string(v.reflection.pixels) + metricCells(v.reflection) +
               " |\n";
    }
    return out;
}

void writeTextFile(const std::string& path, const std::string& text) {
    writeOutputFile(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace speculum
