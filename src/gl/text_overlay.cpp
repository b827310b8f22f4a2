#include "phonglab/gl/text_overlay.h"

#include <algorithm>
#include <cmath>

#include <stb_easy_font.h>

#include "gl_api.h"
#include "shader_program.h"
#include "shaders/text_copy_frag.h"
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

// stb_easy_font indexes its glyph table by (c − 32) unchecked: anything but printable ASCII and
// newlines would read outside it.
std::string printable(std::string text) {
    for (char& c : text)
        if (c != '\n' && (c < 32 || c > 126)) c = '?';
    return text;
}

// The text's quads as triangles, scaled and placed at `origin` (framebuffer pixels, y down).
std::vector<glm::vec2> text_triangles(const TextPlacement& block) {
    std::string text = printable(block.text);
    std::vector<FontVertex> quads(text.size() * kFontBytesPerChar / sizeof(FontVertex));
    int quad_count = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(),
                                         static_cast<int>(quads.size() * sizeof(FontVertex)));
    std::vector<glm::vec2> triangles;
    triangles.reserve(static_cast<std::size_t>(quad_count) * 6);
    for (int q = 0; q < quad_count; ++q) {
        const FontVertex* v = &quads[static_cast<std::size_t>(q) * 4];
        append_rect(triangles, block.origin + block.scale * glm::vec2(v[0].x, v[0].y),
                    block.origin + block.scale * glm::vec2(v[2].x, v[2].y));
    }
    return triangles;
}

// The outline: every glyph rectangle grown by a pixel or two, drawn first in black, so that white
// letters read over the white highlight and over the black background alike.
float outline_of(float scale) {
    return std::max(1.0f, std::round(scale / 2.0f));
}

std::vector<glm::vec2> outlines_of(const std::vector<glm::vec2>& glyphs, float scale) {
    float outline = outline_of(scale);
    std::vector<glm::vec2> outlines;
    outlines.reserve(glyphs.size());
    for (std::size_t i = 0; i + 5 < glyphs.size(); i += 6)
        append_rect(outlines, glyphs[i] - outline, glyphs[i + 2] + outline);
    return outlines;
}

// The rectangles the copy draws: the outlines' rectangles (6 corners each, the first and the third
// opposite), merged along each line of text into runs that touch or overlap, so that the copy
// touches the pixels of the words and little else.
void append_cover(std::vector<glm::vec2>& quads, const std::vector<glm::vec2>& outlines) {
    struct Box {
        glm::vec2 low, high;
    };
    std::vector<Box> boxes;
    for (std::size_t i = 0; i + 5 < outlines.size(); i += 6)
        boxes.push_back({glm::min(outlines[i], outlines[i + 2]), glm::max(outlines[i], outlines[i + 2])});
    // stb_easy_font emits a line's glyphs left to right, and the lines top to bottom.
    for (std::size_t i = 0; i < boxes.size();) {
        Box run = boxes[i];
        std::size_t j = i + 1;
        for (; j < boxes.size() && boxes[j].low.x <= run.high.x && boxes[j].low.y < run.high.y &&
               boxes[j].high.y > run.low.y;
             ++j) {
            run.low = glm::min(run.low, boxes[j].low);
            run.high = glm::max(run.high, boxes[j].high);
        }
        append_rect(quads, run.low, run.high);
        i = j;
    }
}

void upload(unsigned vbo, const std::vector<glm::vec2>& points) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(glm::vec2)), points.data(),
                 GL_STATIC_DRAW);
}

void make_vertex_array(unsigned& vao, unsigned& vbo) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    glBindVertexArray(0);
}

}  // namespace

TextOverlay::TextOverlay(GlLoader loader) {
#if PHONGLAB_GLES
    (void)loader;  // emscripten links the OpenGL ES entry points: nothing to load
#else
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(loader)) == 0)
        throw GlError(
            "cannot load OpenGL for the text overlay: the context offers no usable GL entry points");
#endif
    build();
}

TextOverlay::TextOverlay() {
    build();
}

void TextOverlay::build() {
    std::string vertex = shader_source({}, {text_vert_source});
    letters_program_ = link_program("text", vertex, shader_source({}, {text_frag_source}));
    copy_program_ = link_program("text copy", vertex, shader_source({}, {text_copy_frag_source}));
    letters_size_ = uniform_location(letters_program_, "framebuffer_size");
    letters_colour_ = uniform_location(letters_program_, "colour");
    copy_size_ = uniform_location(copy_program_, "framebuffer_size");
    copy_letters_ = uniform_location(copy_program_, "letters");
    make_vertex_array(glyph_vao_, glyph_vbo_);
    make_vertex_array(quad_vao_, quad_vbo_);
    glGenTextures(1, &texture_);
    glGenFramebuffers(1, &framebuffer_);
}

TextOverlay::~TextOverlay() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
    glDeleteBuffers(1, &quad_vbo_);
    glDeleteVertexArrays(1, &quad_vao_);
    glDeleteBuffers(1, &glyph_vbo_);
    glDeleteVertexArrays(1, &glyph_vao_);
    glDeleteProgram(copy_program_);
    glDeleteProgram(letters_program_);
}

glm::vec2 TextOverlay::measure(const std::string& text) {
    std::string safe = printable(text);  // mutable, as stb_easy_font wants it
    return {static_cast<float>(stb_easy_font_width(safe.data())),
            static_cast<float>(stb_easy_font_height(safe.data()))};
}

// The letters into the texture (the framebuffer's size, transparent where no letter is), and the
// quads that copy them; the framebuffer that was bound is bound again.
void TextOverlay::draw_letters(const std::vector<TextPlacement>& blocks, int width, int height) {
    GLint bound = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    glBindTexture(GL_TEXTURE_2D, texture_);
    if (drawn_size_ != glm::ivec2(width, height)) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(letters_program_);
    glUniform2f(letters_size_, static_cast<float>(width), static_cast<float>(height));
    glBindVertexArray(glyph_vao_);
    std::vector<glm::vec2> quads;
    for (const TextPlacement& block : blocks) {
        std::vector<glm::vec2> glyphs = text_triangles(block);
        for (const auto& [triangles, shade] :
             {std::pair{outlines_of(glyphs, block.scale), 0.0f}, {glyphs, 1.0f}}) {
            upload(glyph_vbo_, triangles);
            glUniform4f(letters_colour_, shade, shade, shade, 1.0f);
            glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
        }
        append_cover(quads, outlines_of(glyphs, block.scale));
    }
    upload(quad_vbo_, quads);
    quad_vertices_ = static_cast<int>(quads.size());
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(bound));
    drawn_ = blocks;
    drawn_size_ = {width, height};
    ++letter_draws_;
}

void TextOverlay::draw(const std::vector<TextPlacement>& blocks, int width, int height) {
    if (blocks.empty() || width <= 0 || height <= 0) return;
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    if (blocks != drawn_ || drawn_size_ != glm::ivec2(width, height)) draw_letters(blocks, width, height);
    glUseProgram(copy_program_);
    glUniform2f(copy_size_, static_cast<float>(width), static_cast<float>(height));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glUniform1i(copy_letters_, 0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(quad_vao_);
    glDrawArrays(GL_TRIANGLES, 0, quad_vertices_);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace phonglab::gl
