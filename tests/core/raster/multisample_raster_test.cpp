// The rasterizer with several samples per pixel: coverage decided per sample by the same edge
// functions and fill rule, depth per sample on the triangle's plane, lines as GL's rectangles, and
// one sample at the centre exactly as without multisampling.
#include "catch_compat.h"

#include <bit>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/raster/rasterizer.h"
#include "phonglab/core/raster/sample_pattern.h"

using namespace phonglab;

namespace {

constexpr int kSize = 16;

RasterVertex at_window(double x, double y, double z_ndc = 0.0) {
    RasterVertex v;
    v.clip = glm::dvec4(2.0 * x / kSize - 1.0, 2.0 * y / kSize - 1.0, z_ndc, 1.0);
    return v;
}

SampleLayout llvmpipe_four() {
    return sample_layout(reference_sample_pattern(4)->positions);
}

RasterState four_samples(CullFace cull = CullFace::none) {
    RasterState state{kSize, kSize, cull, kLlvmpipeHorizontalEdgeRule, 0};
    state.samples = llvmpipe_four();
    return state;
}

// Each pixel's covered samples, as a mask; a sample covered twice fails the test.
std::map<std::pair<int, int>, unsigned> masks_of(const std::vector<std::array<RasterVertex, 3>>& triangles,
                                                 const RasterState& state) {
    std::map<std::pair<int, int>, unsigned> masks;
    for (const auto& triangle : triangles)
        rasterize_triangle(triangle, state, [&](const Fragment& f) {
            unsigned& mask = masks[{f.x, f.y}];
            CHECK((mask & f.coverage) == 0u);  // the fill rule gives each sample to one triangle
            mask |= f.coverage;
        });
    return masks;
}

// The rectangle x in [-1, right], y in [-1, 17] as two triangles sharing a diagonal.
std::vector<std::array<RasterVertex, 3>> left_of(double right) {
    RasterVertex a = at_window(-1, -1), b = at_window(right, -1), c = at_window(right, 17),
                 d = at_window(-1, 17);
    return {{a, b, c}, {a, c, d}};
}

}  // namespace

TEST_CASE("sample layouts: llvmpipe's four positions on the 1/256 grid, bad ones refused",
          "[raster][multisample]") {
    SampleLayout four = llvmpipe_four();
    REQUIRE(four.count == 4);
    CHECK(four.at[0].x == 96);
    CHECK(four.at[0].y == 32);
    CHECK(four.at[1].x == 224);
    CHECK(four.at[3].y == 224);
    SampleLayout centre;
    CHECK(centre.count == 1);
    CHECK(centre.at[0].x == 128);
    CHECK(centre.at[0].y == 128);
    CHECK_THROWS_AS(sample_layout({}), std::invalid_argument);
    CHECK_THROWS_AS(sample_layout({{1.0, 0.5}}), std::invalid_argument);
    CHECK_THROWS_AS(sample_layout(std::vector<glm::dvec2>(17, glm::dvec2(0.5))), std::invalid_argument);
    CHECK(!reference_sample_pattern(2));
    CHECK(reference_sample_counts() == std::vector<int>{1, 4});
}

TEST_CASE("a half-plane covers the samples left of its edge, each once, by the fill rule",
          "[raster][multisample]") {
    // Sample x offsets 0.375, 0.875, 0.125, 0.625: an edge at x = 10 + f covers those below f in pixel 10.
    struct Case {
        double edge;
        unsigned pixel_10;  // the mask of pixel 10's covered samples
    };
    for (Case c : {Case{10.5, 0b0101u}, Case{10.25, 0b0100u}, Case{10.75, 0b1101u}, Case{10.375, 0b0100u},
                   Case{10.0, 0u}, Case{11.0, 0b1111u}}) {
        CAPTURE(c.edge);
        auto masks = masks_of(left_of(c.edge), four_samples());
        for (int y = 0; y < kSize; ++y) {
            CHECK(masks[{9, y}] == 0b1111u);
            CHECK(masks[{10, y}] == c.pixel_10);  // a sample on the right edge is not its own (10.375)
            CHECK(masks.count({11, y}) + masks.count({12, y}) == (c.edge > 11.0 ? 1u : 0u));
        }
    }
}

TEST_CASE("one sample at the centre rasterizes exactly as without multisampling", "[raster][multisample]") {
    std::mt19937 random(15);
    std::uniform_real_distribution<double> coordinate(-4.0, kSize + 4.0), z(-0.9, 0.9);
    RasterState plain{kSize, kSize, CullFace::none, kLlvmpipeHorizontalEdgeRule, 0};
    RasterState centre = plain;
    centre.samples = sample_layout({{0.5, 0.5}});
    for (int t = 0; t < 200; ++t) {
        std::array<RasterVertex, 3> triangle;
        for (RasterVertex& v : triangle) v = at_window(coordinate(random), coordinate(random), z(random));
        std::vector<std::tuple<int, int, double, unsigned>> a, b;
        rasterize_triangle(triangle, plain,
                           [&](const Fragment& f) { a.emplace_back(f.x, f.y, f.depth, f.coverage); });
        rasterize_triangle(triangle, centre,
                           [&](const Fragment& f) { b.emplace_back(f.x, f.y, f.depth, f.coverage); });
        CHECK(a == b);
    }
}

TEST_CASE("a sample's depth is on the triangle's plane, not the centre's", "[raster][multisample]") {
    // z_ndc = x / 8 - 1: window depth (z + 1) / 2 = x / 16, 1/16 per pixel across.
    std::vector<double> depths;
    RasterState state = four_samples();
    rasterize_triangle({at_window(0, 0, -1.0), at_window(16, 0, 1.0), at_window(0, 16, -1.0)}, state,
                       [&](const Fragment& f) {
                           if (f.x != 3 || f.y != 3) return;
                           CHECK(f.depth == Approx(3.5 / 16));
                           for (int s = 0; s < 4; ++s) depths.push_back(f.sample_depth(state.samples, s));
                       });
    REQUIRE(depths.size() == 4);
    CHECK(depths[0] == Approx(3.375 / 16));
    CHECK(depths[1] == Approx(3.875 / 16));
    CHECK(depths[2] == Approx(3.125 / 16));
    CHECK(depths[3] == Approx(3.625 / 16));
}

TEST_CASE(
    "a multisampled line is a one-pixel rectangle, and a line under about a pixel is dropped as llvmpipe "
    "drops it",
    "[raster][multisample]") {
    std::map<std::pair<int, int>, int> counts;
    auto count = [&](const Fragment& f) { counts[{f.x, f.y}] += std::popcount(f.coverage); };
    rasterize_line({at_window(2.5, 8.0), at_window(13.5, 8.0)}, four_samples(), count);
    for (int x = 3; x <= 12; ++x) {
        CHECK(counts[{x, 7}] == 2);  // samples at y 0.625 and 0.875 of row 7: within half a pixel of 8
        CHECK(counts[{x, 8}] == 2);  // and at 0.125 and 0.375 of row 8
    }
    for (const auto& [pixel, n] : counts) CHECK((pixel.second == 7 || pixel.second == 8));
    counts.clear();
    rasterize_line({at_window(9.84, 7.18), at_window(9.64, 7.75)}, four_samples(), count);
    CHECK(counts.empty());  // its box of pixel corners in [min, max) is empty (setup_line.cpp)
}

TEST_CASE("triangle ties: the samples a vertex's snapping decides, the triangle's own coverage unchanged",
          "[raster][multisample]") {
    RasterState state = four_samples(CullFace::back);
    state.ties.triangle_ties = true;
    // A left edge through sample 0's column of x = 5 (offset 96/256): its vertices at 96.5/256 snap
    // to 96 (on the sample: a left edge owns it) or, moved by the tie distance, to 97 (past it).
    auto edge_at = [](double subpixel) { return 5.0 + subpixel / 256.0; };
    std::map<CoverageTie, std::map<std::pair<int, int>, unsigned>> on_boundary, off_boundary;
    for (auto [x, ties] : {std::pair{edge_at(96.5), &on_boundary}, std::pair{edge_at(96.25), &off_boundary}})
        rasterize_triangle({at_window(x, 1.0), at_window(12.0, 8.0), at_window(x, 14.0)}, state,
                           [&, ties = ties](const Fragment& f) {
                               (*ties)[f.ties.coverage_tie][{f.x, f.y}] |= f.coverage;
                           });
    CHECK(off_boundary.size() == 1);  // none but CoverageTie::none: no coordinate near a boundary
    REQUIRE(on_boundary.count(CoverageTie::drawn) == 1);
    for (int y = 3; y <= 12; ++y) CHECK(on_boundary[CoverageTie::drawn][{5, y}] == 0b0001u);
    // Drawn here, whether tied or not, are the samples the triangle covers without ties.
    std::mt19937 random(31);
    std::uniform_real_distribution<double> coordinate(-4.0, kSize + 4.0);
    RasterState plain = four_samples(CullFace::back);
    int tied = 0;
    for (int t = 0; t < 300; ++t) {
        std::array<RasterVertex, 3> triangle;
        for (RasterVertex& v : triangle) {
            // every other triangle with its coordinates on rounding boundaries, where ties are
            double x = coordinate(random), y = coordinate(random);
            if (t % 2 == 0)
                x = (std::floor(x * 256.0) + 0.5) / 256.0, y = (std::floor(y * 256.0) + 0.5) / 256.0;
            v = at_window(x, y);
        }
        std::map<std::pair<int, int>, unsigned> with_ties, without;
        rasterize_triangle(triangle, state, [&](const Fragment& f) {
            if (f.ties.coverage_tie != CoverageTie::undrawn) with_ties[{f.x, f.y}] |= f.coverage;
            tied += f.ties.coverage_tie != CoverageTie::none;
        });
        rasterize_triangle(triangle, plain, [&](const Fragment& f) { without[{f.x, f.y}] |= f.coverage; });
        CHECK(with_ties == without);
    }
    CHECK(tied > 0);
}

TEST_CASE("a sliver shaded at a centre outside it takes the unsnapped plane", "[raster][multisample]") {
    // 0.1 px high, covering sample 1 (0.875, 0.375) of pixel (6, 6) but not its centre: the varying,
    // linear in x and y, is extrapolated to the centre on the plane of the unsnapped vertices
    // (llvmpipe's), exactly; the snapped vertices' plane gives another value.
    RasterState state = four_samples();
    state.varying_count = 1;
    auto vertex = [](double x, double y) {
        RasterVertex v = at_window(x, y);
        v.varyings[0] = 3.0 * x - 7.0 * y;
        return v;
    };
    std::array<RasterVertex, 3> sliver = {vertex(4.0013, 6.3301), vertex(9.0029, 6.3317),
                                          vertex(6.5011, 6.4311)};
    bool found = false;
    rasterize_triangle(sliver, state, [&](const Fragment& f) {
        if (f.x != 6 || f.y != 6) return;
        found = true;
        CHECK(f.coverage == 0b0010u);
        CHECK(f.varyings[0] == Approx(3.0 * 6.5 - 7.0 * 6.5).margin(1e-9));
    });
    CHECK(found);
}
