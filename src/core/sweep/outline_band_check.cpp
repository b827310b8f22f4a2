// The sweep's check of a multisampled view's outline: the auto N against N = 256, both at the view's
// samples per pixel, on the area-sampled truth's outline band.
#include <algorithm>

#include "phonglab/core/render/area_truth.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/sweep/verification_sweep.h"

namespace phonglab {
namespace {

constexpr int kFineTessellation = 256;

// 8 rays per pixel each way, 4 for views over 512 pixels on a side: at most 4096² rays.
int truth_factor(int width, int height) {
    return std::max(width, height) > 512 ? 4 : kAreaTruthFactor;
}

}  // namespace

std::optional<OutlineBandCheck> check_outline_band(const SweepCase& c, const GpuRender& gpu) {
    const Scene& scene = c.scene;
    if (scene.object.shape != Shape::egg || scene.samples <= 1 || !near_plane_clear(scene, c.width, c.height))
        return std::nullopt;
    OutlineBandCheck check;
    check.truth_factor = truth_factor(c.width, c.height);
    const Image truth = area_truth(scene, c.width, c.height, check.truth_factor);
    OutlineBandError at_auto = outline_band_error(gpu(scene, c.width, c.height), truth);
    Scene fine = scene;
    fine.object.tessellation = kFineTessellation;
    check.pixels = at_auto.pixels;
    check.auto_rmse = at_auto.rmse;
    check.fine_rmse = outline_band_error(gpu(fine, c.width, c.height), truth).rmse;
    return check;
}

}  // namespace phonglab
