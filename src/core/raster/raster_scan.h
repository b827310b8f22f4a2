// The scan of edge functions that every primitive is filled by, as llvmpipe's lp_rast_tri.c is for
// its triangles and the quads of its lines: the 1/256-pixel grid, a window vertex on it, an edge
// function with the fill rule's bias, and the pixels of a counter-clockwise triangle with a covered
// sample. Private to the rasterizer (rasterizer.cpp, setup_triangle.cpp, setup_line.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include <glm/vec2.hpp>

#include "core/raster/rasterizer.h"

namespace phonglab::raster {

inline constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;
inline constexpr std::int64_t kHalfPixel = kSubpixelOne / 2;  // pixel centres sit at k·one + half

// A vertex in window space. Coverage uses x, y on the 1/256-pixel grid; interpolation uses the
// unsnapped position, as llvmpipe's setup computes its attribute planes from the float vertices.
struct WindowVertex {
    std::int64_t x = 0, y = 0;
    glm::dvec2 position{0.0};  // unsnapped
    double z = 0.0;            // window-space depth
    double inv_w = 1.0;        // 1 / w_clip, for perspective-correct interpolation
    const Varyings* varyings = nullptr;
};

inline std::int64_t snap(double window_coordinate) {
    return static_cast<std::int64_t>(std::nearbyint(window_coordinate * static_cast<double>(kSubpixelOne)));
}

// E(P) = dx·(Py − y0) − dy·(Px − x0): positive left of the directed edge, inside a CCW triangle.
struct EdgeFunction {
    std::int64_t step_x = 0, step_y = 0;  // ∂E/∂Px, ∂E/∂Py in subpixel units
    std::int64_t at_origin = 0;           // E at subpixel (0, 0)
    std::int64_t bias = 0;                // 0 where the edge owns centres on it, −1 where it does not

    EdgeFunction(const WindowVertex& from, const WindowVertex& to, HorizontalEdgeRule rule) {
        std::int64_t dx = to.x - from.x, dy = to.y - from.y;
        step_x = -dy;
        step_y = dx;
        at_origin = dy * from.x - dx * from.y;
        // A CCW triangle (y up) lies to the right of an edge going down (a left edge), above an edge
        // going +x (a bottom edge) and below one going −x (a top edge).
        bool left = dy < 0;
        bool owned_horizontal = dy == 0 && (rule == HorizontalEdgeRule::bottom ? dx > 0 : dx < 0);
        bias = left || owned_horizontal ? 0 : -1;
    }
    std::int64_t at(std::int64_t px, std::int64_t py) const { return at_origin + step_x * px + step_y * py; }
};

// The signed area (doubled, subpixel units²): positive for counter-clockwise in window space.
inline std::int64_t doubled_area(const std::array<WindowVertex, 3>& v) {
    return (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
}

// A counter-clockwise triangle's three edge functions, and which of a pixel's samples they cover.
struct TriangleEdges {
    std::array<EdgeFunction, 3> edges;

    TriangleEdges(const std::array<WindowVertex, 3>& v, HorizontalEdgeRule rule)
        : edges{EdgeFunction(v[1], v[2], rule), EdgeFunction(v[2], v[0], rule),
                EdgeFunction(v[0], v[1], rule)} {}

    std::array<std::int64_t, 3> at(std::int64_t px, std::int64_t py) const {
        return {edges[0].at(px, py), edges[1].at(px, py), edges[2].at(px, py)};
    }
    bool inside(const std::array<std::int64_t, 3>& e) const {
        return e[0] + edges[0].bias >= 0 && e[1] + edges[1].bias >= 0 && e[2] + edges[2].bias >= 0;
    }
    unsigned coverage(int x, int y, const SampleLayout& samples) const {
        unsigned covered = 0;
        for (int s = 0; s < samples.count; ++s)
            if (inside(at(x * kSubpixelOne + samples.at[s].x, y * kSubpixelOne + samples.at[s].y)))
                covered |= 1u << s;
        return covered;
    }
};

// The pixels k with a sample k·one + o in [lo, hi] (subpixel units) for some offset o in
// [o_lo, o_hi] (the centre alone: both half), clamped to [0, size).
inline std::pair<int, int> pixel_span(std::int64_t lo, std::int64_t hi, int size, std::int64_t o_lo = kHalfPixel,
                               std::int64_t o_hi = kHalfPixel) {
    auto floor_div = [](std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
    std::int64_t first = -floor_div(-(lo - o_hi), kSubpixelOne);  // ceil
    std::int64_t last = floor_div(hi - o_lo, kSubpixelOne);
    return {static_cast<int>(std::max<std::int64_t>(first, 0)),
            static_cast<int>(std::min<std::int64_t>(last, size - 1))};
}

// The pixels whose samples may lie in [x_min, x_max] × [y_min, y_max] (subpixel units), clamped to
// the target: {x0, x1, y0, y1}.
inline std::array<int, 4> sample_pixel_box(std::int64_t x_min, std::int64_t x_max, std::int64_t y_min,
                                    std::int64_t y_max, const RasterState& state) {
    const SampleLayout& samples = state.samples;
    std::int64_t ox_lo = samples.at[0].x, ox_hi = ox_lo, oy_lo = samples.at[0].y, oy_hi = oy_lo;
    for (int s = 1; s < samples.count; ++s) {
        ox_lo = std::min(ox_lo, samples.at[s].x), ox_hi = std::max(ox_hi, samples.at[s].x);
        oy_lo = std::min(oy_lo, samples.at[s].y), oy_hi = std::max(oy_hi, samples.at[s].y);
    }
    auto [x0, x1] = pixel_span(x_min, x_max, state.width, ox_lo, ox_hi);
    auto [y0, y1] = pixel_span(y_min, y_max, state.height, oy_lo, oy_hi);
    return {x0, x1, y0, y1};
}

// Calls visit(x, y, e, coverage) for each pixel of a counter-clockwise triangle with a covered
// sample, e its three edge functions at the pixel centre (e[i] / area is vertex i's barycentric),
// coverage a bit per covered sample. One sample is decided at the centre; several, each by the same
// edge functions and fill rule.
template <class Visit>
void scan_ccw_triangle(const std::array<WindowVertex, 3>& v, const RasterState& state, Visit&& visit) {
    const TriangleEdges edges(v, state.horizontal_edges);
    auto [x_min, x_max] = std::minmax({v[0].x, v[1].x, v[2].x});
    auto [y_min, y_max] = std::minmax({v[0].y, v[1].y, v[2].y});
    auto [x0, x1, y0, y1] = sample_pixel_box(x_min, x_max, y_min, y_max, state);
    for (int y = y0; y <= y1; ++y) {
        std::int64_t py = y * kSubpixelOne + kHalfPixel;
        for (int x = x0; x <= x1; ++x) {
            std::array<std::int64_t, 3> e = edges.at(x * kSubpixelOne + kHalfPixel, py);
            if (state.samples.count == 1) {  // at the centre: e itself
                if (edges.inside(e)) visit(x, y, e, 1u);
                continue;
            }
            if (unsigned coverage = edges.coverage(x, y, state.samples); coverage != 0) visit(x, y, e, coverage);
        }
    }
}

}  // namespace phonglab::raster
