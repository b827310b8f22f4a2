// The GL-rules rasterizer: homogeneous clipping, 1/256-pixel snapping, integer edge functions with
// llvmpipe's fill convention, perspective-correct barycentrics, and lines set up as llvmpipe does.
#include "phonglab/core/render/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace phonglab {
namespace {

constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;
constexpr std::int64_t kHalfPixel = kSubpixelOne / 2;  // pixel centres sit at k·one + half
constexpr int kClipPlaneCount = 6;

// Signed distance to a plane of the view volume, ≥ 0 inside: near, far, right, left, top, bottom.
double plane_distance(int plane, const glm::dvec4& c) {
    switch (plane) {
        case 0:
            return c.w + c.z;
        case 1:
            return c.w - c.z;
        case 2:
            return c.w - c.x;
        case 3:
            return c.w + c.x;
        case 4:
            return c.w - c.y;
        default:
            return c.w + c.y;
    }
}

// Clip-space interpolation is exact for attributes that GL interpolates perspective-correctly.
RasterVertex lerp(const RasterVertex& a, const RasterVertex& b, double t, int varying_count) {
    RasterVertex v;
    v.clip = a.clip + t * (b.clip - a.clip);
    for (int k = 0; k < varying_count; ++k)
        v.varyings[k] = a.varyings[k] + t * (b.varyings[k] - a.varyings[k]);
    return v;
}

// A convex polygon during Sutherland–Hodgman clipping: each plane adds at most one vertex.
struct ClipPolygon {
    std::array<RasterVertex, 3 + kClipPlaneCount> vertices;
    int count = 0;
};

bool inside_all_planes(const RasterVertex& v) {
    for (int plane = 0; plane < kClipPlaneCount; ++plane)
        if (plane_distance(plane, v.clip) < 0.0) return false;
    return true;
}

ClipPolygon clip_against_plane(const ClipPolygon& in, int plane, int varying_count) {
    ClipPolygon out;
    for (int i = 0; i < in.count; ++i) {
        const RasterVertex& a = in.vertices[i];
        const RasterVertex& b = in.vertices[(i + 1) % in.count];
        double da = plane_distance(plane, a.clip), db = plane_distance(plane, b.clip);
        if (da >= 0.0) out.vertices[out.count++] = a;
        if ((da >= 0.0) != (db >= 0.0)) out.vertices[out.count++] = lerp(a, b, da / (da - db), varying_count);
    }
    return out;
}

// A vertex in window space. Coverage uses x, y on the 1/256-pixel grid; interpolation uses the
// unsnapped position, as llvmpipe's setup computes its attribute planes from the float vertices.
struct WindowVertex {
    std::int64_t x = 0, y = 0;
    glm::dvec2 position{0.0};  // unsnapped
    double z = 0.0;            // window-space depth
    double inv_w = 1.0;        // 1 / w_clip, for perspective-correct interpolation
    const Varyings* varyings = nullptr;
};

std::int64_t snap(double window_coordinate) {
    return static_cast<std::int64_t>(std::nearbyint(window_coordinate * static_cast<double>(kSubpixelOne)));
}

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

// The pixels k with a sample k·one + o in [lo, hi] (subpixel units) for some offset o in
// [o_lo, o_hi] (the centre alone: both half), clamped to [0, size).
std::pair<int, int> pixel_span(std::int64_t lo, std::int64_t hi, int size, std::int64_t o_lo = kHalfPixel,
                               std::int64_t o_hi = kHalfPixel) {
    auto floor_div = [](std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
    std::int64_t first = -floor_div(-(lo - o_hi), kSubpixelOne);  // ceil
    std::int64_t last = floor_div(hi - o_lo, kSubpixelOne);
    return {static_cast<int>(std::max<std::int64_t>(first, 0)),
            static_cast<int>(std::min<std::int64_t>(last, size - 1))};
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

// The signed area (doubled, subpixel units²): positive for counter-clockwise in window space.
std::int64_t doubled_area(const std::array<WindowVertex, 3>& v) {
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

// The pixels whose samples may lie in [x_min, x_max] × [y_min, y_max] (subpixel units), clamped to
// the target: {x0, x1, y0, y1}.
std::array<int, 4> sample_pixel_box(std::int64_t x_min, std::int64_t x_max, std::int64_t y_min,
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
// coverage a bit per covered sample. One sample (at the centre) or several, each decided by the
// same edge functions and fill rule.
template <class Visit>
void scan_ccw_triangle(const std::array<WindowVertex, 3>& v, const RasterState& state, Visit&& visit) {
    std::array<EdgeFunction, 3> edges = {EdgeFunction(v[1], v[2], state.horizontal_edges),
                                         EdgeFunction(v[2], v[0], state.horizontal_edges),
                                         EdgeFunction(v[0], v[1], state.horizontal_edges)};
    auto inside = [&](const std::array<std::int64_t, 3>& e) {
        return e[0] + edges[0].bias >= 0 && e[1] + edges[1].bias >= 0 && e[2] + edges[2].bias >= 0;
    };
    const SampleLayout& samples = state.samples;
    std::int64_t ox_lo = samples.at[0].x, ox_hi = ox_lo, oy_lo = samples.at[0].y, oy_hi = oy_lo;
    for (int s = 1; s < samples.count; ++s) {
        ox_lo = std::min(ox_lo, samples.at[s].x), ox_hi = std::max(ox_hi, samples.at[s].x);
        oy_lo = std::min(oy_lo, samples.at[s].y), oy_hi = std::max(oy_hi, samples.at[s].y);
    }
    auto [x0, x1] = pixel_span(std::min({v[0].x, v[1].x, v[2].x}), std::max({v[0].x, v[1].x, v[2].x}),
                               state.width, ox_lo, ox_hi);
    auto [y0, y1] = pixel_span(std::min({v[0].y, v[1].y, v[2].y}), std::max({v[0].y, v[1].y, v[2].y}),
                               state.height, oy_lo, oy_hi);
    for (int y = y0; y <= y1; ++y) {
        std::int64_t py = y * kSubpixelOne + kHalfPixel;
        for (int x = x0; x <= x1; ++x) {
            std::int64_t px = x * kSubpixelOne + kHalfPixel;
            std::array<std::int64_t, 3> e = {edges[0].at(px, py), edges[1].at(px, py), edges[2].at(px, py)};
            if (samples.count == 1) {  // at the centre: e itself
                if (inside(e)) visit(x, y, e, 1u);
                continue;
            }
            unsigned coverage = 0;
            for (int s = 0; s < samples.count; ++s) {
                std::int64_t sx = x * kSubpixelOne + samples.at[s].x, sy = y * kSubpixelOne + samples.at[s].y;
                if (inside({edges[0].at(sx, sy), edges[1].at(sx, sy), edges[2].at(sx, sy)}))
                    coverage |= 1u << s;
            }
            if (coverage != 0) visit(x, y, e, coverage);
        }
    }
}

// Screen-space barycentrics from the unsnapped vertices, as llvmpipe's attribute planes are; for the
// depth of a sliver, from the snapped edge functions. The criterion: a covered pixel centre lies
// inside the snapped triangle, and snapping moves each vertex by at most √2/512 px, so vertex i's
// unsnapped barycentric there is at least −(√2/512)/hᵢ, hᵢ the unsnapped height over the edge
// opposite it. With every height ≥ kSliverHeight that keeps them all within [−1/90, 1 + 1/45]; a
// lower triangle (a sliver: edge-on at a silhouette, or nearly collinear) extrapolates far, and its
// depth takes the snapped plane, whose per-sample slopes the 4-sample depth calibration
// (tests/gpu/rasterizer_calibration_test.cpp) holds to llvmpipe's. The varyings take the unsnapped
// plane, extrapolated, wherever it has a positive area: llvmpipe's float planes extrapolate too, and
// the snapped plane gave other colours (the partly covered pixels of four swept views at 4 samples,
// up to 59/255 off; at 1 sample, two views of `verify --seed 7` one edge pixel off each: all match
// with the unsnapped plane). At a covered centre a triangle lower than kTriangleTieDistance
// (collinear, or turned over by snapping), whose plane the GPU's float vertices do not determine
// either, keeps the snapped barycentrics, which the centre holds in [0, 1]: extrapolated, such a
// plane gave varyings of 10¹¹. At a centre outside the snapped triangle (multisampled) there are no
// snapped barycentrics to keep in range, and any positive unsnapped plane is taken (one view of
// `verify --seed 7` at 4 samples differed otherwise).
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

// Signed distance (window pixels) of (px, py) from the unsnapped edge a → b, positive to its left:
// inside a CCW triangle.
double edge_distance(glm::dvec2 a, glm::dvec2 b, double px, double py) {
    glm::dvec2 e = b - a;
    double length = glm::length(e);
    if (length == 0.0) return 0.0;
    return (e.x * (py - a.y) - e.y * (px - a.x)) / length;
}

// As scan_with_ties, for the conformant level: a sample covered here is certain (none) where it
// lies deeper than state.edge_latitude inside every unsnapped edge, else a tie (drawn); a sample
// not covered here within that distance outside the triangle is a tie too (undrawn).
template <class Visit>
void scan_with_latitude(const std::array<WindowVertex, 3>& v, const RasterState& state, Visit&& visit) {
    TriangleEdges edges(v, state.horizontal_edges);
    const double d = state.edge_latitude;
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
                    if (distance <= d && !state.shared_edges[i]) open |= 1u << s;  // near an edge of the outline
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
    glm::dvec2 depth_slope{0.0};
    if (state.samples.count > 1) {
        std::array<glm::dvec2, 3> d = plane.slopes({EdgeFunction(v[1], v[2], state.horizontal_edges),
                                                    EdgeFunction(v[2], v[0], state.horizontal_edges),
                                                    EdgeFunction(v[0], v[1], state.horizontal_edges)});
        depth_slope = d[0] * v[0].z + d[1] * v[1].z + d[2] * v[2].z;
    }
    auto emit = [&](int x, int y, const std::array<std::int64_t, 3>& e, unsigned coverage, CoverageTie tie,
                    bool across_shared_edge = false) {
        std::array<double, 3> b = plane.at(x + 0.5, y + 0.5, e),
                              shaded = plane.shading_at(x + 0.5, y + 0.5, e);
        Fragment f = interpolate(v, b, state.varying_count);
        if (shaded != b) f.varyings = interpolate(v, shaded, state.varying_count).varyings;
        f.x = x;
        f.y = y;
        f.front_facing = front;
        f.coverage = coverage;
        f.coverage_tie = tie;
        f.across_shared_edge = across_shared_edge;
        f.depth_slope = depth_slope;
        shader(f);
    };
    if (state.edge_latitude > 0.0) return scan_with_latitude(v, state, emit);
    if (state.triangle_ties) {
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

// The clipped polygon as a fan around its first vertex, each triangle set up on its own as
// llvmpipe receives them from the draw module.
void fill_polygon(const ClipPolygon& polygon, const RasterState& state, const FragmentShader& shader) {
    for (int i = 0; i < polygon.count; ++i)
        if (!(polygon.vertices[i].clip.w > 0.0)) return;  // only a degenerate polygon gets here
    WindowVertex first = to_window(polygon.vertices[0], state);
    for (int i = 1; i + 1 < polygon.count; ++i)
        fill_window_triangle(
            {first, to_window(polygon.vertices[i], state), to_window(polygon.vertices[i + 1], state)}, state,
            shader);
}

struct LineEnd {
    double x = 0.0, y = 0.0, z = 0.0, inv_w = 1.0;  // window space, unsnapped
    const Varyings* varyings = nullptr;
};

LineEnd line_end(const RasterVertex& v, const RasterState& state) {
    double inv_w = 1.0 / v.clip.w;
    return {(v.clip.x * inv_w + 1.0) * 0.5 * state.width, (v.clip.y * inv_w + 1.0) * 0.5 * state.height,
            (v.clip.z * inv_w + 1.0) * 0.5, inv_w, &v.varyings};
}

// Where a line's fragment sits along it. GL's t projects the pixel centre onto the segment, and so
// does llvmpipe for its rectangular lines (multisampled); for the others it takes the major axis
// alone (the "wide-lines formula" of lp_setup_line.c). Neither clamps at the ends, which decides
// depth ties where a normal line leaves the surface: so this does not either. A rectangular line's
// planes are set up for pixel centres on integer coordinates (lp_setup_line.c subtracts the
// half-pixel offset), but the multisampled rasterizer puts pixel corners there: llvmpipe reads them
// half a pixel up and to the right of where GL would, and so does this (measured: with the shift
// the per-sample depth test matches llvmpipe's on random lines, without it it does not).
Fragment line_fragment(const LineEnd& a, const LineEnd& b, int x, int y, bool x_major, bool rectangular,
                       int varying_count) {
    const double read_at = rectangular ? 1.0 : 0.5;  // the pixel's centre, or its upper right corner
    glm::dvec2 along{b.x - a.x, b.y - a.y}, centre{x + read_at - a.x, y + read_at - a.y};
    double t = rectangular ? glm::dot(centre, along) / glm::dot(along, along)
               : x_major   ? centre.x / along.x
                           : centre.y / along.y;
    Fragment f;
    f.x = x;
    f.y = y;
    f.depth = std::clamp(a.z + t * (b.z - a.z), 0.0, 1.0);  // GL clamps to the depth range
    if (rectangular) f.depth_slope = along * ((b.z - a.z) / glm::dot(along, along));
    double pa = (1.0 - t) * a.inv_w, pb = t * b.inv_w;
    double inv_sum = 1.0 / (pa + pb);
    for (int k = 0; k < varying_count; ++k)
        f.varyings[k] = (pa * (*a.varyings)[k] + pb * (*b.varyings)[k]) * inv_sum;
    return f;
}

// llvmpipe's approximation of GL's diamond-exit rule (lp_setup_line.c, width 1, not
// rectangular): a parallelogram one pixel across the minor axis, each end first moved by half a
// pixel along the line where a diamond test says that endpoint's pixel should (not) be drawn.
// It works in the driver's window coordinates, y down on a window-system framebuffer such as
// OSMesa's, so that is where this computes too; `bottom_edge_rule` is gallium's flag of that name.
struct LineCorners {
    std::array<std::int64_t, 4> x{}, y{};  // subpixel units, y down
};

double from_centre(double v) {
    return v - std::floor(v) - 0.5;
}  // in [−½, ½)
double fraction(double v) {
    return v - std::floor(v);
}
bool non_negative(double v) {
    return v >= 0.0;
}  // llvmpipe's sign()

// Whether the segment leaves the diamond around its first endpoint (start) or its second (end):
// d the endpoint's offsets from its pixel centre, (dx, dy) = first − second endpoint. Kept as
// llvmpipe writes them, the x-major and y-major tests differ in their ties.
bool x_major_draws_start(glm::dvec2 d, double y, double dx, double dy) {
    if (std::abs(d.x) + std::abs(d.y) < 0.5) return true;
    if (non_negative(d.x) == non_negative(-dx)) return false;
    if (non_negative(-d.y) != non_negative(dy)) return true;
    double intersect = fraction(y) + d.x * dy / dx;
    return intersect < 1.0 && intersect > 0.0;
}
bool x_major_draws_end(glm::dvec2 d, double y, double dx, double dy) {
    if (std::abs(d.x) + std::abs(d.y) < 0.5) return false;
    if (non_negative(d.x) != non_negative(-dx)) return false;
    if (non_negative(-d.y) == non_negative(dy)) return true;
    double intersect = fraction(y) + d.x * dy / dx;
    return intersect < 1.0 && intersect > 0.0;
}
bool y_major_draws_start(glm::dvec2 d, double x, double dx, double dy) {
    if (std::abs(d.x) + std::abs(d.y) < 0.5) return true;
    if (non_negative(-d.y) == non_negative(dy)) return false;
    if (non_negative(d.x) != non_negative(-dx)) return true;
    double intersect = fraction(x) + d.y * dx / dy;
    return intersect < 1.0 && intersect > 0.0;
}
bool y_major_draws_end(glm::dvec2 d, double x, double dx, double dy) {
    if (std::abs(d.x) + std::abs(d.y) < 0.5) return false;
    if (non_negative(-d.y) != non_negative(dy)) return false;
    if (non_negative(d.x) == non_negative(-dx)) return true;
    double intersect = fraction(x) + d.y * dx / dy;
    return intersect < 1.0 && intersect >= 0.0;
}

LineCorners x_major_corners(glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 d1, glm::dvec2 d2) {
    double dx = p1.x - p2.x, dy = p1.y - p2.y, slope = dy / dx;
    if (d2.y == -0.5 && dy < 0.0) d2.y = 0.5;
    bool start = x_major_draws_start(d1, p1.y, dx, dy), end = x_major_draws_end(d2, p2.y, dx, dy);
    glm::dvec2 move1{0.0}, move2{0.0};  // of the first and second end, once ordered as llvmpipe does
    if (dx < 0.0) {                     // p1 left of p2: order them right to left, as llvmpipe does
        std::swap(p1, p2);
        if ((d1.x <= 0.0) != start) move2.x = -d1.x - 0.5;
        if ((d2.x > 0.0) != end) move1.x = -d2.x - 0.5;
    } else {
        if ((d1.x > 0.0) != start) move1.x = -d1.x + 0.5;
        if ((d2.x <= 0.0) != end) move2.x = -d2.x + 0.5;
    }
    move1.y = move1.x * slope;
    move2.y = move2.x * slope;
    glm::dvec2 a = p1 + move1, b = p2 + move2;
    std::int64_t ax = snap(a.x), bx = snap(b.x), ay = snap(a.y), by = snap(b.y);
    return {{ax, bx, bx, ax}, {ay - kHalfPixel, by - kHalfPixel, by + kHalfPixel, ay + kHalfPixel}};
}

LineCorners y_major_corners(glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 d1, glm::dvec2 d2,
                            bool bottom_edge_rule) {
    double dx = p1.x - p2.x, dy = p1.y - p2.y, slope = dx / dy;
    if (d2.x == -0.5 && dx < 0.0) d2.x = 0.5;
    bool start = y_major_draws_start(d1, p1.x, dx, dy), end = y_major_draws_end(d2, p2.x, dx, dy);
    glm::dvec2 move1{0.0}, move2{0.0};
    if (dy > 0.0) {  // p1 below p2 (y down): order them bottom to top
        std::swap(p1, p2);
        bool will_start = bottom_edge_rule ? d1.y >= 0.0 : d1.y > 0.0;
        bool will_end = bottom_edge_rule ? d2.y < 0.0 : d2.y <= 0.0;
        if (will_start != start) move2.y = -d1.y + 0.5;
        if (will_end != end) move1.y = -d2.y + 0.5;
    } else {
        bool will_start = bottom_edge_rule ? d1.y < 0.0 : d1.y <= 0.0;
        bool will_end = bottom_edge_rule ? d2.y >= 0.0 : d2.y > 0.0;
        if (will_start != start) move1.y = -d1.y - 0.5;
        if (will_end != end) move2.y = -d2.y - 0.5;
    }
    move1.x = move1.y * slope;
    move2.x = move2.y * slope;
    glm::dvec2 a = p1 + move1, b = p2 + move2;
    std::int64_t ax = snap(a.x), bx = snap(b.x), ay = snap(a.y), by = snap(b.y);
    return {{ax - kHalfPixel, bx - kHalfPixel, bx + kHalfPixel, ax + kHalfPixel}, {ay, by, by, ay}};
}

// A line's parallelogram or rectangle as two triangles, corners 0-1-2 and 0-2-3 in either winding,
// each filled by the triangles' rule; calls visit(x, y, coverage) per pixel with a covered sample.
template <class Visit>
void cover_quad(const std::array<WindowVertex, 4>& corner, const RasterState& state, Visit&& visit) {
    for (std::array<WindowVertex, 3> half :
         {std::array{corner[0], corner[1], corner[2]}, std::array{corner[0], corner[2], corner[3]}}) {
        std::int64_t area = doubled_area(half);
        if (area == 0) continue;
        if (area < 0) std::swap(half[1], half[2]);
        scan_ccw_triangle(half, state,
                          [&](int x, int y, const std::array<std::int64_t, 3>&, unsigned coverage) {
                              visit(x, y, coverage);
                          });
    }
}

// Calls visit(x, y, coverage) for each pixel the segment a–b covers (one sample: coverage 1).
template <class Visit>
void cover_window_line(const LineEnd& a, const LineEnd& b, const RasterState& state, Visit&& visit) {
    // Into the driver's y-down coordinates, and the corners back: rows are mirrored, columns not.
    glm::dvec2 p1{a.x, state.height - a.y}, p2{b.x, state.height - b.y};
    if (p1 == p2) return;  // a zero-length segment leaves no diamond
    glm::dvec2 d1{from_centre(p1.x), from_centre(p1.y)}, d2{from_centre(p2.x), from_centre(p2.y)};
    bool x_major = std::abs(p1.x - p2.x) >= std::abs(p1.y - p2.y);
    LineCorners c =
        x_major ? x_major_corners(p1, p2, d1, d2)
                : y_major_corners(p1, p2, d1, d2, state.horizontal_edges == HorizontalEdgeRule::bottom);
    std::array<WindowVertex, 4> corner;
    for (int i = 0; i < 4; ++i) {
        corner[i].x = c.x[i];
        corner[i].y = static_cast<std::int64_t>(state.height) * kSubpixelOne - c.y[i];
    }
    cover_quad(corner, state, visit);
}

// GL's multisampled line, as llvmpipe sets up its rectangular lines (lp_setup_line.c): a rectangle
// one pixel wide from end to end, its corners each end snapped, ∓ half the width across the line
// snapped on its own. In GL's window coordinates, as llvmpipe draws into the multisample FBO (an
// FBO is not drawn y-flipped). Calls visit(x, y, coverage) as cover_window_line does.
template <class Visit>
void cover_rectangular_line(const LineEnd& a, const LineEnd& b, const RasterState& state, Visit&& visit) {
    double dx = a.x - b.x, dy = a.y - b.y, length_squared = dx * dx + dy * dy;
    if (length_squared == 0.0) return;
    double scale = 0.5 / std::sqrt(length_squared);
    std::int64_t tx = snap(-dy * scale), ty = snap(dx * scale);
    std::int64_t ax = snap(a.x), ay = snap(a.y), bx = snap(b.x), by = snap(b.y);
    std::array<WindowVertex, 4> corner;
    corner[0].x = ax - tx, corner[0].y = ay - ty;
    corner[1].x = bx - tx, corner[1].y = by - ty;
    corner[2].x = bx + tx, corner[2].y = by + ty;
    corner[3].x = ax + tx, corner[3].y = ay + ty;
    // llvmpipe bounds a line by the pixels whose lower left corner lies in [min, max) of its corners,
    // a box meant for pixel centres (single-sampled, its coordinates are shifted half a pixel), and
    // rasterizes it in the 64×64 tiles that box meets (lp_setup_bin_triangle; its multisampled
    // rasterizer has no smaller blocks). Multisampled, the box can miss the pixels left of or below
    // the first corner: their samples are lost where they lie in another tile, and a line whose box
    // is empty or off the framebuffer (shorter than about a pixel, or a clipped line's last bit by
    // the right or top side) is dropped. Measured (tests/gpu/rasterizer_calibration_test.cpp), and
    // followed.
    constexpr int kTile = 64;
    auto ceil_pixel = [](std::int64_t v) { return (v + kSubpixelOne - 1) >> kSubpixelBits; };
    auto [min_x, max_x] = std::minmax({corner[0].x, corner[1].x, corner[2].x, corner[3].x});
    auto [min_y, max_y] = std::minmax({corner[0].y, corner[1].y, corner[2].y, corner[3].y});
    std::int64_t box_x0 = std::max<std::int64_t>(ceil_pixel(min_x), 0),
                 box_x1 = std::min<std::int64_t>(ceil_pixel(max_x) - 1, state.width - 1),
                 box_y0 = std::max<std::int64_t>(ceil_pixel(min_y), 0),
                 box_y1 = std::min<std::int64_t>(ceil_pixel(max_y) - 1, state.height - 1);
    if (box_x0 > box_x1 || box_y0 > box_y1) return;
    const std::int64_t tile_x0 = box_x0 / kTile, tile_x1 = box_x1 / kTile, tile_y0 = box_y0 / kTile,
                       tile_y1 = box_y1 / kTile;
    cover_quad(corner, state, [&](int x, int y, unsigned coverage) {
        if (x / kTile >= tile_x0 && x / kTile <= tile_x1 && y / kTile >= tile_y0 && y / kTile <= tile_y1)
            visit(x, y, coverage);
    });
}

bool x_major(const LineEnd& a, const LineEnd& b) {
    return std::abs(a.x - b.x) >= std::abs(a.y - b.y);
}

void draw_window_line(const LineEnd& a, const LineEnd& b, const RasterState& state,
                      const FragmentShader& shader) {
    bool major_x = x_major(a, b), rectangular = state.samples.count > 1;
    auto emit = [&](int x, int y, unsigned coverage, CoverageTie tie) {
        Fragment f = line_fragment(a, b, x, y, major_x, rectangular, state.varying_count);
        f.coverage = coverage;
        f.coverage_tie = tie;
        shader(f);
    };
    auto cover = [&](const LineEnd& from, const LineEnd& to, auto&& visit) {
        if (rectangular)
            cover_rectangular_line(from, to, state, visit);
        else
            cover_window_line(from, to, state, visit);
    };
    if (!state.line_ties) {
        cover(a, b, [&](int x, int y, unsigned coverage) { emit(x, y, coverage, CoverageTie::none); });
        return;
    }
    // Each sample's placements that cover it: bit 0 here, bits 1 to 8 the moved placements; a pixel's
    // samples are then emitted in up to three fragments, one per CoverageTie.
    std::vector<std::pair<std::int64_t, unsigned>> covered;  // (pixel · samples + sample, placement)
    const int count = state.samples.count;
    auto record = [&](unsigned placement) {
        return [&covered, &state, count, placement](int x, int y, unsigned coverage) {
            std::int64_t pixel = static_cast<std::int64_t>(y) * state.width + x;
            for (int s = 0; s < count; ++s)
                if (coverage & (1u << s)) covered.emplace_back(pixel * count + s, placement);
        };
    };
    cover(a, b, record(1u));
    // The float ties: both ends moved diagonally. The conformant latitude: to every neighbouring
    // pixel, straight or diagonal (§14.5.1: a fragment may be one unit off in x or in y).
    constexpr double kMoves[8][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    const bool latitude = state.line_latitude > 0.0;
    const int moves = latitude ? 8 : 4;
    const double distance = latitude ? state.line_latitude : kLineTieDistance;
    for (int m = 0; m < moves; ++m) {
        LineEnd moved_a = a, moved_b = b;
        for (LineEnd* end : {&moved_a, &moved_b}) {
            end->x += kMoves[m][0] * distance;
            end->y += kMoves[m][1] * distance;
        }
        cover(moved_a, moved_b, record(2u << m));
    }
    const unsigned every_placement = (2u << moves) - 1u;
    // A line shorter than a pixel may draw nothing by the diamond rule and one fragment elsewhere
    // (§14.5.1: one fragment more or less): the pixels within one of each end are free too.
    if (latitude)
        for (const LineEnd* end : {&a, &b})
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int x = static_cast<int>(std::floor(end->x)) + dx, y = static_cast<int>(std::floor(end->y)) + dy;
                    if (x >= 0 && y >= 0 && x < state.width && y < state.height)
                        record(2u << moves)(x, y, (1u << count) - 1u);
                }
    std::sort(covered.begin(), covered.end());
    for (std::size_t i = 0; i < covered.size();) {
        std::int64_t pixel = covered[i].first / count;
        std::array<unsigned, 3> by_tie{};  // coverage of the samples with CoverageTie none, drawn, undrawn
        for (; i < covered.size() && covered[i].first / count == pixel;) {
            std::int64_t sample = covered[i].first;
            unsigned placements = 0;
            for (; i < covered.size() && covered[i].first == sample; ++i) placements |= covered[i].second;
            int tie = (placements & every_placement) == every_placement ? 0 : placements & 1u ? 1 : 2;
            by_tie[tie] |= 1u << (sample % count);
        }
        int x = static_cast<int>(pixel % state.width), y = static_cast<int>(pixel / state.width);
        constexpr CoverageTie kTies[3] = {CoverageTie::none, CoverageTie::drawn, CoverageTie::undrawn};
        for (int tie = 0; tie < 3; ++tie)
            if (by_tie[tie] != 0) emit(x, y, by_tie[tie], kTies[tie]);
    }
}

}  // namespace

double conformant_edge_latitude(int subpixel_bits) {
    double half_step = std::ldexp(0.5, -subpixel_bits);
    return std::sqrt(2.0) * (half_step + kTriangleTieDistance);
}

SampleLayout sample_layout(const std::vector<glm::dvec2>& positions) {
    if (positions.empty() || positions.size() > static_cast<std::size_t>(kMaxSamples))
        throw std::invalid_argument("a sample layout has 1 to " + std::to_string(kMaxSamples) +
                                    " samples, not " + std::to_string(positions.size()));
    SampleLayout layout;
    layout.count = static_cast<int>(positions.size());
    for (std::size_t s = 0; s < positions.size(); ++s) {
        glm::dvec2 p = positions[s];
        if (!(p.x >= 0.0 && p.x < 1.0 && p.y >= 0.0 && p.y < 1.0))
            throw std::invalid_argument("a sample position must lie in [0, 1)²");
        layout.at[s] = {snap(p.x), snap(p.y)};
    }
    return layout;
}

double Fragment::sample_depth(const SampleLayout& layout, int s) const {
    if (layout.count == 1) return depth;  // the centre's, as it always was
    constexpr double kPerSubpixel = 1.0 / static_cast<double>(kSubpixelOne);
    double at = depth + depth_slope.x * (static_cast<double>(layout.at[s].x - kHalfPixel) * kPerSubpixel) +
                depth_slope.y * (static_cast<double>(layout.at[s].y - kHalfPixel) * kPerSubpixel);
    return std::clamp(at, 0.0, 1.0);  // GL clamps to the depth range
}

void rasterize_triangle(const std::array<RasterVertex, 3>& triangle, const RasterState& state,
                        const FragmentShader& shader) {
    if (state.width <= 0 || state.height <= 0) return;
    ClipPolygon polygon;
    for (const RasterVertex& v : triangle) polygon.vertices[polygon.count++] = v;
    if (!std::all_of(triangle.begin(), triangle.end(), inside_all_planes))
        for (int plane = 0; plane < kClipPlaneCount && polygon.count >= 3; ++plane)
            polygon = clip_against_plane(polygon, plane, state.varying_count);
    if (polygon.count < 3) return;
    if (polygon.count == 3 && std::all_of(triangle.begin(), triangle.end(), inside_all_planes))
        return fill_polygon(polygon, state, shader);
    RasterState clipped = state;  // new edges, shared with nothing known
    clipped.shared_edges = {};
    fill_polygon(polygon, clipped, shader);
}

void rasterize_line(const std::array<RasterVertex, 2>& line, const RasterState& state,
                    const FragmentShader& shader) {
    if (state.width <= 0 || state.height <= 0) return;
    double t0 = 0.0, t1 = 1.0;  // Liang–Barsky against the view volume, like triangles
    for (int plane = 0; plane < kClipPlaneCount; ++plane) {
        double d0 = plane_distance(plane, line[0].clip), d1 = plane_distance(plane, line[1].clip);
        if (d0 < 0.0 && d1 < 0.0) return;
        if (d0 < 0.0) t0 = std::max(t0, d0 / (d0 - d1));
        if (d1 < 0.0) t1 = std::min(t1, d0 / (d0 - d1));
    }
    if (t0 >= t1) return;
    RasterVertex a = t0 > 0.0 ? lerp(line[0], line[1], t0, state.varying_count) : line[0];
    RasterVertex b = t1 < 1.0 ? lerp(line[0], line[1], t1, state.varying_count) : line[1];
    if (!(a.clip.w > 0.0 && b.clip.w > 0.0)) return;
    draw_window_line(line_end(a, state), line_end(b, state), state, shader);
}

}  // namespace phonglab
