// The scaled heat map: a ramp from black to yellow over [0, largest difference], and its scale
// written in the corner with a 3×5 pixel font of the digits and '/'.
#include "phonglab/core/image/heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

namespace phonglab {
namespace {

// Rows top to bottom, 3 bits each (4 = left column): 0-9 then '/'.
constexpr std::array<std::array<std::uint8_t, 5>, 11> kGlyphs{{{7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7},
                                                             {7, 1, 3, 1, 7}, {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7},
                                                             {7, 4, 7, 5, 7}, {7, 1, 1, 2, 2}, {7, 5, 7, 5, 7},
                                                             {7, 5, 7, 1, 7}, {1, 1, 2, 4, 4}}};

bool covered(const Image& image, int x, int y) { return image.pixel(x, y)[3] > 0; }

int rgb_difference(const std::uint8_t* p, const std::uint8_t* q) {
    return std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
}

void put(Image& image, int x, int y, std::array<std::uint8_t, 4> colour) {
    if (x >= 0 && y >= 0 && x < image.width && y < image.height) std::copy(colour.begin(), colour.end(), image.pixel(x, y));
}

// Black at 0, red at half the scale, yellow at the scale.
std::array<std::uint8_t, 4> ramp(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return {static_cast<std::uint8_t>(std::lround(std::min(t * 2.0, 1.0) * 255.0)),
            static_cast<std::uint8_t>(std::lround(std::max(t * 2.0 - 1.0, 0.0) * 255.0)), 0, 255};
}

// Draws `text` (digits and '/') in white, each font pixel k×k, its top left corner at (x, y).
void draw_text(Image& image, int x, int y, const std::string& text, int k) {
    for (char c : text) {
        const auto& glyph = kGlyphs[c == '/' ? 10 : c - '0'];
        for (int row = 0; row < 5 * k; ++row)
            for (int col = 0; col < 3 * k; ++col)
                if (glyph[row / k] & (4 >> (col / k))) put(image, x + col, y + row, {255, 255, 255, 255});
        x += 4 * k;
    }
}

// The legend: a grey box, the ramp, then "N/255"; scaled by the shorter side / 256: twice the size
// from 512 pixels on, three times from 768, and so on.
void draw_legend(Image& image, int largest) {
    const int k = std::max(1, std::min(image.width, image.height) / 256);
    std::string text = std::to_string(largest) + "/255";
    int width = k * (2 + 16 + 2 + 4 * static_cast<int>(text.size()) + 1);
    if (image.width < width || image.height < 12 * k) return;
    for (int y = 0; y < 9 * k; ++y)
        for (int x = 0; x < width; ++x) put(image, x, y, {64, 64, 64, 255});
    for (int x = 0; x < 16 * k; ++x)
        for (int y = 2 * k; y < 7 * k; ++y) put(image, 2 * k + x, y, ramp(x / (16.0 * k - 1.0)));
    draw_text(image, 20 * k, 2 * k, text, k);
}

}  // namespace

HeatMap difference_heatmap_scaled(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("difference_heatmap_scaled: the images differ in size");
    HeatMap heat{Image(a.width, a.height), 0, ""};
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (covered(a, x, y) == covered(b, x, y))
                heat.largest = std::max(heat.largest, rgb_difference(a.pixel(x, y), b.pixel(x, y)));
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (covered(a, x, y) != covered(b, x, y)) {
                put(heat.image, x, y, {0, 0, 255, 255});
                continue;
            }
            int d = rgb_difference(a.pixel(x, y), b.pixel(x, y));
            put(heat.image, x, y, ramp(heat.largest > 0 ? static_cast<double>(d) / heat.largest : 0.0));
        }
    draw_legend(heat.image, heat.largest);
    heat.legend = "black 0 to yellow " + std::to_string(heat.largest) +
                  "/255 (the largest difference, written in its top left corner); blue: covered in one image only";
    return heat;
}

}  // namespace phonglab
