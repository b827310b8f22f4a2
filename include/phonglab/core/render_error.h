// How far a render is from the exact image (exact_renderer.h): coverage, and the colour error where
// both cover a pixel — the figures the speed/accuracy study reports and the auto tessellation targets.
#pragma once

#include <cstddef>

#include "phonglab/core/image.h"

namespace phonglab {

struct RenderError {
    std::size_t coverage_mismatch = 0;  // pixels covered (alpha > 0) in one image only
    double silhouette_length = 0.0;     // the exact silhouette's length in pixels (see render_error)
    std::size_t covered_both = 0;
    // Per channel (R, G, B each a sample) over the pixels covered in both, in 1/255 units.
    double mean = 0.0;
    int p99 = 0;  // the smallest error that at least 99 % of the samples do not exceed
    int max = 0;

    // The mean distance between the two silhouettes in pixels: the area between them (the mismatched
    // pixels) over the silhouette's length. 0 when the exact image covers nothing.
    double silhouette_deviation() const;
};

// `exact`'s silhouette length is π/4 times its covered pixels that have an uncovered 4-neighbour inside
// the image (the 4-connected boundary measures a curve's L1 length; π/4 is the mean of L2 / L1 over
// all directions, exact for a disc). Throws std::invalid_argument when the sizes differ.
RenderError render_error(const Image& render, const Image& exact);

// The image-error target of "tessellation": "auto": silhouettes within half a pixel and a colour
// error under 1/255 on average.
struct ErrorTarget {
    double max_silhouette_deviation = 0.5;  // pixels
    double max_mean = 1.0;                  // 1/255 units
};

bool meets(const RenderError& error, const ErrorTarget& target = {});

}  // namespace phonglab
