// Normal lines in every view: the default scene with normals shown, from seeded random camera
// views at 800×800, must match the CPU reference (line ties decided either way, as GL allows).
#include "catch_compat.h"

#include <random>
#include <string>

#include "gpu_test_support.h"
#include "phonglab/core/model/orbit.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab {
namespace {

constexpr int kSize = 800;
constexpr int kViews = 12;

// The camera anywhere on a sphere around the egg, close to far, over and under the poles.
Scene random_view(std::mt19937& random) {
    std::uniform_real_distribution<double> distance(7.0, 30.0), theta(-180.0, 180.0), phi(-85.0, 85.0);
    Scene scene = default_scene();
    scene.object.tessellation = 64;
    scene.overlays.normals = true;
    Orbit orbit{distance(random), theta(random), phi(random)};
    scene.camera.eye = scene.camera.target + orbit_offset(orbit);
    return scene;
}

}  // namespace

TEST_CASE("normal lines: random views at 800x800 match the reference", "[gpu][lines]") {
    std::mt19937 random(20261216);
    int matching = 0;
    for (int view = 0; view < kViews; ++view) {
        Scene scene = random_view(random);
        ReferenceRender reference = test::context_reference(scene, kSize, kSize);
        Image gpu = test::headless().render(scene, kSize, kSize);
        test::MatchResult result =
            test::check_against("normal-lines-view-" + std::to_string(view), gpu, reference);
        INFO("view " << view << " eye " << scene.camera.eye.x << " " << scene.camera.eye.y << " "
                     << scene.camera.eye.z << "\n"
                     << result.report);
        CHECK(result.comparison.matches());
        if (result.comparison.matches()) ++matching;
    }
    CAPTURE(matching);
    CHECK(matching == kViews);
}

}  // namespace phonglab
