// A fixed-seed slice of `phonglab verify`'s sweep, small sizes: the GPU matches the reference (at 1
// sample per pixel, and at 4 where the case multisamples) and the auto N meets the error target in
// every view; and the checks do fail on a wrong N or a wrong image.
#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/core/sweep/verification_sweep.h"

namespace phonglab {
namespace {

GpuRender gpu() {
    return [](const Scene& scene, int w, int h) { return test::headless().render(scene, w, h); };
}

}  // namespace

TEST_CASE("the sweep's fixed-seed slice: every view matches the reference and meets the target",
          "[gpu][sweep]") {
    int multisampled = 0;
    for (int k = 0; k < 24; ++k) {
        SweepCase c = sweep_case(1, k, 160);
        SweepResult r = check_case(c, gpu(), test::sweep_context());
        CAPTURE(k, describe_case(c), r.n, r.error.silhouette_max.value_or(-1.0), r.error.mean);
        INFO(describe(r.gpu_vs_reference));
        CHECK(r.gpu_vs_reference.matches());
        if (r.multisampled_vs_reference) {
            ++multisampled;
            INFO("at 4 samples: " << describe(*r.multisampled_vs_reference));
            CHECK(r.multisampled_vs_reference->matches());
        }
        if (r.egg) {
            CHECK(r.meets_outline());
            CHECK(r.meets_mean());
            CHECK(r.gpu_covered > 0);
        }
    }
    if (test::sweep_context().four_samples) CHECK(multisampled >= 6);
}

TEST_CASE("the sweep's checks fail on a coarse mesh and on an image that is not the scene's",
          "[gpu][sweep]") {
    SweepCase c{default_scene(), 128, 128};
    c.scene.overlays.light_markers = false;
    c.scene.object.tessellation = 8;  // far below what the target needs at this size
    SweepResult coarse = check_case(c, gpu(), test::sweep_context());
    CHECK(coarse.gpu_vs_reference.matches());
    CHECK_FALSE(coarse.meets_outline());
    CHECK_FALSE(coarse.passes());

    c.scene.object.tessellation = kAutoTessellation;
    SweepResult wrong = check_case(c, [](const Scene& scene, int w, int h) {
        Scene moved = scene;
        moved.material.shininess = 24.0;  // 20 → 24
        return test::headless().render(moved, w, h);
    }, test::sweep_context());
    CHECK_FALSE(wrong.gpu_vs_reference.matches());
    CHECK_FALSE(wrong.passes());

    // At 4 samples: a GPU image that resolves 4 samples where the reference has 1 (or the other way)
    // differs on the outline, and the multisampled check says so while the 1-sample one matches.
    if (std::string why = test::needs_samples(4); !why.empty()) {
        WARN("the 4-sample part is not run: " << why);  // the rest ran: not a skipped test
        return;
    }
    c.scene.samples = 4;
    SweepResult one_sample = check_case(c, [](const Scene& scene, int w, int h) {
        Scene single = scene;
        single.samples = 1;
        return test::headless().render(single, w, h);
    }, test::sweep_context());
    CHECK(one_sample.gpu_vs_reference.matches());
    REQUIRE(one_sample.multisampled_vs_reference);
    CHECK_FALSE(one_sample.multisampled_vs_reference->matches());
    CHECK_FALSE(one_sample.passes());
}

}  // namespace phonglab
