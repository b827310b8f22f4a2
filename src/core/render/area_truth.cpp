// The exact image rendered finer and averaged down, and the error over the pixels it covers partly.
#include "phonglab/core/render/area_truth.h"

#include <cmath>
#include <stdexcept>

#include "phonglab/core/render/exact_renderer.h"

namespace phonglab {
namespace {

// The mean of one factor × factor block of `fine`, channel by channel, rounded to 8 bits.
void average_block(const Image& fine, int x, int y, int factor, std::uint8_t* out) {
    double sum[4] = {0.0, 0.0, 0.0, 0.0};
    for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) {
            const std::uint8_t* p = fine.pixel(x * factor + i, y * factor + j);
            for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
    for (int c = 0; c < 4; ++c) out[c] = static_cast<std::uint8_t>(std::nearbyint(sum[c] / (factor * factor)));
}

}  // namespace

Image area_truth(const Scene& scene, int width, int height, int factor) {
    Scene point_sampled = scene;
    point_sampled.samples = 1;
    const Image fine = render_exact(point_sampled, width * factor, height * factor);
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) average_block(fine, x, y, factor, image.pixel(x, y));
    return image;
}

OutlineBandError outline_band_error(const Image& image, const Image& truth) {
    if (image.width != truth.width || image.height != truth.height)
        throw std::invalid_argument("outline_band_error: the images differ in size");
    OutlineBandError error;
    double squares = 0.0;
    for (int y = 0; y < truth.height; ++y)
        for (int x = 0; x < truth.width; ++x) {
            const std::uint8_t *t = truth.pixel(x, y), *p = image.pixel(x, y);
            if (t[3] == 0 || t[3] == 255) continue;
            ++error.pixels;
            for (int c = 0; c < 3; ++c) squares += (double(p[c]) - t[c]) * (double(p[c]) - t[c]);
        }
    if (error.pixels > 0) error.rmse = std::sqrt(squares / (3.0 * static_cast<double>(error.pixels)));
    return error;
}

}  // namespace phonglab
