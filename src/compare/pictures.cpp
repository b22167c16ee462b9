// The pictures of a comparison: the ΔE colour map with its legend, and a labelled grid of
// captioned images. Text is stb_easy_font's quads filled as rectangles.
#include <stb_easy_font.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "speculum/compare.hpp"
#include "speculum/error.hpp"

namespace speculum {

namespace {

using Rgb = glm::u8vec3;

constexpr Rgb kBackground{28, 28, 30};
constexpr Rgb kText{232, 232, 232};
constexpr Rgb kJndMarker{64, 224, 255};  // cyan: stands out against every colour of inferno

// Matplotlib's inferno at eleven evenly spaced points (Smith and van der Walt 2015).
constexpr std::array<Rgb, 11> kInferno{{{0, 0, 4},
                                        {22, 11, 57},
                                        {66, 10, 104},
                                        {106, 23, 110},
                                        {147, 38, 103},
                                        {188, 55, 84},
                                        {221, 81, 58},
                                        {243, 120, 25},
                                        {252, 165, 10},
                                        {246, 215, 70},
                                        {252, 255, 164}}};

Image blank(int width, int height, Rgb color) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        image.rgba[i] = color.r;
        image.rgba[i + 1] = color.g;
        image.rgba[i + 2] = color.b;
        image.rgba[i + 3] = 255;
    }
    return image;
}

// Fills [x0, x1) × [y0, y1), clipped to the image.
void fill(Image& image, int x0, int y0, int x1, int y1, Rgb color) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
            p[0] = color.r, p[1] = color.g, p[2] = color.b, p[3] = 255;
        }
}

void blit(Image& target, const Image& source, int x0, int y0) {
    for (int y = 0; y < source.height && y0 + y < target.height; ++y)
        std::copy_n(&source.rgba[std::size_t(y) * source.width * 4],
                    std::size_t(std::min(source.width, target.width - x0)) * 4,
                    &target.rgba[(std::size_t(y0 + y) * target.width + x0) * 4]);
}

// stb_easy_font draws capitals 7 units tall above a baseline at y = 7 (descenders reach 9).
constexpr int kTextHeight = 9;

int textWidth(const std::string& text, int scale) {
    std::string copy = text;  // stb_easy_font takes char*
    return stb_easy_font_width(copy.data()) * scale;
}

// Draws `text` with its top-left corner at (x, y), each font unit `scale` pixels.
void drawText(Image& image, int x, int y, const std::string& text, Rgb color, int scale) {
    std::string copy = text;
    // stb_easy_font.h says ~270 bytes a character on average, but '8' takes 10 quads of 64 bytes,
    // and a short buffer silently drops strokes.
    std::vector<char> quads(copy.size() * 1024 + 64);
    const int count = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, quads.data(), int(quads.size()));
    for (int q = 0; q < count; ++q) {
        // Four vertices of 16 bytes (x, y, z, rgba); the quads are axis-aligned rectangles.
        float v[4][4];
        std::copy_n(&quads[std::size_t(q) * 64], 64, reinterpret_cast<char*>(v));
        const float qx0 = std::min({v[0][0], v[1][0], v[2][0], v[3][0]});
        const float qx1 = std::max({v[0][0], v[1][0], v[2][0], v[3][0]});
        const float qy0 = std::min({v[0][1], v[1][1], v[2][1], v[3][1]});
        const float qy1 = std::max({v[0][1], v[1][1], v[2][1], v[3][1]});
        fill(image, x + int(std::lround(qx0 * scale)), y + int(std::lround(qy0 * scale)),
             x + int(std::lround(qx1 * scale)), y + int(std::lround(qy1 * scale)), color);
    }
}

// `text`, shortened with ".." until it fits in `width` pixels.
std::string fitText(std::string text, int width, int scale) {
    if (textWidth(text, scale) <= width) return text;
    while (!text.empty() && textWidth(text + "..", scale) > width) text.pop_back();
    return text.empty() ? text : text + "..";
}

// One font unit in pixels for an image `width` wide: text stays readable on large images.
int textScale(int width) { return std::clamp(width / 360, 1, 4); }

std::string tickLabel(double value) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

// The legend strip under an error map: a title, the ramp, ticks and their labels.
Image legendStrip(int width) {
    const int s = textScale(width);
    const int margin = 4 * s;
    const int title_y = 3 * s, bar_y = title_y + kTextHeight * s + 2 * s, bar_h = 8 * s;
    const int label_y = bar_y + bar_h + 3 * s;
    Image strip = blank(width, label_y + kTextHeight * s + 3 * s, kBackground);

    const int bar_x0 = margin + textWidth("0", s) / 2, bar_x1 = width - margin - textWidth("10+", s) / 2;
    if (bar_x1 - bar_x0 < 8) return strip;  // too narrow for a legend
    const auto x_of = [&](double delta_e) {
        return bar_x0 + int(std::lround(delta_e / kErrorMapMaxDeltaE * (bar_x1 - bar_x0 - 1)));
    };
    for (int x = bar_x0; x < bar_x1; ++x)
        fill(strip, x, bar_y, x + 1, bar_y + bar_h,
             errorColor(kErrorMapMaxDeltaE * (x - bar_x0) / double(bar_x1 - bar_x0 - 1)));

    const std::string title = "CIEDE2000 dE (cyan: JND 2.3)";
    if (textWidth(title, s) <= width - 2 * margin) drawText(strip, margin, title_y, title, kText, s);
    else if (textWidth("dE00", s) <= width - 2 * margin) drawText(strip, margin, title_y, "dE00", kText, s);
    const int jnd_x = x_of(kJustNoticeableDeltaE);
    fill(strip, jnd_x, bar_y - 2 * s, jnd_x + s, bar_y + bar_h + 2 * s, kJndMarker);

    // Ticks every 1 ΔE; labels every 2 (or 5 when narrow), skipping any that would overlap.
    const double label_step = bar_x1 - bar_x0 >= 30 * textWidth("10+", s) / 3 ? 2.0 : 5.0;
    int last_label_end = -1;
    for (int i = 0; i <= int(kErrorMapMaxDeltaE); ++i) {
        const int x = x_of(i);
        fill(strip, x, bar_y + bar_h, x + s, bar_y + bar_h + 2 * s, kText);
        if (std::fmod(i, label_step) != 0.0) continue;
        const std::string label = i == int(kErrorMapMaxDeltaE) ? tickLabel(i) + "+" : tickLabel(i);
        const int left = std::clamp(x - textWidth(label, s) / 2, 0, width - textWidth(label, s));
        if (left <= last_label_end) continue;
        drawText(strip, left, label_y, label, kText, s);
        last_label_end = left + textWidth(label, s) + s;
    }
    return strip;
}

}  // namespace

glm::u8vec3 errorColor(double delta_e) {
    const double t = std::clamp(std::isnan(delta_e) ? 0.0 : delta_e / kErrorMapMaxDeltaE, 0.0, 1.0);
    const double pos = t * double(kInferno.size() - 1);
    const auto i = std::min(std::size_t(pos), kInferno.size() - 2);
    const double f = pos - double(i);
    const glm::dvec3 a(kInferno[i]), b(kInferno[i + 1]);
    const glm::dvec3 c = a + (b - a) * f;
    return {std::uint8_t(std::lround(c.r)), std::uint8_t(std::lround(c.g)), std::uint8_t(std::lround(c.b))};
}

Image errorMapImage(const std::vector<float>& delta_e, int width, int height) {
    if (width <= 0 || height <= 0 || delta_e.size() != std::size_t(width) * height)
        throw Error("", "", "the ΔE map does not match its size " + std::to_string(width) + "x" + std::to_string(height));
    const Image legend = legendStrip(width);
    Image image = blank(width, height + legend.height, kBackground);
    for (std::size_t i = 0; i < delta_e.size(); ++i) {
        const Rgb c = errorColor(delta_e[i]);
        image.rgba[i * 4] = c.r, image.rgba[i * 4 + 1] = c.g, image.rgba[i * 4 + 2] = c.b;
    }
    blit(image, legend, 0, height);
    return image;
}

Image compareGrid(const std::vector<std::vector<CaptionedImage>>& rows) {
    std::vector<int> column_width, row_height;
    for (const auto& row : rows) {
        int h = 0;
        for (std::size_t c = 0; c < row.size(); ++c) {
            if (column_width.size() <= c) column_width.push_back(0);
            column_width[c] = std::max(column_width[c], row[c].image.width);
            h = std::max(h, row[c].image.height);
        }
        row_height.push_back(h);
    }
    if (column_width.empty()) throw Error("", "", "a comparison grid needs at least one image");
    const int s = textScale(*std::max_element(column_width.begin(), column_width.end()));
    const int pad = 4 * s, caption_h = kTextHeight * s + 4 * s;
    int width = pad, height = pad;
    for (int w : column_width) width += w + pad;
    for (int h : row_height) height += caption_h + h + pad;

    Image grid = blank(width, height, kBackground);
    int y = pad;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        int x = pad;
        for (std::size_t c = 0; c < rows[r].size(); ++c) {
            const CaptionedImage& cell = rows[r][c];
            drawText(grid, x, y + 2 * s, fitText(cell.caption, column_width[c], s), kText, s);
            blit(grid, cell.image, x, y + caption_h);
            x += column_width[c] + pad;
        }
        y += caption_h + row_height[r] + pad;
    }
    return grid;
}

}  // namespace speculum
