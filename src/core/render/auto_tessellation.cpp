// The auto tessellation's choice between its two predictions, both judged on what the camera sees:
// the outline's (outline_predictor.h) and the shading's (shading_predictor.h), then the smallest even
// N meeting both targets.
#include "phonglab/core/render/auto_tessellation.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/render/outline_predictor.h"
#include "core/render/shading_predictor.h"

namespace phonglab {
namespace {

using tessellation::ShadingProbe;
using tessellation::silhouette_pieces;
using tessellation::SilhouettePiece;

// The sampled prediction lands within about 15 % of the measured mean: aim that far below the target
// so that the N it picks meets it when measured.
constexpr double kShadingMargin = 0.85;

int even_at_least(double n) {
    double clamped =
        std::clamp(n, static_cast<double>(kMinAutoTessellation), static_cast<double>(kMaxTessellation));
    int whole = static_cast<int>(std::ceil(clamped));
    return std::min(whole + whole % 2, kMaxTessellation);
}

// An even N in [start, kMaxTessellation] whose error(N) ≤ goal, within 6 % of the smallest (error
// taken to fall with N); nullopt when none. Most scenes meet it at the start (the silhouette's N): one
// evaluation. Otherwise the error's 1/N² fall gives the next guess, and a short bisection the rest.
template <class Error>
std::optional<int> smallest_even_from(int start, double goal, Error error) {
    double first = error(start);
    if (first <= goal) return start;
    int lo = start, hi = even_at_least(1.05 * start * std::sqrt(first / goal));
    while (error(hi) > goal) {
        if (hi == kMaxTessellation) return std::nullopt;
        lo = hi;
        hi = std::min(2 * hi, kMaxTessellation);
    }
    while (hi - lo > std::max(2, hi / 16)) {  // error(hi) ≤ goal < error(lo)
        int middle = (lo + hi) / 2;
        middle += middle % 2;
        (error(middle) <= goal ? hi : lo) = middle;
    }
    return hi;
}

}  // namespace

TessellationEstimate estimate_tessellation(const Scene& scene, int width, int height,
                                           const ErrorTarget& target) {
    TessellationEstimate estimate;
    double needed = 0.0;
    for (const SilhouettePiece& piece : silhouette_pieces(scene, width, height))
        needed = std::max(needed, piece.required_n(target.max_silhouette_deviation));
    estimate.silhouette_n = even_at_least(needed);
    bool silhouette_met = needed <= kMaxTessellation;
    ShadingProbe probe(scene, width, height);
    // The surface rate shades the true surface's point and normal whatever N is: only the outline
    // asks for more triangles.
    bool on_surface = scene.lighting.shading == ShadingRate::surface;
    std::optional<int> shading_n =
        on_surface ? std::optional<int>(estimate.silhouette_n)
                   : smallest_even_from(estimate.silhouette_n, kShadingMargin * target.max_mean,
                                        [&](int n) { return probe.mean_error(n); });
    estimate.shading_n = shading_n.value_or(kMaxTessellation);
    estimate.n = std::max(estimate.silhouette_n, estimate.shading_n);
    if (probe.at_pixel_centres()) estimate.n = std::max(estimate.n, kSmallObjectTessellation);
    estimate.target_met = silhouette_met && shading_n.has_value();
    return estimate;
}

double outline_target(int samples) {
    if (samples <= 1) return ErrorTarget{}.max_silhouette_deviation;
    return 0.25 / samples;
}

ErrorTarget error_target(const Scene& scene) {
    ErrorTarget target;
    target.max_silhouette_deviation = outline_target(scene.samples);
    return target;
}

TessellationEstimate estimate_tessellation(const Scene& scene, int width, int height) {
    return estimate_tessellation(scene, width, height, error_target(scene));
}

ObjectSettings resolved_object(const Scene& scene, int width, int height) {
    ObjectSettings object = scene.object;
    if (object.shape == Shape::egg && object.tessellation == kAutoTessellation)
        object.tessellation = estimate_tessellation(scene, width, height).n;
    return object;
}

const ObjectSettings& TessellationResolver::resolve(const Scene& scene, int width, int height) {
    Scene key = scene;
    key.overlays = {};  // what the estimate does not read
    key.background = {};
    if (!valid_ || width != width_ || height != height_ || !(key == scene_)) {
        resolved_ = resolved_object(scene, width, height);
        scene_ = key;
        width_ = width;
        height_ = height;
        valid_ = true;
    }
    return resolved_;
}

}  // namespace phonglab
