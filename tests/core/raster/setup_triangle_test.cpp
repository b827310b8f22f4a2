// Triangle setup (setup_triangle.cpp): snapping to the 1/256 grid, perspective-correct interpolation
// against the analytic ray, culling and front_facing, and slivers' attribute planes.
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

TEST_CASE("vertices snap to 1/256 pixel: a move under 1/512 changes no coverage, a larger one does",
          "[raster]") {
    constexpr int kSize = 8;
    // The right edge x = 4.5 runs through pixel centres and does not own them.
    auto triangle = [&](double right_shift) {
        std::array<RasterVertex, 3> t = {at_window(0.5, 0.5, kSize, kSize),
                                         at_window(4.5 + right_shift, 0.5, kSize, kSize),
                                         at_window(4.5 + right_shift, 6.5, kSize, kSize)};
        for (std::size_t i = 0; i < t.size(); ++i) t[i].varyings[0] = static_cast<double>(i);
        return fragments_of(t, state_of(kSize, kSize));
    };
    std::vector<Fragment> exact = triangle(0.0), nudged = triangle(1.0 / 600.0),
                          moved = triangle(1.0 / 200.0);
    REQUIRE(!exact.empty());
    REQUIRE(nudged.size() == exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) {
        CAPTURE(i, exact[i].x, exact[i].y);
        CHECK(nudged[i].x == exact[i].x);  // coverage: the snapped vertex is the same
        CHECK(nudged[i].y == exact[i].y);
        // Interpolation follows the unsnapped vertex, as llvmpipe's attribute planes do: the varying
        // (gradient under 1/4 per px here) moves by less than 1/600 px worth.
        CHECK(nudged[i].varyings[0] == Approx(exact[i].varyings[0]).margin(0.25 / 600.0));
        CHECK(nudged[i].depth == Approx(exact[i].depth).margin(1e-12));
    }
    auto in_column_4 = [](const std::vector<Fragment>& fs) {
        return std::count_if(fs.begin(), fs.end(), [](const Fragment& f) { return f.x == 4; });
    };
    CHECK(in_column_4(exact) == 0);
    CHECK(in_column_4(moved) > 0);  // 1/200 px rounds to one grid step: the centres at x = 4.5 come inside
}

TEST_CASE("interpolation is perspective-correct, depth screen-linear", "[raster]") {
    constexpr int kSize = 64;
    constexpr double kNear = 0.5, kFar = 10.0;
    // A floor y = −1 from 1 to 4 in front of the eye, x ∈ [−1, 1], under a 90° projection (P00 = P11 = 1):
    // its corners land on the grid (window y 0 and 24, x 0/64 and 24/40), so snapping moves nothing.
    auto vertex = [&](double x, double distance) {
        RasterVertex v;
        double z_eye = -distance;
        v.clip = {x, -1.0, (kFar + kNear) / (kNear - kFar) * z_eye + 2.0 * kFar * kNear / (kNear - kFar),
                  distance};
        v.varyings[0] = distance;  // affine in eye space, so its exact value along each ray is known
        return v;
    };
    auto near_left = vertex(-1, 1), near_right = vertex(1, 1), far_right = vertex(1, 4),
         far_left = vertex(-1, 4);
    std::vector<Fragment> fragments =
        fragments_of({near_left, near_right, far_right}, state_of(kSize, kSize));
    std::vector<Fragment> second = fragments_of({near_left, far_right, far_left}, state_of(kSize, kSize));
    fragments.insert(fragments.end(), second.begin(), second.end());
    REQUIRE(fragments.size() > 500);
    double largest_screen_linear_gap = 0.0;
    for (const Fragment& f : fragments) {
        CAPTURE(f.x, f.y);
        // The ray through the pixel centre, (X, Y, −1)·t in eye space, meets y = −1 at t = −1/Y.
        double ndc_y = (f.y + 0.5) / (kSize / 2.0) - 1.0;
        double distance = -1.0 / ndc_y;
        double z_ndc =
            ((kFar + kNear) / (kNear - kFar) * -distance + 2.0 * kFar * kNear / (kNear - kFar)) / distance;
        CHECK(f.varyings[0] == Approx(distance).margin(1e-6));
        CHECK(f.depth == Approx((z_ndc + 1.0) / 2.0).margin(1e-9));
        double screen_linear =
            1.0 + 3.0 * (f.y + 0.5) / 24.0;  // what interpolating in window space would give
        largest_screen_linear_gap =
            std::max(largest_screen_linear_gap, std::abs(screen_linear - f.varyings[0]));
    }
    CHECK(largest_screen_linear_gap > 0.5);
}

TEST_CASE("with w = 1 a varying is the affine function of the pixel centre", "[raster]") {
    constexpr int kWidth = 32, kHeight = 24;
    // Corners off the 1/256 grid: interpolation uses them unsnapped (as llvmpipe's planes do), so the
    // affine function comes back exactly; snapped ones would miss it by up to 5/512.
    std::array<glm::dvec2, 3> corners = {glm::dvec2{1.3, 2.1}, glm::dvec2{30.7, 5.9}, glm::dvec2{12.2, 22.8}};
    std::array<RasterVertex, 3> t;
    for (std::size_t i = 0; i < 3; ++i) {
        t[i] = at_window(corners[i].x, corners[i].y, kWidth, kHeight);
        t[i].varyings[0] = 3.0 * corners[i].x - 2.0 * corners[i].y + 1.0;
    }
    std::vector<Fragment> fragments = fragments_of(t, state_of(kWidth, kHeight));
    REQUIRE(fragments.size() > 100);
    for (const Fragment& f : fragments) {
        CAPTURE(f.x, f.y);
        CHECK(f.varyings[0] == Approx(3.0 * (f.x + 0.5) - 2.0 * (f.y + 0.5) + 1.0).margin(1e-9));
    }
}

TEST_CASE("back faces are culled, and front_facing follows the window-space winding", "[raster]") {
    constexpr int kSize = 8;
    auto a = at_window(1, 1, kSize, kSize), b = at_window(7, 1, kSize, kSize),
         c = at_window(4, 7, kSize, kSize);
    std::vector<Fragment> ccw = fragments_of({a, b, c}, state_of(kSize, kSize));
    REQUIRE(!ccw.empty());
    CHECK(std::all_of(ccw.begin(), ccw.end(), [](const Fragment& f) { return f.front_facing; }));
    CHECK(fragments_of({a, c, b}, state_of(kSize, kSize)).empty());
    std::vector<Fragment> cw = fragments_of({a, c, b}, state_of(kSize, kSize, CullFace::none));
    CHECK(cw.size() == ccw.size());
    CHECK(std::none_of(cw.begin(), cw.end(), [](const Fragment& f) { return f.front_facing; }));
}

// Slivers: nearly collinear triangles, whose unsnapped area is tiny (or flipped) while the snapped
// one covers pixels. Their varyings come from the plane of the unsnapped vertices, extrapolated where
// the pixel centre lies outside that triangle, as llvmpipe's float planes are; only a triangle lower
// than kTriangleTieDistance (collinear or turned over by snapping: its plane is noise) takes the
// snapped barycentrics, which a covered centre keeps within [0, 1].
TEST_CASE("a sliver's varyings are its unsnapped plane's, or within it where it has none", "[raster]") {
    constexpr int kW = 64, kH = 64;
    std::mt19937 random(20261216);
    std::uniform_real_distribution<double> coordinate(-8.0, kW + 8.0), offset(-0.05, 0.05), along(0.0, 1.0);
    int slivers_drawn = 0, on_plane = 0, within = 0, neither = 0;
    double largest = 0.0;  // no plane lower than kTriangleTieDistance is extrapolated: a bound of 1/height
    for (int k = 0; k < 20000; ++k) {
        glm::dvec2 a{coordinate(random), coordinate(random)}, b{coordinate(random), coordinate(random)};
        glm::dvec2 normal = glm::dvec2(-(b - a).y, (b - a).x) / std::max(1e-9, glm::length(b - a));
        glm::dvec2 c = a + along(random) * (b - a) + offset(random) * normal;  // within 0.05 px of a–b
        if (k % 3 == 0) c = a + along(random) * (b - a);                       // collinear before snapping
        std::array<RasterVertex, 3> triangle = {at_window(a.x, a.y, kW, kH), at_window(b.x, b.y, kW, kH),
                                                at_window(c.x, c.y, kW, kH)};
        // Vertex i carries varying i = 1 (w = 1): the varyings are the screen-space barycentrics.
        for (int i = 0; i < 3; ++i) triangle[i].varyings[i] = 1.0;
        auto doubled_area = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 r) {
            return (q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y);
        };
        const double area = doubled_area(a, b, c);
        bool drew = false;
        rasterize_triangle(triangle, state_of(kW, kH, CullFace::none), [&](const Fragment& f) {
            drew = true;
            glm::dvec2 centre{f.x + 0.5, f.y + 0.5};
            std::array<double, 3> plane = {doubled_area(centre, b, c) / area,
                                           doubled_area(a, centre, c) / area,
                                           doubled_area(a, b, centre) / area};
            bool matches_plane = true, inside = true;
            for (int i = 0; i < 3; ++i) {
                matches_plane = matches_plane && std::abs(f.varyings[i] - plane[i]) <=
                                                     1e-6 * std::max(1.0, std::abs(plane[i]));
                inside = inside && f.varyings[i] >= -1e-12 && f.varyings[i] <= 1.0 + 1e-12;
            }
            on_plane += matches_plane;
            within += !matches_plane && inside;
            neither += !matches_plane && !inside;
            for (double v : f.varyings) largest = std::max(largest, std::abs(v));
        });
        slivers_drawn += drew;
    }
    CAPTURE(slivers_drawn, on_plane, within, neither, largest);
    CHECK(slivers_drawn > 1000);  // snapping left many of them covering pixels
    CHECK(neither == 0);
    CHECK(largest < 1.0 / kTriangleTieDistance);
    CHECK(on_plane > 10 * within);
}
