// The rasterizer on hand-checked cases: the fill rule on shared edges and vertices, snapping,
// perspective-correct interpolation against the analytic ray, clipping, diamond-exit lines.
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

#include "phonglab/core/raster/rasterizer.h"

using namespace phonglab;

namespace {

using Pixel = std::pair<int, int>;  // GL window coordinates (x, y), y up

// A clip-space vertex that lands on window position (x, y) of a width×height target.
RasterVertex at_window(double x, double y, int width, int height, double z_ndc = 0.0, double w = 1.0) {
    RasterVertex v;
    v.clip = glm::dvec4((2.0 * x / width - 1.0) * w, (2.0 * y / height - 1.0) * w, z_ndc * w, w);
    return v;
}

RasterState state_of(int width, int height, CullFace cull = CullFace::back,
                     HorizontalEdgeRule rule = kLlvmpipeHorizontalEdgeRule) {
    return RasterState{width, height, cull, rule, kMaxVaryings};
}

// How often each pixel was drawn.
struct Coverage {
    int width, height;
    std::vector<int> hits;
    Coverage(int w, int h) : width(w), height(h), hits(static_cast<std::size_t>(w) * h, 0) {}

    FragmentShader shader() {
        return [this](const Fragment& f) {
            REQUIRE(f.x >= 0);
            REQUIRE(f.y >= 0);
            REQUIRE(f.x < width);
            REQUIRE(f.y < height);
            ++hits[static_cast<std::size_t>(f.y) * width + f.x];
        };
    }
    int at(int x, int y) const { return hits[static_cast<std::size_t>(y) * width + x]; }
    int most() const { return *std::max_element(hits.begin(), hits.end()); }
    std::set<Pixel> pixels() const {
        std::set<Pixel> out;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                if (at(x, y) > 0) out.insert({x, y});
        return out;
    }
};

std::set<Pixel> block(int x0, int x1, int y0, int y1) {  // inclusive bounds
    std::set<Pixel> out;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) out.insert({x, y});
    return out;
}

std::vector<Fragment> fragments_of(const std::array<RasterVertex, 3>& triangle, const RasterState& state) {
    std::vector<Fragment> out;
    rasterize_triangle(triangle, state, [&](const Fragment& f) { out.push_back(f); });
    return out;
}

std::vector<Pixel> line_pixels(glm::dvec2 a, glm::dvec2 b, int width, int height) {
    std::vector<Pixel> out;
    rasterize_line({at_window(a.x, a.y, width, height), at_window(b.x, b.y, width, height)},
                   state_of(width, height, CullFace::none), [&](const Fragment& f) {
                       out.push_back({f.x, f.y});
                   });
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("a quad split along either diagonal draws each pixel once, by the fill rule", "[raster]") {
    constexpr int kSize = 16;
    // Corners on pixel centres: every edge, the shared diagonal too, runs through pixel centres.
    auto a = at_window(0.5, 0.5, kSize, kSize), b = at_window(8.5, 0.5, kSize, kSize);
    auto c = at_window(8.5, 8.5, kSize, kSize), d = at_window(0.5, 8.5, kSize, kSize);
    for (HorizontalEdgeRule rule : {HorizontalEdgeRule::bottom, HorizontalEdgeRule::top}) {
        for (bool main_diagonal : {true, false}) {
            CAPTURE(rule == HorizontalEdgeRule::bottom, main_diagonal);
            Coverage coverage(kSize, kSize);
            RasterState state = state_of(kSize, kSize, CullFace::back, rule);
            if (main_diagonal) {
                rasterize_triangle({a, b, c}, state, coverage.shader());
                rasterize_triangle({a, c, d}, state, coverage.shader());
            } else {
                rasterize_triangle({a, b, d}, state, coverage.shader());
                rasterize_triangle({b, c, d}, state, coverage.shader());
            }
            CHECK(coverage.most() == 1);
            // The left edge owns its centres, the right one does not; the horizontal rule picks the row.
            int first_row = rule == HorizontalEdgeRule::bottom ? 0 : 1;
            CHECK(coverage.pixels() == block(0, 7, first_row, first_row + 7));
        }
    }
}

TEST_CASE("a fan around a vertex on a pixel centre draws each pixel once", "[raster]") {
    constexpr int kSize = 20;
    glm::dvec2 centre{8.5, 8.5};
    std::vector<glm::dvec2> ring = {{14.5, 8.5}, {12.5, 12.5}, {8.5, 14.5}, {4.5, 12.5}, {2.5, 8.5},
                                    {4.5, 4.5},  {8.5, 2.5},   {12.5, 4.5}};  // counter-clockwise
    auto v = [&](glm::dvec2 p) { return at_window(p.x, p.y, kSize, kSize); };
    Coverage around_centre(kSize, kSize), around_corner(kSize, kSize);
    for (std::size_t i = 0; i < ring.size(); ++i)
        rasterize_triangle({v(centre), v(ring[i]), v(ring[(i + 1) % ring.size()])}, state_of(kSize, kSize),
                           around_centre.shader());
    for (std::size_t i = 1; i + 1 < ring.size(); ++i)
        rasterize_triangle({v(ring[0]), v(ring[i]), v(ring[i + 1])}, state_of(kSize, kSize),
                           around_corner.shader());
    CHECK(around_centre.most() == 1);
    CHECK(around_centre.at(8, 8) == 1);  // the shared vertex's own pixel: one triangle of eight owns it
    CHECK(around_corner.most() == 1);
    // The octagon's pixels do not depend on how it is cut into triangles.
    CHECK(around_centre.pixels() == around_corner.pixels());
    // Counted by hand (edge functions on the octagon itself): 96 centres inside or on its owned edges.
    CHECK(around_centre.pixels().size() == 96);
}

TEST_CASE("a jittered grid mesh is watertight: every pixel inside drawn exactly once", "[raster]") {
    constexpr int kSize = 40, kCells = 4, kCell = 8;
    std::mt19937 random(20240601);
    for (bool whole_pixel_jitter : {true, false}) {
        CAPTURE(whole_pixel_jitter);
        // Inner vertices jittered (onto pixel centres, or anywhere on the 1/256 grid); the rim stays
        // on the square (0.5, 0.5)–(32.5, 32.5).
        // At most 1.5 px on 8 px cells: no triangle can turn clockwise (that needs 5.6 px).
        std::uniform_int_distribution<int> pixels(-1, 1), subpixels(-384, 384);
        std::vector<glm::dvec2> grid;
        for (int j = 0; j <= kCells; ++j) {
            for (int i = 0; i <= kCells; ++i) {
                glm::dvec2 p{0.5 + kCell * i, 0.5 + kCell * j};
                if (i > 0 && i < kCells && j > 0 && j < kCells)
                    p += whole_pixel_jitter ? glm::dvec2(pixels(random), pixels(random))
                                            : glm::dvec2(subpixels(random), subpixels(random)) / 256.0;
                grid.push_back(p);
            }
        }
        auto v = [&](int i, int j) {
            glm::dvec2 p = grid[static_cast<std::size_t>(j) * (kCells + 1) + i];
            return at_window(p.x, p.y, kSize, kSize);
        };
        Coverage coverage(kSize, kSize);
        for (int j = 0; j < kCells; ++j) {
            for (int i = 0; i < kCells; ++i) {
                rasterize_triangle({v(i, j), v(i + 1, j), v(i + 1, j + 1)}, state_of(kSize, kSize),
                                   coverage.shader());
                rasterize_triangle({v(i, j), v(i + 1, j + 1), v(i, j + 1)}, state_of(kSize, kSize),
                                   coverage.shader());
            }
        }
        CHECK(coverage.most() == 1);
        CHECK(coverage.pixels() == block(0, 31, 0, 31));
    }
}

TEST_CASE("a grid-aligned rectangle covers exactly the pixels inside it", "[raster]") {
    constexpr int kWidth = 16, kHeight = 12;
    auto a = at_window(2, 3, kWidth, kHeight), b = at_window(10, 3, kWidth, kHeight);
    auto c = at_window(10, 7, kWidth, kHeight), d = at_window(2, 7, kWidth, kHeight);
    for (HorizontalEdgeRule rule : {HorizontalEdgeRule::bottom, HorizontalEdgeRule::top}) {
        Coverage coverage(kWidth, kHeight);
        rasterize_triangle({a, b, c}, state_of(kWidth, kHeight, CullFace::back, rule), coverage.shader());
        rasterize_triangle({a, c, d}, state_of(kWidth, kHeight, CullFace::back, rule), coverage.shader());
        CHECK(coverage.most() == 1);
        CHECK(coverage.pixels() == block(2, 9, 3, 6));  // no centre lies on an edge: the rule plays no part
    }
}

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

TEST_CASE("the depth test makes the image independent of draw order", "[raster]") {
    constexpr int kSize = 32;
    // Two triangles that pierce each other: A's depth rises across x, B's is flat; no centre ties.
    std::array<RasterVertex, 3> a = {at_window(2, 2, kSize, kSize, -0.6), at_window(30, 2, kSize, kSize, 0.6),
                                     at_window(16, 30, kSize, kSize, 0.0)};
    std::array<RasterVertex, 3> b = {at_window(4, 28, kSize, kSize, 0.05),
                                     at_window(16, 1, kSize, kSize, 0.05),
                                     at_window(31, 28, kSize, kSize, 0.05)};
    auto draw = [&](const std::vector<std::pair<int, std::array<RasterVertex, 3>>>& order) {
        DepthBuffer depth(kSize, kSize);
        std::vector<int> ids(kSize * kSize, 0);
        for (const auto& [id, triangle] : order) {
            rasterize_triangle(triangle, state_of(kSize, kSize, CullFace::none), [&](const Fragment& f) {
                if (depth.test_and_write(f.x, f.y, f.depth))
                    ids[static_cast<std::size_t>(f.y) * kSize + f.x] = id;
            });
        }
        return ids;
    };
    std::vector<int> a_first = draw({{1, a}, {2, b}}), b_first = draw({{2, b}, {1, a}});
    CHECK(a_first == b_first);
    CHECK(std::count(a_first.begin(), a_first.end(), 1) > 20);  // each wins somewhere
    CHECK(std::count(a_first.begin(), a_first.end(), 2) > 20);
}

TEST_CASE("DepthBuffer is GL_LESS, cleared to 1", "[raster]") {
    DepthBuffer depth(2, 2);
    CHECK(depth.at(1, 1) == 1.0);
    CHECK_FALSE(depth.test_and_write(1, 1, 1.0));  // equal does not pass
    CHECK(depth.test_and_write(1, 1, 0.5));
    CHECK_FALSE(depth.test_and_write(1, 1, 0.5));
    CHECK(depth.at(1, 1) == 0.5);
    CHECK(depth.at(0, 1) == 1.0);
}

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

TEST_CASE("lines follow the diamond-exit rule as llvmpipe approximates it", "[raster]") {
    constexpr int kSize = 16;
    using P = std::vector<Pixel>;
    SECTION("horizontal: the first endpoint's pixel is drawn, the last one's not") {
        CHECK(line_pixels({1.5, 2.5}, {6.5, 2.5}, kSize, kSize) == P{{1, 2}, {2, 2}, {3, 2}, {4, 2}, {5, 2}});
        CHECK(line_pixels({6.5, 2.5}, {1.5, 2.5}, kSize, kSize) == P{{2, 2}, {3, 2}, {4, 2}, {5, 2}, {6, 2}});
        // Endpoints inside a diamond but off centre: 0.95 lies in pixel 0's diamond, 5.2 in pixel 5's.
        CHECK(line_pixels({0.95, 0.5}, {5.2, 0.5}, kSize, kSize) ==
              P{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}});
    }
    SECTION("x-major: one pixel a column, the row under the line at the column's centre") {
        P expected = {{0, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 2}, {5, 2}, {6, 2}, {7, 3}};
        CHECK(line_pixels({0.5, 0.7}, {8.5, 3.7}, kSize, kSize) == expected);
        P reversed = {{1, 1}, {2, 1}, {3, 1}, {4, 2}, {5, 2}, {6, 2}, {7, 3}, {8, 3}};
        CHECK(line_pixels({8.5, 3.7}, {0.5, 0.7}, kSize, kSize) == reversed);
    }
    SECTION("y-major: one pixel a row") {
        P expected = {{0, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 4}, {2, 5}, {2, 6}, {3, 7}};
        CHECK(line_pixels({0.7, 0.5}, {3.7, 8.5}, kSize, kSize) == expected);
    }
    SECTION("ties: a line exactly between two rows or columns, as Mesa 22.3's llvmpipe draws it") {
        // Measured on llvmpipe (OSMesa's buffer): the lower row, the left column; and its end tests
        // at such ties keep the first pixel only going +x (or −y).
        CHECK(line_pixels({2.5, 5.0}, {10.5, 5.0}, kSize, kSize) ==
              P{{2, 4}, {3, 4}, {4, 4}, {5, 4}, {6, 4}, {7, 4}, {8, 4}, {9, 4}});
        CHECK(line_pixels({10.5, 5.0}, {2.5, 5.0}, kSize, kSize) ==
              P{{3, 4}, {4, 4}, {5, 4}, {6, 4}, {7, 4}, {8, 4}, {9, 4}});
        CHECK(line_pixels({5.0, 2.5}, {5.0, 10.5}, kSize, kSize) ==
              P{{4, 2}, {4, 3}, {4, 4}, {4, 5}, {4, 6}, {4, 7}, {4, 8}, {4, 9}});
        CHECK(line_pixels({5.0, 10.5}, {5.0, 2.5}, kSize, kSize) ==
              P{{4, 3}, {4, 4}, {4, 5}, {4, 6}, {4, 7}, {4, 8}, {4, 9}, {4, 10}});
        // Slope ½ through the corners of every other column: the lower row there.
        CHECK(line_pixels({0.5, 1.0}, {8.5, 5.0}, kSize, kSize) ==
              P{{0, 1}, {1, 1}, {2, 2}, {3, 2}, {4, 3}, {5, 3}, {6, 4}, {7, 4}});
        CHECK(line_pixels({1.0, 0.5}, {5.0, 8.5}, kSize, kSize) ==
              P{{0, 0}, {1, 1}, {1, 2}, {2, 3}, {2, 4}, {3, 5}, {3, 6}, {4, 7}});
    }
    SECTION("ties: an endpoint exactly on a row or column boundary, as llvmpipe draws it") {
        CHECK(line_pixels({0.5, 6.3}, {8.5, 3.0}, kSize, kSize) ==
              P{{0, 6}, {1, 5}, {2, 5}, {3, 5}, {4, 4}, {5, 4}, {6, 3}, {7, 3}});
        CHECK(line_pixels({8.5, 6.3}, {0.5, 3.0}, kSize, kSize) ==
              P{{1, 3}, {2, 3}, {3, 4}, {4, 4}, {5, 5}, {6, 5}, {7, 5}, {8, 6}});
        CHECK(line_pixels({6.3, 8.5}, {3.0, 0.5}, kSize, kSize) ==
              P{{3, 1}, {3, 2}, {4, 3}, {4, 4}, {5, 5}, {5, 6}, {5, 7}, {6, 8}});
        CHECK(line_pixels({6.3, 0.5}, {3.0, 8.5}, kSize, kSize) ==
              P{{3, 6}, {3, 7}, {4, 4}, {4, 5}, {5, 1}, {5, 2}, {5, 3}, {6, 0}});
    }
    SECTION("two segments of a strip draw their shared endpoint's pixel once") {
        P first = line_pixels({0.5, 0.7}, {4.5, 2.2}, kSize, kSize),
          second = line_pixels({4.5, 2.2}, {8.5, 3.7}, kSize, kSize);
        P both = first;
        both.insert(both.end(), second.begin(), second.end());
        std::sort(both.begin(), both.end());
        CHECK(std::adjacent_find(both.begin(), both.end()) == both.end());
        CHECK(both == line_pixels({0.5, 0.7}, {8.5, 3.7}, kSize, kSize));
    }
    SECTION("depth is linear along the major axis, extrapolated past an endpoint as llvmpipe does") {
        std::vector<Fragment> fragments;
        // Window depth 0.25 at x = 0.9, 0.75 at x = 8.9: pixel 0's centre lies before the start.
        rasterize_line({at_window(0.9, 4.5, kSize, kSize, -0.5), at_window(8.9, 4.5, kSize, kSize, 0.5)},
                       state_of(kSize, kSize, CullFace::none),
                       [&](const Fragment& f) { fragments.push_back(f); });
        REQUIRE(fragments.size() == 8);
        for (const Fragment& f : fragments) {
            CAPTURE(f.x);
            double t =
                (f.x + 0.5 - 0.9) / 8.0;  // from the unsnapped endpoints, as llvmpipe's attribute planes
            CHECK(f.depth == Approx(0.25 + 0.5 * t).margin(1e-12));
        }
        CHECK(fragments.front().depth < 0.25);
    }
}

TEST_CASE("1x1 and 4096x64 targets", "[raster]") {
    SECTION("1x1: a covering quad draws the one pixel once, a triangle missing its centre nothing") {
        Coverage coverage(1, 1);
        auto a = at_window(0, 0, 1, 1), b = at_window(1, 0, 1, 1), c = at_window(1, 1, 1, 1),
             d = at_window(0, 1, 1, 1);
        rasterize_triangle({a, b, c}, state_of(1, 1), coverage.shader());
        rasterize_triangle({a, c, d}, state_of(1, 1), coverage.shader());
        CHECK(coverage.at(0, 0) == 1);
        CHECK(fragments_of({a, b, at_window(0.9, 0.4, 1, 1)}, state_of(1, 1)).empty());
        CHECK(line_pixels({-1.0, 0.4}, {2.0, 0.6}, 1, 1) == std::vector<Pixel>{{0, 0}});
    }
    SECTION("4096x64: a full-screen quad draws every pixel once, a line across it every column") {
        constexpr int kWidth = 4096, kHeight = 64;
        Coverage coverage(kWidth, kHeight);
        auto a = at_window(0, 0, kWidth, kHeight), b = at_window(kWidth, 0, kWidth, kHeight);
        auto c = at_window(kWidth, kHeight, kWidth, kHeight), d = at_window(0, kHeight, kWidth, kHeight);
        rasterize_triangle({a, b, c}, state_of(kWidth, kHeight), coverage.shader());
        rasterize_triangle({a, c, d}, state_of(kWidth, kHeight), coverage.shader());
        CHECK(coverage.most() == 1);
        CHECK(std::count(coverage.hits.begin(), coverage.hits.end(), 1) == kWidth * kHeight);
        std::vector<Pixel> line = line_pixels({-1.0, 31.7}, {kWidth + 1.0, 31.7}, kWidth, kHeight);
        REQUIRE(line.size() == static_cast<std::size_t>(kWidth));
        CHECK(std::all_of(line.begin(), line.end(), [](const Pixel& p) { return p.second == 31; }));
    }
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
