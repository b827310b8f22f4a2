// The GL renderer with "auto" tessellation: it draws the N the CPU reference resolves, uploads
// again only when that N changes, and meets the error target against the exact image.
#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/image/render_error.h"

namespace phonglab {

TEST_CASE("auto: the GPU draws the N the reference resolves, and the images match", "[gpu][auto]") {
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex})
        for (auto [w, h] : {std::pair{256, 256}, std::pair{301, 199}}) {
            Scene scene = default_scene();
            scene.lighting.shading = rate;
            Image gpu = test::headless().render(scene, w, h);
            CAPTURE(rate == ShadingRate::vertex, w, h);
            CHECK(test::headless().renderer().drawn_tessellation() ==
                  resolved_object(scene, w, h).tessellation);
            test::MatchResult result =
                test::check_against("auto-" + std::to_string(w) + "x" + std::to_string(h) +
                                        (rate == ShadingRate::vertex ? "-vertex" : "-fragment"),
                                    gpu, test::context_reference(scene, w, h));
            INFO(result.report);
            CHECK(result.comparison.matches());
        }
}

TEST_CASE("auto: a mesh is uploaded again only when the resolved N changes", "[gpu][auto]") {
    Scene scene = default_scene();
    gl::Renderer& renderer = test::headless().renderer();
    test::headless().render(scene, 200, 200);
    std::size_t uploads = renderer.mesh_uploads();
    int n = renderer.drawn_tessellation();
    test::headless().render(scene, 200, 200);  // the same: nothing
    CHECK(renderer.mesh_uploads() == uploads);
    scene.lights[0].orbit.theta_deg += 1.0;  // a light nudged: the N stays, so no upload
    REQUIRE(resolved_object(scene, 200, 200).tessellation == n);
    test::headless().render(scene, 200, 200);
    CHECK(renderer.mesh_uploads() == uploads);
    test::headless().render(scene, 800, 800);  // four times the pixels: a finer N, one upload
    CHECK(renderer.drawn_tessellation() > n);
    CHECK(renderer.mesh_uploads() == uploads + 1);
}

TEST_CASE("auto: the GPU image meets the error target against the exact image", "[gpu][auto]") {
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex}) {
        Scene scene = default_scene();
        scene.overlays.light_markers = false;
        scene.lighting.shading = rate;
        RenderError error =
            render_error(test::headless().render(scene, 320, 320), render_exact(scene, 320, 320),
                         exact_outline_distance(scene, 320, 320));
        CAPTURE(rate == ShadingRate::vertex, error.silhouette_max.value_or(-1.0), error.mean);
        CHECK(meets(error));
    }
}

}  // namespace phonglab
