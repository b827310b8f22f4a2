// Line setup: window-space ends, where a fragment sits along the line, llvmpipe's diamond test and
// its rectangles, and the line ties (the ends moved by kLineTieDistance, or by the conformant latitude).
#include "core/raster/setup_line.h"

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
        f.ties.coverage_tie = tie;
        shader(f);
    };
    auto cover = [&](const LineEnd& from, const LineEnd& to, auto&& visit) {
        if (rectangular)
            cover_rectangular_line(from, to, state, visit);
        else
            cover_window_line(from, to, state, visit);
    };
    if (!state.ties.line_ties) {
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
    const bool latitude = state.ties.line_latitude > 0.0;
    const int moves = latitude ? 8 : 4;
    const double distance = latitude ? state.ties.line_latitude : kLineTieDistance;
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

void draw_line(const RasterVertex& a, const RasterVertex& b, const RasterState& state, const FragmentShader& shader) {
    draw_window_line(line_end(a, state), line_end(b, state), state, shader);
}

}  // namespace phonglab::raster
