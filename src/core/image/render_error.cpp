// The error figures of a render against the exact image: one pass over the pixels and a histogram of
// the per-channel differences (they are integers in [0, 255], so the percentile is exact).
#include "phonglab/core/image/render_error.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

namespace phonglab {
namespace {

bool covered(const Image& image, int x, int y) {
    return image.pixel(x, y)[3] > 0;
}

bool partly_covered(const Image& image, int x, int y) {
    return image.pixel(x, y)[3] > 0 && image.pixel(x, y)[3] < 255;
}

// The per-channel differences of the compared pixels, counted as integers in [0, 255].
struct Histogram {
    std::array<std::size_t, 256> count{};
    std::size_t samples = 0, total = 0;
    int max = 0;

    void add(const std::uint8_t* p, const std::uint8_t* q) {
        for (int c = 0; c < 3; ++c) {
            int difference = std::abs(int{p[c]} - int{q[c]});
            ++count[difference];
            total += static_cast<std::size_t>(difference);
            max = std::max(max, difference);
            ++samples;
        }
    }
    double mean() const {
        return samples > 0 ? static_cast<double>(total) / static_cast<double>(samples) : 0.0;
    }
    int percentile(double share) const {
        if (samples == 0) return 0;
        std::size_t seen = 0;
        for (int value = 0; value < 256; ++value) {
            seen += count[value];
            if (static_cast<double>(seen) >= share * static_cast<double>(samples)) return value;
        }
        return 255;
    }
};

bool on_boundary(const Image& image, int x, int y) {
    constexpr int offsets[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& o : offsets) {
        int nx = x + o[0], ny = y + o[1];
        if (nx >= 0 && ny >= 0 && nx < image.width && ny < image.height && !covered(image, nx, ny))
            return true;
    }
    return false;
}

}  // namespace

std::string RenderError::truth_name() const {
    return truth_samples == 1 ? "point-sampled truth"
                              : "area-sampled truth (" + std::to_string(truth_samples) + " rays per pixel)";
}

double RenderError::silhouette_deviation() const {
    return silhouette_length > 0.0 ? static_cast<double>(coverage_mismatch) / silhouette_length : 0.0;
}

RenderError render_error(const Image& render, const Image& exact, const OutlineDistance& outline,
                         int exact_samples) {
    if (render.width != exact.width || render.height != exact.height)
        throw std::invalid_argument("render_error: the images differ in size (" +
                                    std::to_string(render.width) + "x" + std::to_string(render.height) +
                                    " and " + std::to_string(exact.width) + "x" +
                                    std::to_string(exact.height) + ")");
    if (exact_samples < 1)
        throw std::invalid_argument("render_error: the truth's rays per pixel must be >= 1");
    RenderError error;
    error.truth_samples = exact_samples;
    const bool area = exact_samples > 1;
    Histogram colour, at_outline;
    std::size_t boundary = 0;
    for (int y = 0; y < exact.height; ++y) {
        for (int x = 0; x < exact.width; ++x) {
            bool in_render = covered(render, x, y), in_exact = covered(exact, x, y);
            if (in_exact && on_boundary(exact, x, y)) ++boundary;
            if (in_render != in_exact) {
                ++error.coverage_mismatch;
                if (outline)
                    error.silhouette_max = std::max(error.silhouette_max.value_or(0.0),
                                                    outline(x, y, error.silhouette_max.value_or(0.0)));
            }
            error.covered_both += in_render && in_exact;
            const std::uint8_t *p = render.pixel(x, y), *q = exact.pixel(x, y);
            if (!area) {
                if (in_render && in_exact) colour.add(p, q);
                continue;
            }
            if (!in_render && !in_exact) continue;
            colour.add(p, q);
            bool both_full = p[3] == 255 && q[3] == 255;
            if (!both_full || partly_covered(render, x, y) || partly_covered(exact, x, y)) {
                ++error.outline_pixels;
                at_outline.add(p, q);
            }
        }
    }
    if (outline && !error.silhouette_max) error.silhouette_max = 0.0;  // measured: no pixel strays
    error.silhouette_length = std::numbers::pi / 4.0 * static_cast<double>(boundary);
    error.mean = colour.mean();
    error.p99 = colour.percentile(0.99);
    error.max = colour.max;
    error.outline_mean = at_outline.mean();
    error.outline_p99 = at_outline.percentile(0.99);
    return error;
}

bool meets(const RenderError& error, const ErrorTarget& target) {
    return error.silhouette_max && *error.silhouette_max <= target.max_silhouette_deviation &&
           error.mean <= target.max_mean;
}

}  // namespace phonglab
