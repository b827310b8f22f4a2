// The scan (raster_scan.h) on hand-checked cases: the fill rule on shared edges and vertices, a
// watertight mesh, exact coverage of a grid-aligned rectangle, and the smallest and widest targets.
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
