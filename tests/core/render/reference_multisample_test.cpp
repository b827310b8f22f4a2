// render_reference at 4 samples per pixel: alpha is the resolved covered fraction, the interior is
// drawn as at 1 sample, the outline's covered area is the one sample image's within its silhouette,
// the colour of a partly covered pixel is the rounded mean of its samples, and a count without
// sample positions is refused.
#include "catch_compat.h"

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>

#include "phonglab/core/render/frame.h"
#include "phonglab/core/render/reference_renderer.h"

using namespace phonglab;

namespace {

constexpr int kSize = 128;

Scene plain_egg(int samples) {
    Scene scene = default_scene();
    scene.object.tessellation = 32;
    scene.overlays.light_markers = false;
    scene.samples = samples;
    return scene;
}

}  // namespace

TEST_CASE("reference at 4 samples: alpha is the covered fraction, the interior as at 1 sample",
          "[reference][multisample]") {
    ReferenceRender one = render_reference(plain_egg(1), kSize, kSize);
    ReferenceRender four = render_reference(plain_egg(4), kSize, kSize);
    const std::set<int> fractions = {0, 64, 128, 191, 255};  // the rounded means of 0 … 4 samples of 0 or 255
    std::size_t partly = 0, full_one = 0, full_four = 0, same_full = 0;
    double area_four = 0.0;
    for (std::size_t i = 0; i < four.image.rgba.size(); i += 4) {
        int alpha = four.image.rgba[i + 3];
        CHECK(fractions.count(alpha) == 1);
        partly += alpha > 0 && alpha < 255;
        area_four += alpha / 255.0;
        full_one += one.image.rgba[i + 3] == 255;
        if (alpha == 255) {
            ++full_four;
            // Fully covered, by one triangle or several: at most 1/255 from the one-sample colour
            // (a pixel on a mesh edge mixes its triangles' colours, each shaded at the centre).
            same_full +=
                std::abs(int{four.image.rgba[i]} - int{one.image.rgba[i]}) <= 1 || one.image.rgba[i + 3] == 0;
        }
    }
    CAPTURE(partly, full_one, full_four, area_four);
    CHECK(partly > 50);  // the outline is antialiased (99 pixels here)
    CHECK(std::abs(area_four - static_cast<double>(full_one)) < 0.02 * full_one);  // the same area covered
    CHECK(same_full > full_four * 95 / 100);
    CHECK(one.depth_ties() == 0);  // no overlays: nothing ties at one sample
    // At 4 samples, the samples a vertex's float rounding may move across an edge (triangle ties):
    // the outline's and the mesh edges' few, each pixel's other outcome one sample from its own.
    std::size_t ties = 0, ties_partly = 0;
    for (std::size_t i = 0; i < four.image.rgba.size(); i += 4) {
        if (std::equal(four.image.rgba.begin() + i, four.image.rgba.begin() + i + 4,
                       four.alternatives.front().rgba.begin() + i))
            continue;
        ++ties;
        int alpha = four.image.rgba[i + 3], other = four.alternatives.front().rgba[i + 3];
        ties_partly += alpha < 255 || other < 255;
        CHECK(std::abs(alpha - other) <= 64);
    }
    CAPTURE(ties, ties_partly);
    CHECK(ties == four.depth_ties());
    CHECK(ties < partly / 2);
}

TEST_CASE("reference at 4 samples: a count without sample positions is refused", "[reference][multisample]") {
    CHECK_THROWS_AS(render_reference(plain_egg(2), 16, 16), std::invalid_argument);
    CHECK_THROWS_AS(render_reference(plain_egg(8), 16, 16), std::invalid_argument);
}

TEST_CASE("reference at 4 samples: the sample positions given are used", "[reference][multisample]") {
    Scene scene = plain_egg(4);
    Mesh mesh = build_object_mesh(scene.object);
    ReferenceRender table = render_reference(scene, mesh, kSize, kSize);
    ReferenceRender same = render_reference(scene, mesh, kSize, kSize,
                                            {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}});
    ReferenceRender moved = render_reference(
        scene, mesh, kSize, kSize, {{0.625, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}});
    CHECK(table.image == same.image);
    CHECK(table.image != moved.image);
    // Four samples all at the centre are one sample four times: the one-sample image.
    ReferenceRender centre =
        render_reference(scene, mesh, kSize, kSize, std::vector<glm::dvec2>(4, glm::dvec2(0.5)));
    Scene one = scene;
    one.samples = 1;
    CHECK(centre.image == render_reference(one, mesh, kSize, kSize).image);
}
