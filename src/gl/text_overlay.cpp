#include "phonglab/gl/text_overlay.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glad/gl.h>
#include <stb_easy_font.h>
#include <glm/vec2.hpp>

#include "shader_program.h"
#include "shaders/text_frag.h"
#include "shaders/text_vert.h"

namespace phonglab::gl {
namespace {

struct FontVertex {  // stb_easy_font's vertex layout
    float x, y, z;
    unsigned char colour[4];
};

// stb_easy_font averages ~270 bytes per character; this bound leaves room for the densest glyphs.
constexpr std::size_t kFontBytesPerChar = 1024;

void append_rect(std::vector<glm::vec2>& triangles, glm::vec2 a, glm::vec2 b) {
    for (glm::vec2 corner : {a, glm::vec2(b.x, a.y), b, a, b, glm::vec2(a.x, b.y)})
        triangles.push_back(corner);
}

// The text's quads as triangles, scaled and placed at `origin` (framebuffer pixels, y down).
std::vector<glm::vec2> text_triangles(std::string text, glm::vec2 origin, float scale) {
    std::vector<FontVertex> quads(text.size() * kFontBytesPerChar / sizeof(FontVertex));
    int quad_count = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(),
                                         static_cast<int>(quads.size() * sizeof(FontVertex)));
    std::vector<glm::vec2> triangles;
    triangles.reserve(static_cast<std::size_t>(quad_count) * 6);
    for (int q = 0; q < quad_count; ++q) {
        const FontVertex* v = &quads[static_cast<std::size_t>(q) * 4];
        append_rect(triangles, origin + scale * glm::vec2(v[0].x, v[0].y),
                    origin + scale * glm::vec2(v[2].x, v[2].y));
    }
    return triangles;
}

// stb_easy_font indexes its glyph table by (c − 32) unchecked: anything but printable ASCII and
// newlines would read outside it.
std::string printable(std::string text) {
    for (char& c : text)
        if (c != '\n' && (c < 32 || c > 126)) c = '?';
    return text;
}

}  // namespace

TextOverlay::TextOverlay(GlLoader loader) {
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(loader)) == 0)
        throw GlError(
            "cannot load OpenGL for the text overlay: the context offers no usable GL entry points");
    program_ =
        link_program("text", shader_source({}, {text_vert_source}), shader_source({}, {text_frag_source}));
    framebuffer_size_ = uniform_location(program_, "framebuffer_size");
    colour_ = uniform_location(program_, "colour");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    glBindVertexArray(0);
}

TextOverlay::~TextOverlay() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

glm::vec2 TextOverlay::measure(const std::string& text) {
    std::string safe = printable(text);  // mutable, as stb_easy_font wants it
    return {static_cast<float>(stb_easy_font_width(safe.data())),
            static_cast<float>(stb_easy_font_height(safe.data()))};
}

void TextOverlay::draw(const std::string& text, glm::vec2 origin, int width, int height, float scale) {
    std::string safe = printable(text);
    std::vector<glm::vec2> glyphs = text_triangles(safe, origin, scale);
    // The outline: every glyph rectangle grown by a pixel or two, drawn first in black, so that white
    // letters read over the white highlight and over the black background alike.
    float outline = std::max(1.0f, std::round(scale / 2.0f));
    std::vector<glm::vec2> outlines;
    outlines.reserve(glyphs.size());
    for (std::size_t i = 0; i + 5 < glyphs.size(); i += 6)
        append_rect(outlines, glyphs[i] - outline, glyphs[i + 2] + outline);

    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(program_);
    glUniform2f(framebuffer_size_, static_cast<float>(width), static_cast<float>(height));
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    auto draw_triangles = [](const std::vector<glm::vec2>& triangles) {
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(glm::vec2)),
                     triangles.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
    };
    glUniform4f(colour_, 0.0f, 0.0f, 0.0f, 1.0f);
    draw_triangles(outlines);
    glUniform4f(colour_, 1.0f, 1.0f, 1.0f, 1.0f);
    draw_triangles(glyphs);
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace phonglab::gl
