// The sweep's outline band check with a stand-in GPU: which views it judges, the two renders it asks
// for (the view's own N, then N = 256), the truth's rays per pixel by the view's size, and the
// figures it reports against the area-sampled truth.
#include "catch_compat.h"

#include <vector>

#include "phonglab/core/render/area_truth.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/core/sweep/verification_sweep.h"

using namespace phonglab;

namespace {

// The default egg at 4 samples per pixel, 64×64: a view the check judges.
SweepCase egg_case(int width = 64, int height = 64) {
    SweepCase c;
    c.scene = default_scene();
    c.scene.overlays = {false, 1.0, false};
    c.scene.samples = 4;
    c.width = width;
    c.height = height;
    return c;
}

}  // namespace

TEST_CASE("check_outline_band judges only egg views of several samples with a clear near plane",
          "[outline_band]") {
    int calls = 0;
    const GpuRender counting = [&calls](const Scene&, int width, int height) {
        ++calls;
        return Image(width, height);
    };
    SweepCase sphere = egg_case();
    sphere.scene.object.shape = Shape::sphere;
    CHECK_FALSE(check_outline_band(sphere, counting));
    SweepCase one_sample = egg_case();
    one_sample.scene.samples = 1;
    CHECK_FALSE(check_outline_band(one_sample, counting));
    SweepCase close = egg_case();
    close.scene.camera.eye = {0.0, 0.0, 1.0};  // inside the egg: its near plane cuts the surface
    REQUIRE_FALSE(near_plane_clear(close.scene, close.width, close.height));
    CHECK_FALSE(check_outline_band(close, counting));
    CHECK(calls == 0);  // a view it does not judge costs no render
}

TEST_CASE("check_outline_band renders the view at its own N then at 256 and scores each against the truth",
          "[outline_band]") {
    const SweepCase c = egg_case();
    const Image truth = area_truth(c.scene, c.width, c.height, kAreaTruthFactor);
    std::vector<int> tessellations;
    // The view's own N draws the truth itself (no error); N = 256 draws nothing (the whole band wrong).
    const GpuRender gpu = [&](const Scene& scene, int width, int height) {
        tessellations.push_back(scene.object.tessellation);
        CHECK(scene.samples == 4);  // both renders at the view's samples per pixel
        return scene.object.tessellation == 256 ? Image(width, height) : truth;
    };
    std::optional<OutlineBandCheck> check = check_outline_band(c, gpu);
    REQUIRE(check);
    CHECK(tessellations == std::vector<int>{c.scene.object.tessellation, 256});
    CHECK(check->truth_factor == 8);
    const OutlineBandError blank = outline_band_error(Image(c.width, c.height), truth);
    REQUIRE(blank.pixels > 0);  // the egg's outline crosses pixels the truth covers partly
    CHECK(check->pixels == blank.pixels);
    CHECK(check->auto_rmse == 0.0);
    CHECK(check->fine_rmse == blank.rmse);
    CHECK(check->holds());

    // The other way round the view's own N is the worse by far: the check does not hold.
    const GpuRender reversed = [&](const Scene& scene, int width, int height) {
        return scene.object.tessellation == 256 ? truth : Image(width, height);
    };
    std::optional<OutlineBandCheck> failing = check_outline_band(c, reversed);
    REQUIRE(failing);
    CHECK(failing->auto_rmse == blank.rmse);
    CHECK(failing->fine_rmse == 0.0);
    CHECK_FALSE(failing->holds());
}

TEST_CASE("check_outline_band's truth is 4 rays per pixel each way for views over 512 pixels on a side",
          "[outline_band]") {
    const GpuRender blank = [](const Scene&, int width, int height) { return Image(width, height); };
    // A thin view keeps the truth cheap: its longer side decides, 513 over 512 and 512 not.
    std::optional<OutlineBandCheck> wide = check_outline_band(egg_case(513, 16), blank);
    std::optional<OutlineBandCheck> at_512 = check_outline_band(egg_case(512, 16), blank);
    REQUIRE(wide);
    REQUIRE(at_512);
    CHECK(wide->truth_factor == 4);
    CHECK(at_512->truth_factor == 8);
}
