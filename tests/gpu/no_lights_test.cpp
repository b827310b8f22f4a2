// A scene with no lights is valid and renders: the object black under "phong", and the global
// ambient alone (ka·Ga) under "fixed-function", the same on the GPU and in the CPU reference.
#include <array>
#include <cmath>
#include <string>

#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab {
namespace {

struct Counts {
    int covered = 0, covered_as_expected = 0, background = 0, background_as_expected = 0;
};

Counts count_pixels(const Image& image, std::array<int, 3> object, std::array<int, 3> background) {
    Counts counts;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            bool covered = p[3] == 255;
            const std::array<int, 3>& want = covered ? object : background;
            bool as_expected = p[0] == want[0] && p[1] == want[1] && p[2] == want[2];
            (covered ? counts.covered : counts.background) += 1;
            (covered ? counts.covered_as_expected : counts.background_as_expected) += as_expected;
        }
    return counts;
}

}  // namespace

TEST_CASE("no lights: black under phong, the global ambient alone under fixed-function", "[gpu]") {
    Scene scene = default_scene();
    scene.lights.clear();
    scene.background = {0.0, 0.0, 1.0};
    scene.lighting.model.global_ambient = {0.2, 0.4, 0.6};
    scene.material.ambient = {1.0, 0.5, 1.0};
    // ka·Ga in 8 bits, rounded as GL converts to a normalised integer: (51, 51, 153).
    const std::array<int, 3> ambient{51, 51, 153};
    const std::array<int, 3> blue{0, 0, 255};
    for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function}) {
        scene.lighting.model.model = model;
        const std::array<int, 3> object =
            model == LightingModel::phong ? std::array<int, 3>{0, 0, 0} : ambient;
        const Image gpu = test::headless().render(scene, 160, 160);
        const Image reference = test::context_reference(scene, 160, 160).image;
        for (const Image* image : {&gpu, &reference}) {
            INFO((model == LightingModel::phong ? "phong, " : "fixed-function, ")
                 << (image == &gpu ? "GPU" : "reference"));
            Counts counts = count_pixels(*image, object, blue);
            CHECK(counts.covered > 1000);  // the egg is drawn, not left out
            CHECK(counts.covered_as_expected == counts.covered);
            CHECK(counts.background > 1000);
            CHECK(counts.background_as_expected == counts.background);
        }
    }
}

}  // namespace phonglab
