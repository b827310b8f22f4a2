// Triangle setup: window coordinates, the snapped vertices' edge functions, the barycentric plane, and
// the ties of the exact level (tie_placements) and the conformant level (scan_with_latitude).
#include "core/raster/setup_triangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "core/raster/raster_scan.h"

namespace phonglab::raster {
namespace {

WindowVertex to_window(const RasterVertex& v, const RasterState& state) {
    double inv_w = 1.0 / v.clip.w;
    WindowVertex w;
    w.position = {(v.clip.x * inv_w + 1.0) * 0.5 * state.width,
                  (v.clip.y * inv_w + 1.0) * 0.5 * state.height};
    w.x = snap(w.position.x);
    w.y = snap(w.position.y);
    w.z = (v.clip.z * inv_w + 1.0) * 0.5;
    w.inv_w = inv_w;
    w.varyings = &v.varyings;
    return w;
}

// Depth linear in screen space, varyings perspective-correct, from screen-space barycentrics.
Fragment interpolate(const std::array<WindowVertex, 3>& v, const std::array<double, 3>& b,
                     int varying_count) {
    Fragment f;
    f.depth = b[0] * v[0].z + b[1] * v[1].z + b[2] * v[2].z;
    std::array<double, 3> p = {b[0] * v[0].inv_w, b[1] * v[1].inv_w, b[2] * v[2].inv_w};
    double inv_sum = 1.0 / (p[0] + p[1] + p[2]);
    for (double& weight : p) weight *= inv_sum;
    for (int k = 0; k < varying_count; ++k)
        f.varyings[k] = p[0] * (*v[0].varyings)[k] + p[1] * (*v[1].varyings)[k] + p[2] * (*v[2].varyings)[k];
    return f;
}

// Screen-space barycentrics from the unsnapped vertices, as llvmpipe's attribute planes are. The
// depth of a sliver (a triangle lower than kSliverHeight, where the unsnapped plane would extrapolate
// far from a covered centre) takes the snapped plane instead, which keeps its per-sample slopes
// llvmpipe's. The varyings keep the unsnapped plane wherever it has a positive area, except at a
// covered centre of a triangle lower than kTriangleTieDistance, whose plane is float noise: there the
// snapped barycentrics, which the centre holds in [0, 1]. The views that decided each rule are in
// docs/antialiasing.md#how-the-reference-follows-it and tests/regression/.
constexpr double kSliverHeight = 0.25;  // pixels

class BarycentricPlane {
public:
    BarycentricPlane(const std::array<WindowVertex, 3>& v, std::int64_t snapped_area)
        : origin_(v[0].position),
          a_(v[1].position - v[0].position),
          b_(v[2].position - v[0].position),
          area_(a_.x * b_.y - b_.x * a_.y),
          inv_snapped_area_(1.0 / static_cast<double>(snapped_area)) {
        double longest = std::max({glm::length(a_), glm::length(b_), glm::length(b_ - a_)});
        unsnapped_ = area_ > 0.0 && area_ >= kSliverHeight * longest;  // the lowest height is area / longest
        has_plane_ = area_ > 0.0 && area_ >= kTriangleTieDistance * longest;
    }

    // How the barycentrics change per pixel in x and in y (the plane's gradient), for the depth at a
    // sample away from the centre; `edges` the snapped triangle's, as at() takes them.
    std::array<glm::dvec2, 3> slopes(const std::array<EdgeFunction, 3>& edges) const {
        if (!unsnapped_) {
            double per_pixel = static_cast<double>(kSubpixelOne) * inv_snapped_area_;
            std::array<glm::dvec2, 3> d;
            for (int i = 0; i < 3; ++i)
                d[i] = {static_cast<double>(edges[i].step_x) * per_pixel,
                        static_cast<double>(edges[i].step_y) * per_pixel};
            return d;
        }
        glm::dvec2 d1{b_.y / area_, -b_.x / area_}, d2{-a_.y / area_, a_.x / area_};
        return {-d1 - d2, d1, d2};
    }

    // The barycentrics at (x, y), the centre of a pixel with a covered sample, `edges` the snapped
    // edge functions there. For the depth (whose per-sample slopes are the same plane's).
    std::array<double, 3> at(double x, double y, const std::array<std::int64_t, 3>& edges) const {
        return unsnapped_ ? unsnapped_at(x, y) : snapped_at(edges);
    }
    // For the varyings: the unsnapped plane where it is a plane, or where the centre is outside (above).
    std::array<double, 3> shading_at(double x, double y, const std::array<std::int64_t, 3>& edges) const {
        bool centre_inside = edges[0] >= 0 && edges[1] >= 0 && edges[2] >= 0;
        return has_plane_ || (!centre_inside && area_ > 0.0) ? unsnapped_at(x, y) : snapped_at(edges);
    }

private:
    std::array<double, 3> snapped_at(const std::array<std::int64_t, 3>& edges) const {
        return {static_cast<double>(edges[0]) * inv_snapped_area_,
                static_cast<double>(edges[1]) * inv_snapped_area_,
                static_cast<double>(edges[2]) * inv_snapped_area_};
    }
    std::array<double, 3> unsnapped_at(double x, double y) const {
        glm::dvec2 r{x - origin_.x, y - origin_.y};
        double b1 = (r.x * b_.y - b_.x * r.y) / area_, b2 = (a_.x * r.y - r.x * a_.y) / area_;
        return {1.0 - b1 - b2, b1, b2};
    }

    glm::dvec2 origin_, a_, b_;
    double area_, inv_snapped_area_;
    bool unsnapped_ = false;
    bool has_plane_ = false;  // a height above the float rounding of its vertices (kTriangleTieDistance)
};

// The snapped placements of a CCW triangle's vertices within kTriangleTieDistance of their unsnapped
// positions, the triangle itself first: each coordinate that a shift of ±distance snaps to the
// neighbouring 1/256 (never further: the distance is under half a step) doubles them.
std::vector<std::array<WindowVertex, 3>> tie_placements(const std::array<WindowVertex, 3>& v) {
    std::vector<std::array<WindowVertex, 3>> placements{v};
    for (int i = 0; i < 3; ++i)
        for (int axis = 0; axis < 2; ++axis) {
            double at = v[i].position[axis];
            std::int64_t snapped = axis == 0 ? v[i].x : v[i].y;
            std::int64_t low = snap(at - kTriangleTieDistance), high = snap(at + kTriangleTieDistance);
            std::int64_t other = low != snapped ? low : high;
            if (other == snapped) continue;
            for (std::size_t k = 0, n = placements.size(); k < n; ++k) {
                std::array<WindowVertex, 3> moved = placements[k];
                (axis == 0 ? moved[i].x : moved[i].y) = other;
                placements.push_back(moved);
            }
        }
    return placements;
}

// As scan_ccw_triangle for the triangle placements[0], calling visit(x, y, e, coverage, tie) once
// per CoverageTie of the pixel's samples: covered in every placement (none), here only (drawn), in
// another only (undrawn). A placement that snapping makes degenerate or reversed covers nothing.
template <class Visit>
void scan_with_ties(const std::vector<std::array<WindowVertex, 3>>& placements, const RasterState& state,
                    Visit&& visit) {
    std::vector<TriangleEdges> edges;
    std::vector<bool> drawn;
    std::int64_t x_min = placements[0][0].x, x_max = x_min, y_min = placements[0][0].y, y_max = y_min;
    for (const std::array<WindowVertex, 3>& p : placements) {
        edges.emplace_back(p, state.horizontal_edges);
        drawn.push_back(doubled_area(p) > 0);
        for (const WindowVertex& w : p) {
            x_min = std::min(x_min, w.x), x_max = std::max(x_max, w.x);
            y_min = std::min(y_min, w.y), y_max = std::max(y_max, w.y);
        }
    }
    auto [x0, x1, y0, y1] = sample_pixel_box(x_min, x_max, y_min, y_max, state);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            unsigned here = edges[0].coverage(x, y, state.samples), every = here, some = here;
            for (std::size_t k = 1; k < edges.size(); ++k) {
                unsigned covered = drawn[k] ? edges[k].coverage(x, y, state.samples) : 0u;
                every &= covered;
                some |= covered;
            }
            if (some == 0) continue;
            std::array<std::int64_t, 3> e =
                edges[0].at(x * kSubpixelOne + kHalfPixel, y * kSubpixelOne + kHalfPixel);
            if (here & every) visit(x, y, e, here & every, CoverageTie::none);
            if (here & ~every) visit(x, y, e, here & ~every, CoverageTie::drawn);
            if (some & ~here) visit(x, y, e, some & ~here, CoverageTie::undrawn);
        }
}

// The vertices with their window positions rounded to the nearest point of the 2^-bits grid, for the
// attribute planes only: the coverage keeps the 1/256 grid (x, y) as it was.
std::array<WindowVertex, 3> snapped_to_grid(std::array<WindowVertex, 3> v, int bits) {
    const double steps = std::ldexp(1.0, bits);
    for (WindowVertex& w : v)
        w.position = {std::nearbyint(w.position.x * steps) / steps, std::nearbyint(w.position.y * steps) / steps};
    return v;
}

// Signed distance (window pixels) of (px, py) from the unsnapped edge a → b, positive to its left:
// inside a CCW triangle.
double edge_distance(glm::dvec2 a, glm::dvec2 b, double px, double py) {
    glm::dvec2 e = b - a;
    double length = glm::length(e);
    if (length == 0.0) return 0.0;
    return (e.x * (py - a.y) - e.y * (px - a.x)) / length;
}

// As scan_with_ties, for the conformant level: a sample covered here is certain (none) where it
// lies deeper than state.ties.edge_latitude inside every unsnapped edge, else a tie (drawn); a sample
// not covered here within that distance outside the triangle is a tie too (undrawn).
template <class Visit>
void scan_with_latitude(const std::array<WindowVertex, 3>& v, const RasterState& state, Visit&& visit) {
    TriangleEdges edges(v, state.horizontal_edges);
    const double d = state.ties.edge_latitude;
    const auto reach = static_cast<std::int64_t>(std::ceil(d * static_cast<double>(kSubpixelOne)));
    auto [x_min, x_max] = std::minmax({v[0].x, v[1].x, v[2].x});
    auto [y_min, y_max] = std::minmax({v[0].y, v[1].y, v[2].y});
    auto [x0, x1, y0, y1] = sample_pixel_box(x_min - reach, x_max + reach, y_min - reach, y_max + reach, state);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            unsigned here = edges.coverage(x, y, state.samples), every = 0, some = here, open = 0;
            for (int s = 0; s < state.samples.count; ++s) {
                double px = x + static_cast<double>(state.samples.at[s].x) / static_cast<double>(kSubpixelOne),
                       py = y + static_cast<double>(state.samples.at[s].y) / static_cast<double>(kSubpixelOne);
                double inside = 1e300;
                for (int i = 0; i < 3; ++i) {
                    double distance = edge_distance(v[i].position, v[(i + 1) % 3].position, px, py);
                    inside = std::min(inside, distance);
                    // near an edge of the outline
                    if (distance <= d && !state.ties.shared_edges[i]) open |= 1u << s;
                }
                if (inside > d) every |= 1u << s;
                if (inside >= -d) some |= 1u << s;
            }
            if (some == 0) continue;
            std::array<std::int64_t, 3> e = edges.at(x * kSubpixelOne + kHalfPixel, y * kSubpixelOne + kHalfPixel);
            if (here & every) visit(x, y, e, here & every, CoverageTie::none, false);
            if (here & ~every & open) visit(x, y, e, here & ~every & open, CoverageTie::drawn, false);
            if (here & ~every & ~open) visit(x, y, e, here & ~every & ~open, CoverageTie::drawn, true);
            if (some & ~here) visit(x, y, e, some & ~here, CoverageTie::undrawn, false);
        }
}

void fill_window_triangle(std::array<WindowVertex, 3> v, const RasterState& state,
                          const FragmentShader& shader) {
    std::int64_t area = doubled_area(v);
    if (area == 0) return;  // degenerate once snapped: GL draws nothing
    bool front = area > 0;
    if (!front && state.cull == CullFace::back) return;
    if (!front) {  // make it CCW; the barycentrics follow the swapped vertices
        std::swap(v[1], v[2]);
        area = -area;
    }
    BarycentricPlane plane(v, area);
    const bool snapped = state.ties.snapped_interpolation_bits > 0;
    const std::array<WindowVertex, 3> on_grid =
        snapped ? snapped_to_grid(v, state.ties.snapped_interpolation_bits) : v;
    const BarycentricPlane snapped_plane(on_grid, area);
    glm::dvec2 depth_slope{0.0};
    if (state.samples.count > 1) {
        std::array<glm::dvec2, 3> d = plane.slopes(TriangleEdges(v, state.horizontal_edges).edges);
        depth_slope = d[0] * v[0].z + d[1] * v[1].z + d[2] * v[2].z;
    }
    auto emit = [&](int x, int y, const std::array<std::int64_t, 3>& e, unsigned coverage, CoverageTie tie,
                    bool across_shared_edge = false) {
        std::array<double, 3> b = plane.at(x + 0.5, y + 0.5, e),
                              shaded = plane.shading_at(x + 0.5, y + 0.5, e);
        Fragment f = interpolate(v, b, state.varying_count);
        if (shaded != b) f.varyings = interpolate(v, shaded, state.varying_count).varyings;
        f.ties.snapped_depth = f.depth;
        f.ties.snapped_varyings = f.varyings;
        if (snapped) {
            f.ties.snapped_depth = interpolate(on_grid, snapped_plane.at(x + 0.5, y + 0.5, e), 0).depth;
            f.ties.snapped_varyings =
                interpolate(on_grid, snapped_plane.shading_at(x + 0.5, y + 0.5, e), state.varying_count).varyings;
        }
        if (state.ties.interpolate_snapped) {
            f.depth = f.ties.snapped_depth;
            f.varyings = f.ties.snapped_varyings;
        }
        f.x = x;
        f.y = y;
        f.front_facing = front;
        f.coverage = coverage;
        f.ties.coverage_tie = tie;
        f.ties.across_shared_edge = across_shared_edge;
        f.depth_slope = depth_slope;
        shader(f);
    };
    if (state.ties.edge_latitude > 0.0) return scan_with_latitude(v, state, emit);
    if (state.ties.triangle_ties) {
        std::vector<std::array<WindowVertex, 3>> placements = tie_placements(v);
        if (placements.size() > 1) {
            scan_with_ties(placements, state, emit);
            return;
        }
    }
    scan_ccw_triangle(v, state, [&](int x, int y, const std::array<std::int64_t, 3>& e, unsigned coverage) {
        emit(x, y, e, coverage, CoverageTie::none);
    });
}

}  // namespace

void fill_polygon(const ClipPolygon& polygon, const RasterState& state, const FragmentShader& shader) {
    for (int i = 0; i < polygon.count; ++i)
        if (!(polygon.vertices[i].clip.w > 0.0)) return;  // only a degenerate polygon gets here
    WindowVertex first = to_window(polygon.vertices[0], state);
    for (int i = 1; i + 1 < polygon.count; ++i)
        fill_window_triangle(
            {first, to_window(polygon.vertices[i], state), to_window(polygon.vertices[i + 1], state)}, state,
            shader);
}

}  // namespace phonglab::raster
