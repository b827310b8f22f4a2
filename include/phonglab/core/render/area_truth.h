// The area-sampled truth an image with several samples per pixel is judged against, and the error
// at its outline, where samples per pixel change anything.
#pragma once

#include <cstddef>

#include "phonglab/core/image/image.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// How many times finer the truth is rendered along each axis before its blocks are averaged.
inline constexpr int kAreaTruthFactor = 8;

// The exact image (point-sampled, the object alone) at `factor` times the size, each factor × factor
// block averaged into one pixel: colour and alpha the mean of its 64 pixel centres, rounded once.
Image area_truth(const Scene& scene, int width, int height, int factor = kAreaTruthFactor);

// The root mean square of the per-channel (R, G, B) difference, in 1/255, over the outline band:
// the pixels the truth covers partly (alpha strictly between 0 and 255).
struct OutlineBandError {
    std::size_t pixels = 0;
    double rmse = 0.0;
};
OutlineBandError outline_band_error(const Image& image, const Image& truth);

}  // namespace phonglab
