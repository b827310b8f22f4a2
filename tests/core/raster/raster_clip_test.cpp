// Clipping (raster_clip.cpp): triangles and lines crossing the near plane, and a triangle far beyond
// the screen clipped to the view volume.
#include "catch_compat.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "core/raster/rasterizer.h"
#include "raster/raster_test_support.h"

using namespace phonglab;
using namespace phonglab::raster_test;

TEST_CASE("triangles and lines crossing the near plane are clipped there", "[raster]") {
    constexpr int kSize = 64;
    constexpr double kNear = 0.1, kFar = 100.0;
    auto eye_vertex = [&](double x, double y, double z) {  // the 90° projection of the test above
        RasterVertex v;
        v.clip = {x, y, (kFar + kNear) / (kNear - kFar) * z + 2.0 * kFar * kNear / (kNear - kFar), -z};
        return v;
    };
    // A wall x = 0.05 from behind the eye (z = 1, w < 0) to z = −50. In front of the near plane it
    // covers window x from 32.03 (z = −50) to exactly 48 (z = −0.1); unclipped it would reach the edge.
    auto behind_low = eye_vertex(0.05, -100, 1), behind_high = eye_vertex(0.05, 100, 1);
    auto far_low = eye_vertex(0.05, -100, -50), far_high = eye_vertex(0.05, 100, -50);
    Coverage coverage(kSize, kSize);
    std::vector<double> depths;
    auto shader = [&](const Fragment& f) {
        coverage.shader()(f);
        depths.push_back(f.depth);
    };
    rasterize_triangle({behind_low, far_low, far_high}, state_of(kSize, kSize, CullFace::none), shader);
    rasterize_triangle({behind_low, far_high, behind_high}, state_of(kSize, kSize, CullFace::none), shader);
    CHECK(coverage.most() == 1);
    CHECK(coverage.pixels() == block(32, 47, 0, 63));
    CHECK(*std::min_element(depths.begin(), depths.end()) >= 0.0);
    CHECK(*std::max_element(depths.begin(), depths.end()) <= 1.0);

    // The same for a line that keeps window y = 32.3: it starts behind the eye.
    double c = 0.3 / 32.0;  // y = −c·z keeps y/w = c
    std::vector<Pixel> drawn;
    rasterize_line({eye_vertex(0.05, -c, 1), eye_vertex(0.05, 50 * c, -50)},
                   state_of(kSize, kSize, CullFace::none), [&](const Fragment& f) {
                       drawn.push_back({f.x, f.y});
                       CHECK(f.depth >= 0.0);
                   });
    std::sort(drawn.begin(), drawn.end());
    std::vector<Pixel> expected;
    for (int x = 32; x <= 47; ++x) expected.push_back({x, 32});
    CHECK(drawn == expected);
}

TEST_CASE("a triangle far beyond the screen is clipped to the view volume and still exact", "[raster]") {
    constexpr int kWidth = 40, kHeight = 30;
    std::array<RasterVertex, 3> huge = {at_window(-5000, -3000, kWidth, kHeight),
                                        at_window(9000, -3000, kWidth, kHeight),
                                        at_window(20, 9000, kWidth, kHeight)};
    std::array<glm::dvec2, 3> window = {glm::dvec2{-5000, -3000}, glm::dvec2{9000, -3000},
                                        glm::dvec2{20, 9000}};
    for (std::size_t i = 0; i < 3; ++i) huge[i].varyings[0] = window[i].x + 2.0 * window[i].y;
    Coverage coverage(kWidth, kHeight);
    rasterize_triangle(huge, state_of(kWidth, kHeight), [&](const Fragment& f) {
        coverage.shader()(f);
        // Interpolation uses the unsnapped clipped vertices: exact up to rounding.
        CHECK(f.varyings[0] == Approx((f.x + 0.5) + 2.0 * (f.y + 0.5)).margin(1e-6));
    });
    CHECK(coverage.pixels() == block(0, kWidth - 1, 0, kHeight - 1));
    CHECK(coverage.most() == 1);
}
