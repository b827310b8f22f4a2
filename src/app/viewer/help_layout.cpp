#include "phonglab/app/viewer/help_layout.h"

#include <algorithm>
#include <cmath>

namespace phonglab::app {
namespace {

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
    return text;
}

std::vector<std::string> then(std::vector<std::string> a, const std::vector<std::string>& b) {
    if (b.empty()) return a;
    a.push_back("");
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// A candidate: one or two blocks of lines, each to go into a corner of its own.
using Candidate = std::vector<std::vector<std::string>>;

struct Placing {
    glm::vec2 size;
    float scale;
    const MeasureText& measure;
    const SceneMask& scene;
    const std::vector<TextBlock>& previous;
};

bool overlaps(const TextBlock& a, glm::vec2 a_size, glm::vec2 low, glm::vec2 high) {
    return a.origin.x < high.x && low.x < a.origin.x + a_size.x && a.origin.y < high.y &&
           low.y < a.origin.y + a_size.y;
}

glm::vec2 corner_origin(Corner corner, glm::vec2 far) {
    switch (corner) {
        case Corner::top_left: return glm::vec2(kHelpMargin);
        case Corner::top_right: return {far.x, kHelpMargin};
        case Corner::bottom_left: return {kHelpMargin, far.y};
        case Corner::bottom_right: return far;
    }
    return glm::vec2(kHelpMargin);
}

// The corners in the order block `index` tries them: the one it had in the last layout first.
std::vector<Corner> corner_order(std::size_t index, const std::vector<TextBlock>& previous) {
    std::vector<Corner> order = {Corner::top_left, Corner::top_right, Corner::bottom_left, Corner::bottom_right};
    if (index < previous.size()) {  // std::find: the web build's libc++ has no ranges::find
        auto kept = std::find(order.begin(), order.end(), previous[index].corner);
        std::rotate(order.begin(), kept, kept + 1);
    }
    return order;
}

// The blocks of a candidate, each in the first corner where it fits clear of the scene and at least
// a line from the blocks before it (the outline reaches a pixel or two past the letters: kept clear
// too); else none.
std::vector<TextBlock> placed(const Candidate& candidate, const Placing& p) {
    std::vector<TextBlock> blocks;
    std::vector<glm::vec2> sizes;
    const float pad = std::ceil(p.scale / 2.0f) + 1.0f;
    const float gap = help_block_gap(p.scale, p.measure);
    for (const std::vector<std::string>& lines : candidate) {
        glm::vec2 extent = p.scale * p.measure(joined(lines));
        glm::vec2 far = p.size - kHelpMargin - extent;
        if (far.x < kHelpMargin || far.y < kHelpMargin) return {};  // larger than the window
        bool done = false;
        for (Corner corner : corner_order(blocks.size(), p.previous)) {
            glm::vec2 origin = corner_origin(corner, far);
            glm::vec2 low = origin - pad, high = origin + extent + pad;
            if (!p.scene.clear(low, high)) continue;
            bool overlapping = false;  // a loop: the web build's libc++ has no views::iota
            for (std::size_t i = 0; i < blocks.size() && !overlapping; ++i)
                overlapping = overlaps(blocks[i], sizes[i], low - gap, high + gap);
            if (overlapping) continue;
            blocks.push_back({joined(lines), origin, p.scale, corner});
            sizes.push_back(extent);
            done = true;
            break;
        }
        if (!done) return {};
    }
    return blocks;
}

// In the order they are tried, in groups: the first group that fits at some size wins, at the
// largest size where one of its candidates fits. Every key; some brief keys; the status alone; the
// status's first lines (the most lines first, help_layout).
std::vector<std::vector<Candidate>> candidate_groups(const HelpText& help) {
    std::vector<std::vector<Candidate>> groups = {{{then(help.status, help.keys)},
                                                   {help.status, help.keys},
                                                   {then(help.status, help.short_keys)},
                                                   {help.status, help.short_keys}},
                                                  {}};
    for (std::size_t keep = help.short_keys.size(); keep-- > 1;) {
        std::vector<std::string> keys(help.short_keys.begin(),
                                      help.short_keys.begin() + static_cast<std::ptrdiff_t>(keep));
        keys.push_back("(more keys in a larger window)");
        groups[1].push_back({then(help.status, keys)});
    }
    groups.push_back({{help.status}});
    groups.emplace_back();
    for (std::size_t keep = help.status.size() - 1; keep >= 1 && keep < help.status.size(); --keep)
        groups.back().push_back({std::vector<std::string>(
            help.status.begin(), help.status.begin() + static_cast<std::ptrdiff_t>(keep))});
    return groups;
}

}  // namespace

float help_block_gap(float scale, const MeasureText& measure) { return scale * measure("X").y; }

std::vector<TextBlock> help_layout(const HelpText& help, glm::ivec2 size, float max_scale,
                                   const MeasureText& measure, const SceneMask& scene,
                                   const std::vector<TextBlock>& previous) {
    if (help.status.empty()) return {};
    const float largest = std::max(1.0f, std::floor(max_scale));
    std::vector<std::vector<Candidate>> groups = candidate_groups(help);
    for (std::size_t g = 0; g + 1 < groups.size(); ++g)
        for (float scale = largest; scale >= 1.0f; scale -= 1.0f)
            for (const Candidate& c : groups[g])
                if (std::vector<TextBlock> blocks = placed(c, {glm::vec2(size), scale, measure, scene, previous});
                    !blocks.empty())
                    return blocks;
    // The status's first lines: as many as fit at any size, then as large as they fit.
    for (const Candidate& c : groups.back())
        for (float scale = largest; scale >= 1.0f; scale -= 1.0f)
            if (std::vector<TextBlock> blocks = placed(c, {glm::vec2(size), scale, measure, scene, previous});
                !blocks.empty())
                return blocks;
    return {{help.status.front(), glm::vec2(kHelpMargin), 1.0f}};  // over the scene: nowhere is clear
}

}  // namespace phonglab::app
