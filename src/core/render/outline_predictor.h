// The auto tessellation's outline prediction: the silhouette's chord sagitta in pixels (closed form
// per silhouette point, ∝ 1/N², wherever the mesh's outline could enter the image).
// Private to auto_tessellation.cpp and its predictors.
#pragma once

#include <vector>

#include "phonglab/core/scene/scene.h"

namespace phonglab::tessellation {

// A piece of the silhouette between two neighbouring sample points: its sagitta at N = 1 in pixels
// (the larger of its ends) and how far it lies outside the image.
struct SilhouettePiece {
    double deviation_at_unit_n;
    double outside;

    // The smallest N at which this piece keeps the mesh's outline within `allowed` pixels of the true
    // one, or far enough outside the image (beyond a pixel) not to be seen: N² ≥ D / allowed, or
    // N² > D / (outside − 1).
    double required_n(double allowed) const {
        double within = std::sqrt(deviation_at_unit_n / allowed);
        return outside > 1.0 ? std::min(within, std::sqrt(deviation_at_unit_n / (outside - 1.0))) : within;
    }
    bool seen_at(int n) const { return outside <= deviation_at_unit_n / (static_cast<double>(n) * n) + 1.0; }
};

// The silhouette, sampled at 1024 circles of latitude over u ∈ (0, ½) (the rotation covers the whole
// egg with them), two points on each, joined into pieces along each branch.
std::vector<SilhouettePiece> silhouette_pieces(const Scene& scene, int width, int height);

// The largest sagitta in pixels at N of the pieces that are seen.
double deviation_at(const std::vector<SilhouettePiece>& pieces, int n);

}  // namespace phonglab::tessellation
