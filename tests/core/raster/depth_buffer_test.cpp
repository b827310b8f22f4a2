// The depth buffer the rasterizer's fragments are tested against (rasterizer.h): GL_LESS, cleared
// to 1, and an image independent of draw order.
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
