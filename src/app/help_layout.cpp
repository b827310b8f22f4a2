#include "phonglab/app/help_layout.h"

#include <algorithm>
#include <cmath>

namespace phonglab::app {
namespace {

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
    return text;
}

struct Candidate {
    std::vector<std::string> left, right;  // right empty: one column
};

// The blocks of a candidate at `scale` if they fit in `size`, else nothing.
std::vector<TextBlock> placed(const Candidate& c, glm::vec2 size, float scale, const MeasureText& measure) {
    glm::vec2 left = scale * measure(joined(c.left));
    glm::vec2 right = c.right.empty() ? glm::vec2(0.0f) : scale * measure(joined(c.right));
    float width = left.x + (c.right.empty() ? 0.0f : kHelpMargin + right.x) + 2.0f * kHelpMargin;
    float height = std::max(left.y, right.y) + 2.0f * kHelpMargin;
    if (width > size.x || height > size.y) return {};
    std::vector<TextBlock> blocks{{joined(c.left), glm::vec2(kHelpMargin), scale}};
    if (!c.right.empty())  // at the right edge, away from the middle where the object usually is
        blocks.push_back({joined(c.right), glm::vec2(size.x - kHelpMargin - right.x, kHelpMargin), scale});
    return blocks;
}

std::vector<std::string> then(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.push_back("");
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

}  // namespace

std::vector<TextBlock> help_layout(const HelpText& help, glm::ivec2 size, float max_scale,
                                   const MeasureText& measure) {
    glm::vec2 area(size);
    const Candidate candidates[] = {
        {then(help.status, help.keys), {}},
        {help.status, help.keys},
        {then(help.status, help.short_keys), {}},
        {help.status, help.short_keys},
    };
    for (float scale = std::max(1.0f, std::floor(max_scale)); scale >= 1.0f; scale -= 1.0f)
        for (const Candidate& c : candidates)
            if (std::vector<TextBlock> blocks = placed(c, area, scale, measure); !blocks.empty())
                return blocks;
    // Too small for every key even briefly: the status and as many key lines as fit, at scale 1.
    std::vector<std::string> keys = help.short_keys;
    while (!keys.empty()) {
        keys.pop_back();
        std::vector<std::string> lines = then(help.status, keys);
        lines.push_back("(more keys in a larger window)");
        if (std::vector<TextBlock> blocks = placed({lines, {}}, area, 1.0f, measure); !blocks.empty())
            return blocks;
    }
    return {{joined(help.status), glm::vec2(kHelpMargin), 1.0f}};  // the status even where it is cut
}

}  // namespace phonglab::app
