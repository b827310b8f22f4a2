// Lines recorded as the reference draws them: their ideal fragments in image coordinates, each
// position's reach counted per pixel, and the positions where a line cannot be told apart unmarked.
#include "line_recorder.h"

#include <algorithm>
#include <cstdlib>
#include <optional>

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

int colour_distance(const std::uint8_t* p, const std::array<std::uint8_t, 4>& colour) {
    int largest = 0;
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int{p[c]} - int{colour[c]}));
    return largest;
}

}  // namespace

LineRecorder::LineRecorder(int width, int height)
    : width_(width), height_(height), reach_(static_cast<std::size_t>(width) * height, 0) {}

void LineRecorder::add(const Ends& ends, const std::vector<IdealFragment>& fragments,
                       const std::array<std::uint8_t, 4>& colour, const SurelyInFront& surely_in_front) {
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

std::vector<LineRecord> LineRecorder::finish(const Image& image, const std::vector<Image>& alternatives) && {
    auto told_apart = [&](const LineRecord& line, int x, int y) {
        if (reach_[static_cast<std::size_t>(y) * width_ + x] > 1) return false;
        int d = colour_distance(image.pixel(x, y), line.colour);
        if (d != 0 && d < kLineColourSeparation) return false;
        for (const Image& layer : alternatives) {
            d = colour_distance(layer.pixel(x, y), line.colour);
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
