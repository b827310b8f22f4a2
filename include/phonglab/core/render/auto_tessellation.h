// "tessellation": "auto": the smallest even N whose image is predicted to meet the error target at the
// output size, derived from the egg's geometry, the camera, the viewport and the lighting — never by
// rendering. docs/auto-tessellation.md states the criterion.
#pragma once

#include "phonglab/core/image/render_error.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// The smallest N "auto" picks: below it the egg's mesh is empty (N = 2: every row a pole) or a
// handful of facets, whatever the view.
inline constexpr int kMinAutoTessellation = 8;

// The least N "auto" picks for a small egg, one whose part of the image spans at most 32 × 32 pixels:
// the shading prediction then samples its pixel centres alone, a handful for a tiny egg, and misses
// what lies between them (a per-vertex highlight over 21 pixels measured 40/255 at one of them at
// N = 8, 0/255 from N = 16 up). At this size the mesh's cost hardly matters: 8k triangles.
inline constexpr int kSmallObjectTessellation = 64;

// The largest distance, in pixels, between the egg's true silhouette and the N-mesh's where the
// mesh's outline is in the image (or within a pixel of it): the chord sagitta (|II(Δ)| / 8 for a
// triangle's diagonal Δ = (1/N, 1/N), the profile's and the circle's curvature together) at each
// silhouette point, projected to pixels at that point.
double predicted_silhouette_deviation(const Scene& scene, int n, int width, int height);

// The mean per-channel colour error, in 1/255 units, over the egg's pixels: at the rays through a
// grid of at most 32 × 32 over the part of the image the egg can cover (its pixel centres when that
// is small) that meet the exact surface, the N-mesh's triangle on the same ray interpolated as GL
// does (the normal and position per fragment, the colour per vertex) against shade() of the exact
// surface point.
double predicted_shading_error(const Scene& scene, int n, int width, int height);

struct TessellationEstimate {
    // smallest even N ≥ kMinAutoTessellation whose predicted outline stays within
    // target.max_silhouette_deviation wherever it is seen
    int silhouette_n = 0;
    // an even N ≥ silhouette_n with predicted_shading_error ≤ 0.9 · target.max_mean, within 6 % of the
    // smallest
    int shading_n = 0;
    // the larger of the two, and at least kSmallObjectTessellation for a small egg, within
    // [kMinAutoTessellation, kMaxTessellation]
    int n = 0;
    // False when even kMaxTessellation is predicted to miss the target (n is then kMaxTessellation or
    // what the silhouette allows): render and the viewer say so.
    bool target_met = true;
};

// The outline's target for K samples per pixel, in pixels. One sample: ½, since the one-pixel
// staircase of the coverage hides a smaller polygon error. K > 1: the resolve blends the background
// in steps of 1/K of a pixel, so the mesh's outline must stay within a quarter of that step, 1/(4K),
// for the samples to pay off (docs/auto-tessellation.md has the measurements behind the quarter).
double outline_target(int samples);

// The scene's target: the outline's for its samples per pixel, the mean's 1/255.
ErrorTarget error_target(const Scene& scene);

// For the egg. The silhouette bound holds everywhere, so the measured mean deviation (RenderError's)
// comes out below it; the shading prediction keeps a 10 % margin for its own sampling error.
TessellationEstimate estimate_tessellation(const Scene& scene, int width, int height,
                                           const ErrorTarget& target);
// With the scene's own target, error_target(scene): what "auto" resolves to.
TessellationEstimate estimate_tessellation(const Scene& scene, int width, int height);

// The scene's object with "auto" replaced by estimate_tessellation's N for this target size; any
// other object is returned as it is. build_object_mesh takes what this returns.
ObjectSettings resolved_object(const Scene& scene, int width, int height);

// resolved_object, remembered: a frame whose scene (overlays and background aside) and size did not
// change costs a comparison, not an estimate.
class TessellationResolver {
public:
    const ObjectSettings& resolve(const Scene& scene, int width, int height);

private:
    bool valid_ = false;
    Scene scene_;
    int width_ = 0, height_ = 0;
    ObjectSettings resolved_;
};

}  // namespace phonglab
