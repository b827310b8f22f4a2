// Every view the sweep (or a user) once found failing, kept in tests/regression/ as NAME-WxH.json:
// the GPU matches the reference there (with "samples": 4 also multisampled) and the auto N meets the
// error target against the exact image; where the eye is inside the surface (camera_clearance.h),
// all three draw nothing.
// The checks themselves are shown to fail in verification_sweep_gpu_test.cpp.
#include "catch_compat.h"

#include <filesystem>
#include <string>

#include "gpu_test_support.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/sweep/verification_sweep.h"

namespace phonglab {

TEST_CASE("the regression scenes match the reference and meet the target at their size", "[gpu][sweep]") {
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(PHONGLAB_REGRESSION_DIR)) {
        std::string stem = entry.path().stem().string();  // …-WxH
        std::string size = stem.substr(stem.rfind('-') + 1);
        SweepCase c{load_scene(entry.path()), std::stoi(size), std::stoi(size.substr(size.find('x') + 1))};
        SweepResult r = check_case(
            c, [](const Scene& scene, int w, int h) { return test::headless().render(scene, w, h); },
            test::sweep_context());
        CAPTURE(stem, r.n, r.error.silhouette_max.value_or(-1.0), r.error.mean);
        ++scenes;
        if (camera_inside_object(c.scene)) {  // the eye inside the surface: nothing drawn
            CHECK(r.gpu_covered == 0);
            CHECK(r.exact_covered == 0);
            CHECK(r.matches());
            continue;
        }
        INFO(describe(r.gpu_vs_reference));
        std::string multisampled = r.multisampled_vs_reference
                                       ? "at " + std::to_string(c.scene.samples) + " samples per pixel:\n" +
                                             describe(*r.multisampled_vs_reference)
                                       : "";
        INFO(multisampled);
        CHECK(r.matches());
        CHECK(r.meets_outline());
        CHECK(r.meets_mean());
        CHECK(r.gpu_covered > 0);
    }
    CHECK(scenes >= 17);
}

}  // namespace phonglab
