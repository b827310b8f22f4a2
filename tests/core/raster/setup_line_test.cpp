// Line setup (setup_line.cpp): single-sampled lines follow the diamond-exit rule as llvmpipe
// approximates it.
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
