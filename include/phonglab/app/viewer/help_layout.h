// Where the help's text goes in a window: where the scene is not (scene_mask.h), as large as fits in
// whole font units, so that it stays readable down to 320×240. The status block and the key list go
// into the window's corners, each clear of the object, the light markers and a line from the other
// block, each in the corner it had in the last layout while that is clear. What
// gives way, in turn: the text's size, the key list (two blocks, then the brief keys), the key list
// altogether, then the status's last lines (the selected light and its angles stay longest). Only
// where not even the status's first line is clear of the scene does it go over it, at the top left.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/scene_mask.h"

namespace phonglab::app {

enum class Corner { top_left, top_right, bottom_left, bottom_right };

struct TextBlock {
    std::string text;  // lines joined by '\n'
    glm::vec2 origin;  // top left, framebuffer pixels from the window's top left
    float scale;       // pixels per font unit
    Corner corner = Corner::top_left;
};

// A text's width and height at scale 1 (stb_easy_font's units for the viewer's overlay).
using MeasureText = std::function<glm::vec2(const std::string& text)>;

inline constexpr float kHelpMargin = 6.0f;  // pixels between the text and the window's edges

// Pixels at least between two blocks' letters at `scale`: a line of text, so that no line of one
// reads on into the other.
float help_block_gap(float scale, const MeasureText& measure);

// The blocks to draw for `help` in a framebuffer of `size`, at most `max_scale` (at least 1),
// clear of what `scene` marks. Each block tries first the corner it had in `previous` (the last
// layout), so that blocks stay put while a light moves and jump only where their corner is taken.
std::vector<TextBlock> help_layout(const HelpText& help, glm::ivec2 size, float max_scale,
                                   const MeasureText& measure, const SceneMask& scene = {},
                                   const std::vector<TextBlock>& previous = {});

}  // namespace phonglab::app
