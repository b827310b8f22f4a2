// A GPU image's fragments of each recorded line held to GL's rules for line rasterizers other than
// the diamond-exit rule (OpenGL 4.6 §14.5.1): each fragment within one pixel of an ideal one, their
// number the ideal count ± 1, at most one per column of an x-major line (per row of a y-major one).
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "phonglab/core/image/line_record.h"

namespace phonglab {
namespace {

constexpr std::size_t kFailuresShown = 10;
constexpr int kUnknown = -1;

bool fragment_of(const Image& gpu, int x, int y, const std::array<std::uint8_t, 4>& colour) {
    if (x < 0 || y < 0 || x >= gpu.width || y >= gpu.height) return false;
    const std::uint8_t* p = gpu.pixel(x, y);
    for (int c = 0; c < 4; ++c)
        if (std::abs(int{p[c]} - int{colour[c]}) > kLineColourTolerance) return false;
    return true;
}

// The GPU's fragments of the line at each position first − 2 … last + 2 where it is clear, else kUnknown.
std::vector<int> occupancy(const Image& gpu, const LineRecord& line) {
    std::vector<int> count(line.clear.size(), kUnknown);
    for (std::size_t k = 0; k < line.clear.size(); ++k) {
        if (!line.clear[k]) continue;
        count[k] = 0;
        for_each_reach_pixel(line, line.first - 2 + static_cast<int>(k),
                             [&](int x, int y) { count[k] += fragment_of(gpu, x, y, line.colour); });
    }
    return count;
}

// Whether some run GL allows (starting within one of the first ideal fragment, ending within one of
// the last, numbering the ideal count ± 1, each widened by the ends' slack) occupies exactly the
// occupied clear positions.
bool fits_a_run(const LineRecord& line, const std::vector<int>& count) {
    const int ideal = static_cast<int>(line.minor.size()), s0 = line.slack[0], s1 = line.slack[1];
    for (int start = line.first - 1 - s0; start <= line.first + 1 + s0; ++start)
        for (int end = line.last() - 1 - s1; end <= line.last() + 1 + s1; ++end) {
            if (std::abs((end - start + 1) - ideal) > 1 + s0 + s1 || end < start - 1) continue;
            bool fits = true;
            for (std::size_t k = 0; k < count.size() && fits; ++k) {
                int u = line.first - 2 + static_cast<int>(k);
                if (count[k] != kUnknown) fits = (count[k] > 0) == (u >= start && u <= end);
            }
            if (fits) return true;
        }
    return false;
}

// Why no run fits, in the most specific words that hold.
std::string why_not(const LineRecord& line, const std::vector<int>& count) {
    const std::string unit = line.x_major ? "column" : "row";
    std::vector<int> occupied, clear;
    for (std::size_t k = 0; k < count.size(); ++k) {
        int u = line.first - 2 + static_cast<int>(k);
        if (count[k] != kUnknown) clear.push_back(u);
        if (count[k] > 0) occupied.push_back(u);
    }
    if (occupied.empty())
        return "missing: no fragment in any of its " + std::to_string(clear.size()) + " clear " + unit + "s";
    for (int u : {line.first - 2, line.last() + 2})
        if (std::find(occupied.begin(), occupied.end(), u) != occupied.end())
            return "too long: a fragment in " + unit + " " + std::to_string(u) + ", two beyond its ideal end";
    std::vector<int> gaps;
    for (int u : clear)
        if (u > occupied.front() && u < occupied.back() && !std::binary_search(occupied.begin(), occupied.end(), u))
            gaps.push_back(u);
    if (!gaps.empty())
        return "broken: no fragment in " + std::to_string(gaps.size()) + " clear " + unit + "s between its fragments in " +
               unit + "s " + std::to_string(occupied.front()) + " and " + std::to_string(occupied.back()) +
               " (moved, or cut), the first " + std::to_string(gaps.front());
    return "its fragments on its clear " + unit + "s run from " + std::to_string(occupied.front()) + " to " +
           std::to_string(occupied.back()) + ", the ideal ones from " + std::to_string(line.first) + " to " +
           std::to_string(line.last()) + ": shorter or longer than GL's one fragment, or an end more than one " +
           unit + " off";
}

// Empty where the line keeps GL's rules on its clear positions, else why not.
std::string judge(const LineRecord& line, const Image& gpu) {
    std::vector<int> count = occupancy(gpu, line);
    const int span = line.last() - line.first;
    const int rise = *std::max_element(line.minor.begin(), line.minor.end()) -
                     *std::min_element(line.minor.begin(), line.minor.end());
    const int most = span - rise <= 1 ? 2 : 1;  // near the diagonal the GPU may take the other major axis
    for (std::size_t k = 0; k < count.size(); ++k)
        if (count[k] > most)
            return std::to_string(count[k]) + " fragments in " + (line.x_major ? "column " : "row ") +
                   std::to_string(line.first - 2 + static_cast<int>(k)) + ", where GL allows one";
    return fits_a_run(line, count) ? std::string{} : why_not(line, count);
}

bool judged(const LineRecord& line) {
    return std::find(line.clear.begin() + 2, line.clear.end() - 2, true) != line.clear.end() - 2;
}

}  // namespace

LineCheck check_lines(const Image& gpu, const std::vector<LineRecord>& lines) {
    LineCheck check;
    for (const LineRecord& line : lines) {
        if (line.clear.size() != line.minor.size() + 4 || !judged(line)) continue;
        ++check.judged;
        std::string why = judge(line, gpu);
        if (why.empty()) continue;
        ++check.failed;
        if (check.failures.size() < kFailuresShown)
            check.failures.push_back("line " + std::to_string(line.index) + " " + line.ends() + ", " +
                                     (line.x_major ? "x" : "y") + "-major, " + std::to_string(line.minor.size()) +
                                     " ideal fragments: " + why);
    }
    return check;
}

void add_line_check(Comparison& comparison, const Image& gpu, const std::vector<LineRecord>& lines) {
    LineCheck check = check_lines(gpu, lines);
    comparison.lines_judged = check.judged;
    comparison.lines_failed = check.failed;
    comparison.line_failures = std::move(check.failures);
    comparison.lines_ok = check.failed == 0;
}

}  // namespace phonglab
