// Text drawn over the scene (the viewer's help and values) with stb_easy_font's quads, in GL 3.3 core.
#pragma once

#include <string>

#include <glm/vec2.hpp>

#include "phonglab/gl/renderer.h"

namespace phonglab::gl {

class TextOverlay {
public:
    // Loads GL through `loader` and compiles the text program; needs a current 3.3 core context.
    explicit TextOverlay(GlLoader loader);
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    // Draws ASCII `text` ('\n' breaks lines) in white with a black outline, its top left at `origin`
    // (pixels from the framebuffer's top left), `scale` pixels per font unit, into a width×height
    // framebuffer. No box and no blending: every pixel outside the letters and their outline keeps
    // the colour the scene gave it. Covered pixels get alpha 1.
    void draw(const std::string& text, glm::vec2 origin, int width, int height, float scale);

    // The text's width and height at scale 1, in font units (a letter is 7 high, a line 12).
    static glm::vec2 measure(const std::string& text);

private:
    unsigned program_ = 0, vao_ = 0, vbo_ = 0;
    int framebuffer_size_ = -1, colour_ = -1;
};

}  // namespace phonglab::gl
