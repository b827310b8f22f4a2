// The error figures on images made by hand, then on renders: the error falls as N grows, and per
// fragment beats per vertex at every N (the CPU reference stands in for the GPU: the two match).
#include "catch_compat.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/image/render_error.h"

using namespace phonglab;

namespace {

// A w×h image covering the square [x0, x0 + side)² in `colour`, alpha 255 there.
Image square(int w, int h, int x0, int side, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image image(w, h);
    for (int y = x0; y < x0 + side; ++y)
        for (int x = x0; x < x0 + side; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
        }
    return image;
}

// The distance from pixel (x, row)'s centre to the outline of the square [x0, x0 + side)², by hand.
OutlineDistance square_outline(int x0, int side) {
    return [=](int x, int row, double) {
        double px = x + 0.5, py = row + 0.5, lo = x0, hi = x0 + side;
        if (px > lo && px < hi && py > lo && py < hi) return std::min({px - lo, hi - px, py - lo, hi - py});
        double dx = std::max({lo - px, 0.0, px - hi}), dy = std::max({lo - py, 0.0, py - hi});
        return std::hypot(dx, dy);
    };
}

}  // namespace

TEST_CASE("render_error on hand-made images", "[exact]") {
    Image exact = square(20, 20, 5, 10, 100, 100, 100);
    SECTION("identical: nothing but the silhouette's length") {
        RenderError e = render_error(exact, exact);
        CHECK(e.coverage_mismatch == 0);
        CHECK(e.covered_both == 100);
        CHECK(e.mean == 0.0);
        CHECK(e.p99 == 0);
        CHECK(e.max == 0);
        // A 10×10 square's 4-connected boundary is 36 pixels; π/4 of it stands for the length.
        CHECK(e.silhouette_length == Approx(36.0 * std::numbers::pi / 4.0));
        CHECK(e.silhouette_deviation() == 0.0);
    }
    SECTION("one row fewer: 10 mismatched pixels, a deviation of 10 over the length, at most ½ px") {
        Image render = square(20, 20, 5, 10, 100, 100, 100);
        for (int x = 5; x < 15; ++x) render.pixel(x, 14)[3] = 0;
        RenderError e = render_error(render, exact, square_outline(5, 10));
        CHECK(e.coverage_mismatch == 10);
        CHECK(e.covered_both == 90);
        CHECK(e.silhouette_deviation() == Approx(10.0 / (36.0 * std::numbers::pi / 4.0)));
        REQUIRE(e.silhouette_max);
        CHECK(*e.silhouette_max == 0.5);  // row 14's centres are half a pixel inside the edge y = 15
        CHECK(meets(e));
        CHECK_FALSE(render_error(render, exact).silhouette_max);  // nothing to measure it with
        CHECK_FALSE(meets(render_error(render, exact)));
    }
    SECTION("two rows fewer: the farther row is 1.5 px inside") {
        Image render = square(20, 20, 5, 10, 100, 100, 100);
        for (int x = 5; x < 15; ++x) render.pixel(x, 14)[3] = render.pixel(x, 13)[3] = 0;
        RenderError e = render_error(render, exact, square_outline(5, 10));
        CHECK(e.silhouette_max == 1.5);
        CHECK_FALSE(meets(e));
    }
    SECTION("colour differences: mean, 99th percentile and max per channel") {
        // 100 pixels × 3 channels = 300 samples: one pixel off by (9, 0, 0), two by (0, 3, 3).
        Image render = square(20, 20, 5, 10, 100, 100, 100);
        render.pixel(5, 5)[0] = 109;
        render.pixel(6, 5)[1] = 97, render.pixel(6, 5)[2] = 103;
        render.pixel(7, 5)[1] = 103, render.pixel(7, 5)[2] = 97;
        RenderError e = render_error(render, exact, square_outline(5, 10));
        CHECK(e.mean == Approx((9.0 + 4 * 3.0) / 300.0));
        CHECK(e.max == 9);
        CHECK(e.p99 == 3);  // 295 samples are 0, 4 are 3: the 297th (99 %) is 3
        CHECK(e.silhouette_max == 0.0);
        CHECK(meets(e));
    }
    SECTION("the target: both figures must be met") {
        RenderError e;
        e.silhouette_max = 0.5;
        e.mean = 1.0;
        CHECK(meets(e));
        e.silhouette_max = 0.51;
        CHECK_FALSE(meets(e));
        e.silhouette_max = 0.0;
        e.mean = 1.01;
        CHECK_FALSE(meets(e));
    }
    CHECK_THROWS_AS(render_error(Image(3, 3), Image(3, 4)), std::invalid_argument);
}

TEST_CASE("the error falls as N grows, and per fragment beats per vertex at each N", "[exact]") {
    const int size = 160;
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    Image exact = render_exact(scene, size, size);
    double previous_fragment = 1e9, previous_vertex = 1e9;
    double previous_deviation = 1e9;
    for (int n : {4, 8, 16, 32, 64, 128}) {
        scene.object.tessellation = n;
        scene.lighting.shading = ShadingRate::fragment;
        RenderError fragment = render_error(render_reference(scene, size, size).image, exact);
        scene.lighting.shading = ShadingRate::vertex;
        RenderError vertex = render_error(render_reference(scene, size, size).image, exact);
        CAPTURE(n, fragment.mean, vertex.mean, fragment.silhouette_deviation());
        // Within noise: 8-bit rounding moves a mean by a few hundredths once it is near its floor.
        CHECK(fragment.mean <= previous_fragment + 0.02);
        CHECK(vertex.mean <= previous_vertex + 0.02);
        CHECK(fragment.silhouette_deviation() <= previous_deviation + 0.02);
        CHECK(fragment.mean < vertex.mean);
        CHECK(fragment.coverage_mismatch == vertex.coverage_mismatch);  // one mesh, one coverage
        previous_fragment = fragment.mean;
        previous_vertex = vertex.mean;
        previous_deviation = fragment.silhouette_deviation();
    }
    CHECK(previous_fragment < 0.1);  // it converges to the exact image, not to some other one
    CHECK(previous_deviation < 0.1);
}
