// The image match (docs/image-match.md): something drawn, coverage up to the shorter silhouette, a
// tight interior, an edge band that may shift by one pixel, an identical background; the reference's
// ties decided as the GPU decided them; and the heat map that shows where two images differ.
#include "phonglab/core/image/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace phonglab {
namespace {

void require_same_size(const Image& a, const Image& b, const char* who) {
    if (a.width == b.width && a.height == b.height) return;
    throw std::invalid_argument(std::string(who) + ": the images differ in size (" + std::to_string(a.width) +
                                "x" + std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
}

bool inside(const Image& image, int x, int y) {
    return x >= 0 && y >= 0 && x < image.width && y < image.height;
}
bool covered(const Image& image, int x, int y) {
    return image.pixel(x, y)[3] > 0;
}

int channel_difference(const std::uint8_t* p, const std::uint8_t* q, int channels) {
    int largest = 0;
    for (int c = 0; c < channels; ++c) largest = std::max(largest, std::abs(int{p[c]} - int{q[c]}));
    return largest;
}
int rgb_difference(const std::uint8_t* p, const std::uint8_t* q) {
    return channel_difference(p, q, 3);
}

// The pixel and all 8 neighbours covered (a pixel on the image border has no full neighbourhood).
bool covered_neighbourhood(const Image& image, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (!inside(image, x + dx, y + dy) || !covered(image, x + dx, y + dy)) return false;
    return true;
}

// A covered pixel with an uncovered 4-neighbour, or on the border: where coverage may honestly differ.
bool on_silhouette(const Image& image, int x, int y) {
    if (!covered(image, x, y)) return false;
    constexpr int offsets[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& o : offsets)
        if (!inside(image, x + o[0], y + o[1]) || !covered(image, x + o[0], y + o[1])) return true;
    return false;
}

// Some pixel of `other` within one pixel of (x, y) has every channel, alpha too, within tolerance.
bool matched_nearby(const std::uint8_t* p, const Image& other, int x, int y, int tolerance) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (inside(other, x + dx, y + dy) &&
                channel_difference(p, other.pixel(x + dx, y + dy), 4) <= tolerance)
                return true;
    return false;
}

void judge(Comparison& c, double interior_total, const CompareTolerances& tolerances) {
    if (c.interior_pixels > 0) c.interior_mean_diff = interior_total / static_cast<double>(c.interior_pixels);
    c.coverage_ok = c.coverage_mismatch <= c.silhouette_pixels;
    c.interior_ok = c.interior_max_diff <= tolerances.interior_max;
    c.edge_ok =
        static_cast<double>(c.edge_within) >= tolerances.edge_fraction * static_cast<double>(c.edge_pixels);
    c.background_ok = c.background_mismatch == 0;
}

const char* verdict(bool ok) {
    return ok ? "PASS" : "FAIL";
}

// The heat map's ramp: black at 0, red at 8/255, yellow from 16/255 on.
void heat_colour(int difference, std::uint8_t* out) {
    double t = std::min(difference, 16) / 16.0;
    out[0] = static_cast<std::uint8_t>(std::lround(std::min(t * 2.0, 1.0) * 255.0));
    out[1] = static_cast<std::uint8_t>(std::lround(std::max(t * 2.0 - 1.0, 0.0) * 255.0));
    out[2] = 0;
    out[3] = 255;
}

}  // namespace

TieResolution resolve_ties(const Image& gpu, const Image& reference, const Image& alternative) {
    require_same_size(alternative, reference, "resolve_ties");
    return resolve_ties(gpu, reference, std::vector<Image>{alternative});
}

TieResolution resolve_ties(const Image& gpu, const Image& reference, const std::vector<Image>& alternatives) {
    require_same_size(gpu, reference, "resolve_ties");
    for (const Image& alternative : alternatives) require_same_size(alternative, reference, "resolve_ties");
    TieResolution resolved{reference};
    for (std::size_t i = 0; i < reference.rgba.size(); i += 4) {
        const std::uint8_t *g = &gpu.rgba[i], *r = &reference.rgba[i], *nearest = r;
        bool marked = false;
        for (const Image& alternative : alternatives) {
            const std::uint8_t* a = &alternative.rgba[i];
            if (channel_difference(a, r, 4) == 0) continue;  // not a tie in this layer
            marked = true;
            if (channel_difference(g, a, 4) < channel_difference(g, nearest, 4)) nearest = a;
        }
        resolved.marked += marked;
        if (nearest != r) {
            std::copy_n(nearest, 4, &resolved.image.rgba[i]);
            ++resolved.used;
        }
    }
    return resolved;
}

Comparison compare_images(const Image& a, const Image& b, const CompareTolerances& tolerances) {
    require_same_size(a, b, "compare_images");
    Comparison c;
    double interior_total = 0.0;
    std::size_t silhouette_a = 0, silhouette_b = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            bool in_a = covered(a, x, y), in_b = covered(b, x, y);
            const std::uint8_t *pa = a.pixel(x, y), *pb = b.pixel(x, y);
            if (on_silhouette(a, x, y)) ++silhouette_a;
            if (on_silhouette(b, x, y)) ++silhouette_b;
            c.covered_a += in_a;
            c.covered_b += in_b;
            if (in_a != in_b) ++c.coverage_mismatch;
            if (!in_a && !in_b) {
                if (rgb_difference(pa, pb) != 0) ++c.background_mismatch;
            } else if (covered_neighbourhood(a, x, y) && covered_neighbourhood(b, x, y)) {
                int d = rgb_difference(pa, pb);
                ++c.interior_pixels;
                interior_total += d;
                if (c.worst_x < 0 || d > c.interior_max_diff) {
                    c.interior_max_diff = d;
                    c.worst_x = x;
                    c.worst_y = y;
                }
            } else {
                // Both ways: each image's pixel must be found in the other within a one-pixel shift.
                ++c.edge_pixels;
                if (matched_nearby(pa, b, x, y, tolerances.edge_max) &&
                    matched_nearby(pb, a, x, y, tolerances.edge_max))
                    ++c.edge_within;
            }
        }
    }
    c.silhouette_pixels = std::min(silhouette_a, silhouette_b);
    judge(c, interior_total, tolerances);
    return c;
}

std::string describe(const Comparison& c, const CompareTolerances& tolerances) {
    char drawn[160], line[4][256];
    if (c.both_empty())
        std::snprintf(drawn, sizeof drawn,
                      "drawn:      both images are empty (no covered pixel): nothing to compare: FAIL");
    else
        std::snprintf(drawn, sizeof drawn, "drawn:      %zu and %zu pixels covered: PASS", c.covered_a,
                      c.covered_b);
    std::snprintf(line[0], sizeof line[0],
                  "coverage:   %zu pixels covered in one image only, allowed %zu (the shorter silhouette): %s",
                  c.coverage_mismatch, c.silhouette_pixels, verdict(c.coverage_ok));
    if (c.interior_pixels > 0)
        std::snprintf(line[1], sizeof line[1],
                      "interior:   %zu pixels, max %d/255 at (%d, %d), mean %.3f/255, allowed %d/255: %s",
                      c.interior_pixels, c.interior_max_diff, c.worst_x, c.worst_y, c.interior_mean_diff,
                      tolerances.interior_max, verdict(c.interior_ok));
    else
        std::snprintf(line[1], sizeof line[1], "interior:   no pixels: %s", verdict(c.interior_ok));
    double share = c.edge_pixels > 0
                       ? 100.0 * static_cast<double>(c.edge_within) / static_cast<double>(c.edge_pixels)
                       : 100.0;
    std::snprintf(line[2], sizeof line[2],
                  "edge band:  %zu of %zu pixels within %d/255 after a shift of at most one pixel (%.2f %%, "
                  "need %.2f %%): %s",
                  c.edge_within, c.edge_pixels, tolerances.edge_max, share, 100.0 * tolerances.edge_fraction,
                  verdict(c.edge_ok));
    std::snprintf(line[3], sizeof line[3], "background: %zu pixels differ, allowed 0: %s",
                  c.background_mismatch, verdict(c.background_ok));
    std::string text = std::string(drawn) + "\n" + line[0] + "\n" + line[1] + "\n" + line[2] + "\n" + line[3] + "\n";
    if (c.lines_judged == 0) return text;
    text += "lines:      " + std::to_string(c.lines_judged) + " judged as lines (GL's count +-1, one run, each " +
            "fragment within a pixel), " + std::to_string(c.lines_failed) + " failed: " + verdict(c.lines_ok) + "\n";
    for (const std::string& failure : c.line_failures) text += "            " + failure + "\n";
    if (c.line_failures.size() < c.lines_failed)
        text += "            and " + std::to_string(c.lines_failed - c.line_failures.size()) + " more\n";
    return text;
}

Image difference_heatmap(const Image& a, const Image& b) {
    require_same_size(a, b, "difference_heatmap");
    Image heat(a.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            std::uint8_t* out = heat.pixel(x, y);
            if (covered(a, x, y) != covered(b, x, y)) {
                constexpr std::uint8_t blue[4] = {0, 0, 255, 255};
                std::copy(blue, blue + 4, out);
            } else {
                heat_colour(rgb_difference(a.pixel(x, y), b.pixel(x, y)), out);
            }
        }
    }
    return heat;
}

}  // namespace phonglab
