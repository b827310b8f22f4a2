// The error figures of a render against the exact image: one pass over the pixels and a histogram of
// the per-channel differences (they are integers in [0, 255], so the percentile is exact).
#include "phonglab/core/render_error.h"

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

bool on_boundary(const Image& image, int x, int y) {
    constexpr int offsets[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& o : offsets) {
        int nx = x + o[0], ny = y + o[1];
        if (nx >= 0 && ny >= 0 && nx < image.width && ny < image.height && !covered(image, nx, ny))
            return true;
    }
    return false;
}

int percentile(const std::array<std::size_t, 256>& histogram, std::size_t samples, double share) {
    std::size_t seen = 0;
    for (int value = 0; value < 256; ++value) {
        seen += histogram[value];
        if (static_cast<double>(seen) >= share * static_cast<double>(samples)) return value;
    }
    return 255;
}

}  // namespace

double RenderError::silhouette_deviation() const {
    return silhouette_length > 0.0 ? static_cast<double>(coverage_mismatch) / silhouette_length : 0.0;
}

RenderError render_error(const Image& render, const Image& exact, const OutlineDistance& outline) {
    if (render.width != exact.width || render.height != exact.height)
        throw std::invalid_argument("render_error: the images differ in size (" +
                                    std::to_string(render.width) + "x" + std::to_string(render.height) +
                                    " and " + std::to_string(exact.width) + "x" +
                                    std::to_string(exact.height) + ")");
    RenderError error;
    std::array<std::size_t, 256> histogram{};
    std::size_t boundary = 0, total = 0;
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
            if (!in_render || !in_exact) continue;
            ++error.covered_both;
            const std::uint8_t *p = render.pixel(x, y), *q = exact.pixel(x, y);
            for (int c = 0; c < 3; ++c) {
                int difference = std::abs(int{p[c]} - int{q[c]});
                ++histogram[difference];
                total += static_cast<std::size_t>(difference);
                if (difference > error.max) error.max = difference;
            }
        }
    }
    if (outline && !error.silhouette_max) error.silhouette_max = 0.0;  // measured: no pixel strays
    error.silhouette_length = std::numbers::pi / 4.0 * static_cast<double>(boundary);
    std::size_t samples = 3 * error.covered_both;
    if (samples > 0) {
        error.mean = static_cast<double>(total) / static_cast<double>(samples);
        error.p99 = percentile(histogram, samples, 0.99);
    }
    return error;
}

bool meets(const RenderError& error, const ErrorTarget& target) {
    return error.silhouette_max && *error.silhouette_max <= target.max_silhouette_deviation &&
           error.mean <= target.max_mean;
}

}  // namespace phonglab
