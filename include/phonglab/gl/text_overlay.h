// Text drawn over the scene (the viewer's help and values) with stb_easy_font's quads, in GL 3.3 core.
#pragma once

#include <string>

#include "phonglab/gl/renderer.h"

namespace phonglab::gl {

class TextOverlay {
public:
    // Loads GL through `loader` and compiles the text program; needs a current 3.3 core context.
    explicit TextOverlay(GlLoader loader);
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    // Draws ASCII `text` ('\n' breaks lines) in white at the top-left of a width×height framebuffer,
    // `scale` pixels per font unit, over a translucent dark box. Covered pixels get alpha 1.
    void draw(const std::string& text, int width, int height, float scale);

private:
    unsigned program_ = 0, vao_ = 0, vbo_ = 0;
    int framebuffer_size_ = -1, colour_ = -1;
};

}  // namespace phonglab::gl
