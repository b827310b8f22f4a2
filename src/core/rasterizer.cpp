// The GL-rules rasterizer: homogeneous clipping, 1/256-pixel snapping, integer edge functions with
// llvmpipe's fill convention, perspective-correct barycentrics, and diamond-exit lines.
#include "phonglab/core/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace phonglab {
namespace {

constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;
constexpr std::int64_t kHalfPixel = kSubpixelOne / 2;  // pixel centres sit at k·one + half
constexpr int kClipPlaneCount = 6;

// Signed distance to a plane of the view volume, ≥ 0 inside: near, far, right, left, top, bottom.
double plane_distance(int plane, const glm::dvec4& c) {
    switch (plane) {
        case 0: return c.w + c.z;
        case 1: return c.w - c.z;
        case 2: return c.w - c.x;
        case 3: return c.w + c.x;
        case 4: return c.w - c.y;
        default: return c.w + c.y;
    }
}

// Clip-space interpolation is exact for attributes that GL interpolates perspective-correctly.
RasterVertex lerp(const RasterVertex& a, const RasterVertex& b, double t, int varying_count) {
    RasterVertex v;
    v.clip = a.clip + t * (b.clip - a.clip);
    for (int k = 0; k < varying_count; ++k) v.varyings[k] = a.varyings[k] + t * (b.varyings[k] - a.varyings[k]);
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

// A vertex in window space: x, y on the 1/256-pixel grid, as llvmpipe's setup sees it.
struct WindowVertex {
    std::int64_t x = 0, y = 0;
    double z = 0.0;      // window-space depth
    double inv_w = 1.0;  // 1 / w_clip, for perspective-correct interpolation
    const Varyings* varyings = nullptr;
};

std::int64_t snap(double window_coordinate) {
    return static_cast<std::int64_t>(std::nearbyint(window_coordinate * static_cast<double>(kSubpixelOne)));
}

WindowVertex to_window(const RasterVertex& v, const RasterState& state) {
    double inv_w = 1.0 / v.clip.w;
    WindowVertex w;
    w.x = snap((v.clip.x * inv_w + 1.0) * 0.5 * state.width);
    w.y = snap((v.clip.y * inv_w + 1.0) * 0.5 * state.height);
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

// The pixels whose centres k·one + half lie in [lo, hi] (subpixel units), clamped to [0, size).
std::pair<int, int> pixel_span(std::int64_t lo, std::int64_t hi, int size) {
    auto floor_div = [](std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
    std::int64_t first = -floor_div(-(lo - kHalfPixel), kSubpixelOne);  // ceil
    std::int64_t last = floor_div(hi - kHalfPixel, kSubpixelOne);
    return {static_cast<int>(std::max<std::int64_t>(first, 0)),
            static_cast<int>(std::min<std::int64_t>(last, size - 1))};
}

// Depth linear in screen space, varyings perspective-correct, from screen-space barycentrics.
Fragment interpolate(const std::array<WindowVertex, 3>& v, const std::array<double, 3>& b, int varying_count) {
    Fragment f;
    f.depth = b[0] * v[0].z + b[1] * v[1].z + b[2] * v[2].z;
    std::array<double, 3> p = {b[0] * v[0].inv_w, b[1] * v[1].inv_w, b[2] * v[2].inv_w};
    double inv_sum = 1.0 / (p[0] + p[1] + p[2]);
    for (double& weight : p) weight *= inv_sum;
    for (int k = 0; k < varying_count; ++k)
        f.varyings[k] = p[0] * (*v[0].varyings)[k] + p[1] * (*v[1].varyings)[k] + p[2] * (*v[2].varyings)[k];
    return f;
}

void fill_window_triangle(std::array<WindowVertex, 3> v, const RasterState& state, const FragmentShader& shader) {
    std::int64_t area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
    if (area == 0) return;  // degenerate once snapped: GL draws nothing
    bool front = area > 0;
    if (!front && state.cull == CullFace::back) return;
    if (!front) {  // make it CCW; the barycentrics follow the swapped vertices
        std::swap(v[1], v[2]);
        area = -area;
    }
    std::array<EdgeFunction, 3> edges = {EdgeFunction(v[1], v[2], state.horizontal_edges),
                                         EdgeFunction(v[2], v[0], state.horizontal_edges),
                                         EdgeFunction(v[0], v[1], state.horizontal_edges)};
    auto [x0, x1] = pixel_span(std::min({v[0].x, v[1].x, v[2].x}), std::max({v[0].x, v[1].x, v[2].x}), state.width);
    auto [y0, y1] = pixel_span(std::min({v[0].y, v[1].y, v[2].y}), std::max({v[0].y, v[1].y, v[2].y}), state.height);
    double inv_area = 1.0 / static_cast<double>(area);
    for (int y = y0; y <= y1; ++y) {
        std::int64_t py = y * kSubpixelOne + kHalfPixel;
        for (int x = x0; x <= x1; ++x) {
            std::int64_t px = x * kSubpixelOne + kHalfPixel;
            std::array<std::int64_t, 3> e = {edges[0].at(px, py), edges[1].at(px, py), edges[2].at(px, py)};
            if (e[0] + edges[0].bias < 0 || e[1] + edges[1].bias < 0 || e[2] + edges[2].bias < 0) continue;
            std::array<double, 3> b = {static_cast<double>(e[0]) * inv_area, static_cast<double>(e[1]) * inv_area,
                                       static_cast<double>(e[2]) * inv_area};
            Fragment f = interpolate(v, b, state.varying_count);
            f.x = x;
            f.y = y;
            f.front_facing = front;
            shader(f);
        }
    }
}

// The clipped polygon as a fan around its first vertex, each triangle set up on its own as
// llvmpipe receives them from the draw module.
void fill_polygon(const ClipPolygon& polygon, const RasterState& state, const FragmentShader& shader) {
    for (int i = 0; i < polygon.count; ++i)
        if (!(polygon.vertices[i].clip.w > 0.0)) return;  // only a degenerate polygon gets here
    WindowVertex first = to_window(polygon.vertices[0], state);
    for (int i = 1; i + 1 < polygon.count; ++i)
        fill_window_triangle({first, to_window(polygon.vertices[i], state), to_window(polygon.vertices[i + 1], state)},
                             state, shader);
}

// Where, along the major axis from a pixel centre, the line leaves that pixel's diamond
// |Δmajor| + |Δminor| < ½, going forward (+) or backward (−); e is the line's minor offset from
// the centre there and m its slope (|m| ≤ 1).
double ratio_or_infinity(double numerator, double denominator) {
    return denominator > 0.0 ? numerator / denominator : std::numeric_limits<double>::infinity();
}
double diamond_exit_forward(double e, double m) {
    return std::min(ratio_or_infinity(0.5 - e, 1.0 + m), ratio_or_infinity(0.5 + e, 1.0 - m));
}
double diamond_exit_backward(double e, double m) {
    return -std::min(ratio_or_infinity(0.5 - e, 1.0 - m), ratio_or_infinity(0.5 + e, 1.0 + m));
}

struct LineEnd {
    double x = 0.0, y = 0.0, z = 0.0, inv_w = 1.0;
    const Varyings* varyings = nullptr;
};

LineEnd line_end(const RasterVertex& v, const RasterState& state) {
    WindowVertex w = to_window(v, state);
    double one = static_cast<double>(kSubpixelOne);
    return {static_cast<double>(w.x) / one, static_cast<double>(w.y) / one, w.z, w.inv_w, &v.varyings};
}

// Where a line's fragment sits along it. GL's t projects the pixel centre onto the segment;
// llvmpipe (the "wide-lines formula" of lp_setup_line.c) takes the major axis alone and does not
// clamp at the ends, which decides depth ties where a normal line leaves the surface: so this does too.
Fragment line_fragment(const LineEnd& a, const LineEnd& b, int x, int y, bool x_major, int varying_count) {
    double t = x_major ? (x + 0.5 - a.x) / (b.x - a.x) : (y + 0.5 - a.y) / (b.y - a.y);
    Fragment f;
    f.x = x;
    f.y = y;
    f.depth = std::clamp(a.z + t * (b.z - a.z), 0.0, 1.0);  // GL clamps to the depth range
    double pa = (1.0 - t) * a.inv_w, pb = t * b.inv_w;
    double inv_sum = 1.0 / (pa + pb);
    for (int k = 0; k < varying_count; ++k)
        f.varyings[k] = (pa * (*a.varyings)[k] + pb * (*b.varyings)[k]) * inv_sum;
    return f;
}

void draw_window_line(const LineEnd& a, const LineEnd& b, const RasterState& state, const FragmentShader& shader) {
    double dx = b.x - a.x, dy = b.y - a.y;
    if (dx == 0.0 && dy == 0.0) return;  // a zero-length segment leaves no diamond
    bool x_major = std::abs(dx) >= std::abs(dy);
    double major0 = x_major ? a.x : a.y, minor0 = x_major ? a.y : a.x;
    double major1 = x_major ? b.x : b.y;
    double slope = x_major ? dy / dx : dx / dy;
    int major_size = x_major ? state.width : state.height, minor_size = x_major ? state.height : state.width;
    bool forward = major1 > major0;
    int first = std::max(static_cast<int>(std::floor(std::min(major0, major1))) - 1, 0);
    int last = std::min(static_cast<int>(std::floor(std::max(major0, major1))) + 1, major_size - 1);
    for (int column = first; column <= last; ++column) {
        double centre = column + 0.5;
        double minor = minor0 + slope * (centre - major0);
        double row_floor = std::floor(minor);
        if (row_floor < 0.0 || row_floor >= minor_size) continue;
        double e = minor - (row_floor + 0.5);  // |e| ≤ ½: the only diamond of this column it crosses
        bool exits = forward ? (major0 < centre + diamond_exit_forward(e, slope) &&
                                centre + diamond_exit_forward(e, slope) <= major1)
                             : (major1 <= centre + diamond_exit_backward(e, slope) &&
                                centre + diamond_exit_backward(e, slope) < major0);
        if (!exits) continue;
        int row = static_cast<int>(row_floor);
        shader(x_major ? line_fragment(a, b, column, row, true, state.varying_count)
                       : line_fragment(a, b, row, column, false, state.varying_count));
    }
}

}  // namespace

void rasterize_triangle(const std::array<RasterVertex, 3>& triangle, const RasterState& state,
                        const FragmentShader& shader) {
    if (state.width <= 0 || state.height <= 0) return;
    ClipPolygon polygon;
    for (const RasterVertex& v : triangle) polygon.vertices[polygon.count++] = v;
    if (!std::all_of(triangle.begin(), triangle.end(), inside_all_planes))
        for (int plane = 0; plane < kClipPlaneCount && polygon.count >= 3; ++plane)
            polygon = clip_against_plane(polygon, plane, state.varying_count);
    if (polygon.count >= 3) fill_polygon(polygon, state, shader);
}

void rasterize_line(const std::array<RasterVertex, 2>& line, const RasterState& state, const FragmentShader& shader) {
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
