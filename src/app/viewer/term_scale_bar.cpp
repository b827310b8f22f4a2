#include "phonglab/app/viewer/term_scale_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "phonglab/core/scene/term_view.h"

namespace phonglab::app {
namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

bool apart(glm::vec2 low, glm::vec2 high, const TextBlock& block, glm::vec2 extent, float gap) {
    return high.x + gap <= block.origin.x || block.origin.x + extent.x + gap <= low.x ||
           high.y + gap <= block.origin.y || block.origin.y + extent.y + gap <= low.y;
}

}  // namespace

std::optional<ScaleBar> term_scale_bar(const Scene& scene, glm::ivec2 size, float pixels_per_point,
                                       const MeasureText& measure, const SceneMask& mask,
                                       const std::vector<TextBlock>& taken) {
    std::optional<TermGreyScale> grey = term_grey_scale(scene);
    if (!grey) return std::nullopt;
    const float scale = std::max(1.0f, std::floor(pixels_per_point));  // the labels' and the ramp's
    const int column = static_cast<int>(scale), height = 12 * column;
    const std::size_t lights = scene.lights.size();
    const std::string title = "grey: " + (lights == 1 ? std::string() : "the " + std::to_string(lights) +
                                                                            " lights' mean of ") + grey->factor;
    const std::string values[3] = {number(grey->low), number(grey->middle), number(grey->high)};
    // Top to bottom: the title, the framed ramp, the values; the frame is a pixel round the ramp.
    const float line = scale * measure("0").y, ramp_width = static_cast<float>(kScaleBarLevels * column);
    const glm::vec2 extent(std::max(ramp_width + 2.0f, scale * measure(title).x),
                           line + static_cast<float>(height) + 2.0f + 3.0f * scale + line);
    const glm::vec2 far = glm::vec2(size) - kHelpMargin - extent;
    const float pad = std::ceil(scale / 2.0f) + 1.0f;  // the letters' outline, as help_layout keeps it
    for (glm::vec2 origin :
         {glm::vec2(kHelpMargin, far.y), far, glm::vec2(far.x, kHelpMargin), glm::vec2(kHelpMargin)}) {
        if (far.x < kHelpMargin || far.y < kHelpMargin) break;  // larger than the window
        glm::vec2 low = origin - pad, high = origin + extent + pad;
        if (!mask.clear(low, high)) continue;
        bool clear = true;
        for (const TextBlock& block : taken)
            clear = clear && apart(low, high, block, block.scale * measure(block.text),
                                   help_block_gap(block.scale, measure));
        if (!clear) continue;
        ScaleBar bar{glm::ivec2(origin + glm::vec2(1.0f, line + 1.0f)), column, height, {}};
        const float under = origin.y + line + static_cast<float>(height) + 2.0f + 3.0f * scale;
        const float left = static_cast<float>(bar.ramp_origin.x), right = left + ramp_width;
        bar.labels.push_back({title, origin, scale});
        bar.labels.push_back({values[0], {left, under}, scale});
        bar.labels.push_back({values[1], {(left + right - scale * measure(values[1]).x) / 2.0f, under}, scale});
        bar.labels.push_back({values[2], {right - scale * measure(values[2]).x, under}, scale});
        return bar;
    }
    return std::nullopt;
}

}  // namespace phonglab::app
