// Lines recorded as the reference draws them: their ideal fragments in image coordinates, each
// position's reach counted per pixel, and the positions where a line cannot be told apart unmarked.
#include "core/render/line_recorder.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <optional>

#include <glm/vec2.hpp>

#include "core/raster/raster_clip.h"

namespace phonglab {
namespace {

// The fragments as one per major position in a run, the minor coordinate stepping by at most one
// (image coordinates: x, and the row from the top); nullopt where they are not.
std::optional<LineRecord> as_run(std::vector<std::array<int, 2>> pixels, bool x_major) {
    const int major = x_major ? 0 : 1, minor = 1 - major;
    std::sort(pixels.begin(), pixels.end(), [&](const auto& p, const auto& q) { return p[major] < q[major]; });
    LineRecord line;
    line.x_major = x_major;
    line.first = pixels.front()[major];
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        if (pixels[k][major] != line.first + static_cast<int>(k)) return std::nullopt;
        if (k > 0 && std::abs(pixels[k][minor] - pixels[k - 1][minor]) > 1) return std::nullopt;
        line.minor.push_back(pixels[k][minor]);
    }
    return line;
}

// The L1 distance from the pixel centre c to the segment a–b: least at an end or where the segment
// crosses the centre's row or column.
double l1_distance(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    auto l1 = [&](glm::dvec2 p) { return std::abs(p.x - c.x) + std::abs(p.y - c.y); };
    double best = std::min(l1(a), l1(b));
    for (int axis = 0; axis < 2; ++axis)
        if (a[axis] != b[axis] && (c[axis] - a[axis]) * (c[axis] - b[axis]) <= 0.0)
            best = std::min(best, l1(a + (b - a) * ((c[axis] - a[axis]) / (b[axis] - a[axis]))));
    return best;
}

// The major positions (GL window coordinates) of the first and last fragment GL's diamond-exit rule
// gives the window segment a–b: those pixels whose diamond (|dx| + |dy| < ½ from the centre) the
// segment meets, its end b outside it, both ends first moved by −(ε, ε²) as the rule says, which
// decides a segment along a diamond's boundary. Walks the major axis, three pixels across at each.
std::optional<std::array<int, 2>> diamond_exit_span(glm::dvec2 a, glm::dvec2 b, bool x_major) {
    constexpr double kEpsilon = 1e-5;  // its square well above a double's step below 16384 px
    a -= glm::dvec2{kEpsilon, kEpsilon * kEpsilon};
    b -= glm::dvec2{kEpsilon, kEpsilon * kEpsilon};
    const int major = x_major ? 0 : 1, minor = 1 - major;
    if (a[major] == b[major]) return std::nullopt;
    std::optional<std::array<int, 2>> span;
    const int from = static_cast<int>(std::floor(std::min(a[major], b[major]))) - 1;
    const int to = static_cast<int>(std::floor(std::max(a[major], b[major]))) + 1;
    for (int u = from; u <= to; ++u) {
        double t = std::clamp((u + 0.5 - a[major]) / (b[major] - a[major]), 0.0, 1.0);
        int across = static_cast<int>(std::floor(a[minor] + t * (b[minor] - a[minor])));
        for (int v = across - 1; v <= across + 1; ++v) {
            glm::dvec2 centre;
            centre[major] = u + 0.5;
            centre[minor] = v + 0.5;
            if (l1_distance(a, b, centre) >= 0.5 || std::abs(b.x - centre.x) + std::abs(b.y - centre.y) < 0.5) continue;
            span = span ? std::array{std::min((*span)[0], u), std::max((*span)[1], u)} : std::array{u, u};
        }
    }
    return span;
}

int colour_distance(const std::uint8_t* p, const std::array<std::uint8_t, 4>& colour) {
    int largest = 0;
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int{p[c]} - int{colour[c]}));
    return largest;
}

}  // namespace

LineRecorder::LineRecorder(int width, int height)
    : width_(width), height_(height), reach_(static_cast<std::size_t>(width) * height, 0) {}

// The reference's fragments are llvmpipe's approximation of the diamond-exit rule, which may put an
// end a fragment from the rule's (measured in tests/core/raster/diamond_exit_test.cpp), and a GPU
// applies the rule to its float ends: the slack of each end is how far the rule's first and last
// fragment lie from the record's, the ends as the reference has them or moved by kLineTieDistance
// diagonally. A placement the rule draws nothing for frees the whole run.
std::array<int, 2> LineRecorder::slack(const LineRecord& line, const std::array<RasterVertex, 2>& clip) const {
    const int whole = static_cast<int>(line.minor.size());
    std::optional<std::array<RasterVertex, 2>> clipped = raster::clip_line(clip, 0);
    if (!clipped || !((*clipped)[0].clip.w > 0.0 && (*clipped)[1].clip.w > 0.0)) return {whole, whole};
    auto window = [&](const RasterVertex& v) {
        return glm::dvec2{(v.clip.x / v.clip.w + 1.0) * 0.5 * width_, (v.clip.y / v.clip.w + 1.0) * 0.5 * height_};
    };
    const glm::dvec2 a = window((*clipped)[0]), b = window((*clipped)[1]);
    constexpr double kMoves[5][2] = {{0, 0}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    std::array<int, 2> slack{};
    for (const auto& move : kMoves) {
        glm::dvec2 d{move[0] * kLineTieDistance, move[1] * kLineTieDistance};
        std::optional<std::array<int, 2>> span = diamond_exit_span(a + d, b + d, line.x_major);
        if (!span) return {whole, whole};
        // Into image coordinates: a y-major line's rows counted from the top.
        std::array<int, 2> ends = line.x_major ? *span : std::array{height_ - 1 - (*span)[1], height_ - 1 - (*span)[0]};
        slack[0] = std::max(slack[0], std::abs(ends[0] - line.first));
        slack[1] = std::max(slack[1], std::abs(ends[1] - line.last()));
    }
    return slack;
}

void LineRecorder::add(const Ends& ends, const std::array<RasterVertex, 2>& clip,
                       const std::vector<IdealFragment>& fragments, const std::array<std::uint8_t, 4>& colour,
                       const SurelyInFront& surely_in_front) {
    const int index = next_index_++;
    if (fragments.empty() || !seen_.insert(ends).second) return;
    std::vector<std::array<int, 2>> pixels;
    auto [low_x, high_x] = std::minmax_element(fragments.begin(), fragments.end(), [](auto& a, auto& b) { return a.x < b.x; });
    auto [low_y, high_y] = std::minmax_element(fragments.begin(), fragments.end(), [](auto& a, auto& b) { return a.y < b.y; });
    for (const IdealFragment& f : fragments) pixels.push_back({f.x, height_ - 1 - f.y});
    bool prefer_x = high_x->x - low_x->x >= high_y->y - low_y->y;
    std::optional<LineRecord> line = as_run(pixels, prefer_x);
    if (!line) line = as_run(pixels, !prefer_x);
    if (!line) return;
    line->index = index;
    line->colour = colour;
    line->slack = slack(*line, clip);
    // Each position's depth: its ideal fragment's, the nearest end's beyond the ends.
    std::vector<double> depth(line->minor.size());
    for (const IdealFragment& f : fragments)
        depth[static_cast<std::size_t>((line->x_major ? f.x : height_ - 1 - f.y) - line->first)] = f.depth;
    const int positions = static_cast<int>(line->minor.size()) + 4;
    line->clear.assign(static_cast<std::size_t>(positions), true);
    for (int k = 0; k < positions; ++k) {
        int u = line->first - 2 + k;
        double z = depth[static_cast<std::size_t>(std::clamp(u - line->first, 0, line->last() - line->first))];
        for_each_reach_pixel(*line, u, [&](int x, int y) {
            if (x < 0 || y < 0 || x >= width_ || y >= height_) {
                line->clear[static_cast<std::size_t>(k)] = false;
                return;
            }
            std::uint8_t& reach = reach_[static_cast<std::size_t>(y) * width_ + x];
            reach = static_cast<std::uint8_t>(std::min(reach + 1, 2));
            if (!surely_in_front(x, height_ - 1 - y, z)) line->clear[static_cast<std::size_t>(k)] = false;
        });
    }
    lines_.push_back(std::move(*line));
}

std::vector<LineRecord> LineRecorder::finish(const Image& image, const std::vector<SparseLayer>& alternatives) && {
    auto told_apart = [&](const LineRecord& line, int x, int y) {
        if (reach_[static_cast<std::size_t>(y) * width_ + x] > 1) return false;
        int d = colour_distance(image.pixel(x, y), line.colour);
        if (d != 0 && d < kLineColourSeparation) return false;
        for (const SparseLayer& layer : alternatives) {
            d = colour_distance(layer_pixel(layer, image, x, y).data(), line.colour);
            if (d != 0 && d < kLineColourSeparation) return false;
        }
        return true;
    };
    for (LineRecord& line : lines_)
        for (std::size_t k = 0; k < line.clear.size(); ++k) {
            if (!line.clear[k]) continue;
            for_each_reach_pixel(line, line.first - 2 + static_cast<int>(k), [&](int x, int y) {
                if (!told_apart(line, x, y)) line.clear[k] = false;
            });
        }
    return std::move(lines_);
}

}  // namespace phonglab
