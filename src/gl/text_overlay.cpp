#include "phonglab/gl/text_overlay.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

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

// One line of a block: what stb_easy_font draws for it is what it draws for that line of the whole
// block, since a '\n' only takes it back to the block's left edge 12 units lower.
struct LineKey {
    std::string text;
    glm::vec2 origin{0.0f};  // the block's
    float scale = 1.0f;
    int row = 0;  // in the block

    bool operator==(const LineKey&) const = default;
};

std::vector<LineKey> lines_of(const std::vector<TextPlacement>& blocks) {
    std::vector<LineKey> lines;
    for (const TextPlacement& block : blocks) {
        std::string text = printable(block.text);
        int row = 0;
        for (std::size_t begin = 0; begin <= text.size(); ++row) {
            std::size_t end = std::min(text.find('\n', begin), text.size());
            if (end > begin)
                lines.push_back({text.substr(begin, end - begin), block.origin, block.scale, row});
            begin = end + 1;
        }
    }
    return lines;
}

// The line's quads as triangles, scaled and placed (framebuffer pixels, y down).
std::vector<glm::vec2> text_triangles(const LineKey& line) {
    std::string text = line.text;  // mutable, as stb_easy_font wants it
    std::vector<FontVertex> quads(text.size() * kFontBytesPerChar / sizeof(FontVertex));
    int quad_count = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(),
                                         static_cast<int>(quads.size() * sizeof(FontVertex)));
    auto place = [&line](const FontVertex& v) {
        return line.origin + line.scale * glm::vec2(v.x, v.y + 12.0f * static_cast<float>(line.row));
    };
    std::vector<glm::vec2> triangles;
    triangles.reserve(static_cast<std::size_t>(quad_count) * 6);
    for (int q = 0; q < quad_count; ++q) {
        const FontVertex* v = &quads[static_cast<std::size_t>(q) * 4];
        append_rect(triangles, place(v[0]), place(v[2]));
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

// A line as the texture holds it: its triangles, its cover and the box they lie in.
struct TextOverlay::Line {
    LineKey key;
    std::vector<glm::vec2> glyphs, outlines, cover;
    glm::vec2 low{0.0f}, high{0.0f};  // framebuffer pixels, y down

    explicit Line(LineKey line) : key(std::move(line)), glyphs(text_triangles(key)) {
        outlines = outlines_of(glyphs, key.scale);
        append_cover(cover, outlines);
        low = glm::vec2(1e30f);
        high = glm::vec2(-1e30f);
        for (glm::vec2 corner : outlines) {
            low = glm::min(low, corner);
            high = glm::max(high, corner);
        }
    }
    // Whether the line may touch a pixel of the rectangle (whole pixels, y down).
    bool meets(glm::ivec2 from, glm::ivec2 to) const {
        return low.x < float(to.x) && high.x > float(from.x) && low.y < float(to.y) && high.y > float(from.y);
    }
};

namespace {

using Rect = std::pair<glm::ivec2, glm::ivec2>;  // whole pixels, y down, from inclusive, to exclusive

Rect pixels_of(glm::vec2 low, glm::vec2 high, glm::ivec2 size) {
    return {glm::clamp(glm::ivec2(glm::floor(low)), glm::ivec2(0), size),
            glm::clamp(glm::ivec2(glm::ceil(high)), glm::ivec2(0), size)};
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

void TextOverlay::forget_letters() {
    drawn_.clear();
    lines_.clear();
}

glm::vec2 TextOverlay::measure(const std::string& text) {
    std::string safe = printable(text);  // mutable, as stb_easy_font wants it
    return {static_cast<float>(stb_easy_font_width(safe.data())),
            static_cast<float>(stb_easy_font_height(safe.data()))};
}

// The letters into the texture (the framebuffer's size, transparent where no letter is), and the
// quads that copy them; the framebuffer that was bound is bound again. Only the lines that changed
// are drawn again: each one's box, old and new, is cleared, and every line that meets it is drawn
// there again, all outlines first, then all letters. A pixel is then white where a letter covers
// it, black where only an outline does, whichever lines were drawn when: the texture holds what
// drawing everything anew would give. A help whose values change as a light is dragged draws a
// line or two again, not the whole key list.
void TextOverlay::draw_letters(const std::vector<TextPlacement>& blocks, int width, int height) {
    GLint bound = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glm::ivec2 size(width, height);
    bool anew = drawn_size_ != size;
    if (anew) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    // The new lines, each one's triangles taken from the texture's line where it is the same.
    std::vector<Line> next;
    std::vector<bool> kept(lines_.size(), false);
    std::vector<Rect> changed;
    for (LineKey& key : lines_of(blocks)) {
        auto same = std::find_if(lines_.begin(), lines_.end(), [&](const Line& l) { return l.key == key; });
        if (same != lines_.end() && !anew && !kept[std::size_t(same - lines_.begin())]) {
            kept[std::size_t(same - lines_.begin())] = true;
            next.push_back(std::move(*same));
        } else {
            next.emplace_back(std::move(key));
            changed.push_back(pixels_of(next.back().low, next.back().high, size));
        }
    }
    for (std::size_t i = 0; i < lines_.size(); ++i)
        if (!kept[i]) changed.push_back(pixels_of(lines_[i].low, lines_[i].high, size));
    if (anew) changed = {{glm::ivec2(0), size}};
    std::sort(changed.begin(), changed.end(), [](const Rect& a, const Rect& b) {
        return std::tie(a.first.y, a.first.x, a.second.y, a.second.x) <
               std::tie(b.first.y, b.first.x, b.second.y, b.second.x);
    });
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());  // a line changed in place

    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glUseProgram(letters_program_);
    glUniform2f(letters_size_, static_cast<float>(width), static_cast<float>(height));
    glBindVertexArray(glyph_vao_);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_SCISSOR_TEST);
    for (const Rect& rect : changed) {
        const glm::ivec2 from = rect.first, to = rect.second;  // not a structured binding: lambdas take these
        if (from.x >= to.x || from.y >= to.y) continue;
        glScissor(from.x, height - to.y, to.x - from.x, to.y - from.y);  // GL counts rows from the bottom
        glClear(GL_COLOR_BUFFER_BIT);
        for (const auto& [pass, shade] : {std::pair{&Line::outlines, 0.0f}, {&Line::glyphs, 1.0f}}) {
            std::vector<glm::vec2> triangles;
            for (const Line& line : next)
                if (line.meets(from, to))
                    triangles.insert(triangles.end(), (line.*pass).begin(), (line.*pass).end());
            upload(glyph_vbo_, triangles);
            glUniform4f(letters_colour_, shade, shade, shade, 1.0f);
            glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
        }
        lines_drawn_ += static_cast<std::size_t>(
            std::count_if(next.begin(), next.end(), [&](const Line& l) { return l.meets(from, to); }));
    }
    glDisable(GL_SCISSOR_TEST);
    std::vector<glm::vec2> quads;
    for (const Line& line : next) quads.insert(quads.end(), line.cover.begin(), line.cover.end());
    upload(quad_vbo_, quads);
    quad_vertices_ = static_cast<int>(quads.size());
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(bound));
    lines_ = std::move(next);
    drawn_ = blocks;
    drawn_size_ = size;
    ++letter_draws_;
}

void TextOverlay::prepare(const std::vector<TextPlacement>& blocks, int width, int height) {
    if (blocks.empty() || width <= 0 || height <= 0) return;
    if (blocks == drawn_ && drawn_size_ == glm::ivec2(width, height)) return;
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    draw_letters(blocks, width, height);
    glEnable(GL_DEPTH_TEST);
}

void TextOverlay::draw(const std::vector<TextPlacement>& blocks, int width, int height) {
    if (blocks.empty() || width <= 0 || height <= 0) return;
    prepare(blocks, width, height);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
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
