// How far a render is from the exact image (exact_renderer.h): coverage, and the colour error where
// both cover a pixel — the figures the speed/accuracy study reports and the auto tessellation targets.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "phonglab/core/image/image.h"

namespace phonglab {

// The distance, in pixels, from the centre of pixel (x, row) to the exact silhouette when that is
// more than `floor`; any value ≤ floor otherwise (so a search for the largest can skip most pixels).
// exact_renderer.h's exact_outline_distance makes one by casting rays.
using OutlineDistance = std::function<double(int x, int row, double floor)>;

struct RenderError {
    // Which truth the figures are against: the exact image's rays per pixel. 1: point-sampled (one ray
    // through each pixel centre, as a one-sample GPU image samples); K > 1: area-sampled (render_exact's
    // average of K rays over the pixel: what the pixel's area shows).
    int truth_samples = 1;
    std::size_t coverage_mismatch = 0;  // pixels covered (alpha > 0) in one image only
    double silhouette_length = 0.0;     // the exact silhouette's length in pixels (see render_error)
    // The largest distance from a mismatched pixel's centre to the exact silhouette: how far the
    // render's outline strays, seen at pixel centres. Only with an OutlineDistance to ask.
    std::optional<double> silhouette_max;
    std::size_t covered_both = 0;
    // Per channel (R, G, B each a sample), in 1/255 units: against the point-sampled truth over the
    // pixels covered in both; against an area-sampled one over the pixels covered in either, the RGB
    // as they are (an uncovered pixel holds the background, a partly covered one its blend with it).
    double mean = 0.0;
    int p99 = 0;  // the smallest error that at least 99 % of the samples do not exceed
    int max = 0;
    // Against an area-sampled truth only: the same over the outline pixels, those not fully covered
    // (alpha 255) or empty (alpha 0) in both images — where multisampling changes anything.
    std::size_t outline_pixels = 0;
    double outline_mean = 0.0;
    int outline_p99 = 0;

    // "point-sampled truth" or "area-sampled truth (K rays per pixel)": what the tables print.
    std::string truth_name() const;

    // The mean distance between the two silhouettes in pixels: the area between them (the mismatched
    // pixels) over the silhouette's length. 0 when the exact image covers nothing.
    double silhouette_deviation() const;
};

// `exact`'s silhouette length is π/4 times its covered pixels that have an uncovered 4-neighbour inside
// the image (the 4-connected boundary measures a curve's L1 length; π/4 is the mean of L2 / L1 over
// all directions, exact for a disc). silhouette_max is set when `outline` is given. `exact_samples`:
// the rays per pixel `exact` was rendered with (scene.samples of render_exact). Throws
// std::invalid_argument when the sizes differ or exact_samples < 1.
RenderError render_error(const Image& render, const Image& exact, const OutlineDistance& outline = nullptr,
                         int exact_samples = 1);

// The image-error target of "tessellation": "auto": the outline within half a pixel of the true one
// everywhere, and a colour error under 1/255 on average.
struct ErrorTarget {
    double max_silhouette_deviation = 0.5;  // pixels, the largest (RenderError::silhouette_max)
    double max_mean = 1.0;                  // 1/255 units
};

// False when silhouette_max was not measured: an unmeasured outline meets no target.
bool meets(const RenderError& error, const ErrorTarget& target = {});

}  // namespace phonglab
