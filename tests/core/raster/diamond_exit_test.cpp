// The reference's lines against GL's diamond-exit rule computed on its own (OpenGL 4.6 §14.5.1), on
// random segments: the line check (docs/image-match.md#lines-judged-as-lines) takes the reference's
// fragments as the ideal ones, each end widened by how far the rule's lies from them (the record's
// slack), so they must lie within a fragment of the rule's in number and within a pixel in place;
// how often the counts differ is printed.
#include "catch_compat.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <set>
#include <utility>

#include <glm/vec2.hpp>

#include "core/raster/rasterizer.h"

using namespace phonglab;

namespace {

constexpr int kSize = 64;

// The L1 distance from the pixel centre c to the segment a–b: least at an end or where the segment
// crosses the centre's row or column.
double l1_distance(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    auto l1 = [&](glm::dvec2 p) { return std::abs(p.x - c.x) + std::abs(p.y - c.y); };
    double best = std::min(l1(a), l1(b));
    for (int axis = 0; axis < 2; ++axis) {
        double from = a[axis], to = b[axis];
        if (from == to || (c[axis] - from) * (c[axis] - to) > 0.0) continue;
        best = std::min(best, l1(a + (b - a) * ((c[axis] - from) / (to - from))));
    }
    return best;
}

// GL's rule: a fragment where the segment meets the pixel's diamond (|dx| + |dy| < 1/2) and its
// end pb does not lie in that diamond, both ends first moved by −(ε, ε²), as the rule says, so that
// a segment along a diamond's boundary or an end on it is decided (ε small against the lattice's
// quarter pixel, ε² still well above a double's step at these coordinates).
std::set<std::pair<int, int>> diamond_exit(glm::dvec2 a, glm::dvec2 b) {
    constexpr double kEpsilon = 1e-6;
    a -= glm::dvec2{kEpsilon, kEpsilon * kEpsilon};
    b -= glm::dvec2{kEpsilon, kEpsilon * kEpsilon};
    std::set<std::pair<int, int>> fragments;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::dvec2 c{x + 0.5, y + 0.5};
            if (l1_distance(a, b, c) < 0.5 && std::abs(b.x - c.x) + std::abs(b.y - c.y) >= 0.5) fragments.insert({x, y});
        }
    return fragments;
}

std::set<std::pair<int, int>> reference_fragments(glm::dvec2 a, glm::dvec2 b) {
    auto at = [](glm::dvec2 p) {
        RasterVertex v;
        v.clip = {2.0 * p.x / kSize - 1.0, 2.0 * p.y / kSize - 1.0, 0.0, 1.0};
        return v;
    };
    std::set<std::pair<int, int>> fragments;
    RasterState state{kSize, kSize, CullFace::none, kLlvmpipeHorizontalEdgeRule, 0};
    rasterize_line({at(a), at(b)}, state, [&](const Fragment& f) { fragments.insert({f.x, f.y}); });
    return fragments;
}

// Whether every fragment of `some` lies within one pixel in x and in y of one of `other`.
bool within_a_pixel(const std::set<std::pair<int, int>>& some, const std::set<std::pair<int, int>>& other) {
    return std::all_of(some.begin(), some.end(), [&](const auto& f) {
        return std::any_of(other.begin(), other.end(), [&](const auto& g) {
            return std::abs(f.first - g.first) <= 1 && std::abs(f.second - g.second) <= 1;
        });
    });
}

}  // namespace

TEST_CASE("lines: the reference's fragments are the diamond-exit rule's, count and place", "[core][lines]") {
    std::mt19937 random(31);
    std::uniform_real_distribution<double> coordinate(2.0, kSize - 2.0);
    std::uniform_int_distribution<int> lattice(4, 4 * (kSize - 2));
    int same = 0, one_off = 0, more = 0;
    constexpr int kLines = 600;
    for (int i = 0; i < kLines; ++i) {
        glm::dvec2 a{coordinate(random), coordinate(random)}, b{coordinate(random), coordinate(random)};
        if (i % 3 == 0) a = {lattice(random) / 4.0, lattice(random) / 4.0}, b = {lattice(random) / 4.0, lattice(random) / 4.0};
        if (a == b) continue;
        std::set<std::pair<int, int>> ideal = diamond_exit(a, b), drawn = reference_fragments(a, b);
        int difference = std::abs(static_cast<int>(ideal.size()) - static_cast<int>(drawn.size()));
        same += difference == 0;
        one_off += difference == 1;
        more += difference > 1;
        CAPTURE(a.x, a.y, b.x, b.y, ideal.size(), drawn.size());
        CHECK(difference <= 1);
        CHECK(within_a_pixel(drawn, ideal));
    }
    std::cout << "diamond-exit rule against the reference, " << kLines << " random lines (a third on the quarter-pixel "
              << "lattice): the same count " << same << ", one off " << one_off << ", more " << more << "\n";
}
