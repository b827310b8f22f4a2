// Text drawn over the scene (the viewer's help and values) with stb_easy_font's glyph rectangles, in
// GL 3.3 core. The letters are drawn on the CPU into a texture, and again only where the text, where
// it goes or the framebuffer's size changes (a changed line is drawn and sent again with the lines it
// meets, not the whole text); every frame copies that texture's letters over the scene with a quad
// per run of words, so that the help costs about as much as the pixels it covers, not thousands of
// small quads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/gl/renderer.h"

namespace phonglab::gl {

// A block of ASCII text ('\n' breaks lines), its top left at `origin` (pixels from the framebuffer's
// top left), `scale` pixels per font unit.
struct TextPlacement {
    std::string text;
    glm::vec2 origin{0.0f};
    float scale = 1.0f;

    bool operator==(const TextPlacement&) const = default;
};

class TextOverlay {
public:
    // Loads GL through `loader` and compiles the text's program; needs a current 3.3 core context.
    explicit TextOverlay(GlLoader loader);
    // The same in a context whose GL is already loaded (a gl::Renderer was made in it).
    TextOverlay();
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    // Draws the blocks in white with a black outline into the bound width×height framebuffer. No box
    // and no blending: every pixel outside the letters and their outline keeps the colour the scene
    // gave it. Covered pixels get alpha 1. Nothing to draw costs nothing.
    void draw(const std::vector<TextPlacement>& blocks, int width, int height);

    // The text's width and height at scale 1, in font units (a letter is 7 high, a line 12).
    static glm::vec2 measure(const std::string& text);

    // How many times letters were drawn into the texture (a frame that changes no text draws none),
    // and how many lines those draws drew in all (a changed line, and the lines its pixels meet).
    std::size_t letter_draws() const { return letter_draws_; }
    std::size_t lines_drawn() const { return lines_drawn_; }

private:
    void build();
    void draw_letters(const std::vector<TextPlacement>& blocks, int width, int height);

    unsigned copy_program_ = 0, quad_vao_ = 0, quad_vbo_ = 0, texture_ = 0;
    int copy_size_ = -1, copy_letters_ = -1;
    struct Line;                         // text_overlay.cpp
    std::vector<TextPlacement> drawn_;   // what the texture holds, block by block
    std::vector<Line> lines_;            // and line by line
    std::vector<std::uint8_t> letters_;  // and pixel by pixel, bottom row first
    glm::ivec2 drawn_size_{0};
    int quad_vertices_ = 0;
    std::size_t letter_draws_ = 0, lines_drawn_ = 0;
};

}  // namespace phonglab::gl
