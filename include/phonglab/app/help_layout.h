// Where the help's text goes in a window: as large as fits, in whole font units, so that it stays
// readable down to 320×240. The status block is always shown whole; the key list is what gives way
// (two columns, then the brief keys, then as many lines of them as fit).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/controller.h"

namespace phonglab::app {

struct TextBlock {
    std::string text;  // lines joined by '\n'
    glm::vec2 origin;  // top left, framebuffer pixels from the window's top left
    float scale;       // pixels per font unit
};

// A text's width and height at scale 1 (stb_easy_font's units for the viewer's overlay).
using MeasureText = std::function<glm::vec2(const std::string& text)>;

inline constexpr float kHelpMargin = 6.0f;  // pixels between the text and the window's edges

// The blocks to draw for `help` in a framebuffer of `size`, at most `max_scale` (at least 1).
std::vector<TextBlock> help_layout(const HelpText& help, glm::ivec2 size, float max_scale,
                                   const MeasureText& measure);

}  // namespace phonglab::app
