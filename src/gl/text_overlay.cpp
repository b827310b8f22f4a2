#include "phonglab/gl/text_overlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>

#include <stb_easy_font.h>

#include "gl_api.h"
#include "shader_program.h"
#include "shaders/text_copy_frag.h"
#include "shaders/text_vert.h"

namespace phonglab::gl {
namespace {

struct FontVertex {  // stb_easy_font's vertex layout
    float x, y, z;
    unsigned char colour[4];
};

// stb_easy_font averages ~270 bytes per character; this bound leaves room for the densest glyphs.
constexpr std::size_t kFontBytesPerChar = 1024;

// Runs of letters closer than this (font units) share one quad of the copy: llvmpipe spends as much
// on setting up a quad as on a few hundred of its pixels. At 800×800 the help's 701 quads over 44 000
// pixels cost 1.25 × a still frame, its 208 quads over 59 000 pixels 1.18 × (viewer_frames_bench.cpp).
constexpr float kRunGap = 4.0f;

struct Box {
    glm::vec2 low, high;  // framebuffer pixels, y down
};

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

// The line's glyph rectangles (stb_easy_font's quads), scaled and placed.
std::vector<Box> glyph_boxes(const LineKey& line) {
    std::string text = line.text;  // mutable, as stb_easy_font wants it
    std::vector<FontVertex> quads(text.size() * kFontBytesPerChar / sizeof(FontVertex));
    int quad_count = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(),
                                         static_cast<int>(quads.size() * sizeof(FontVertex)));
    auto place = [&line](const FontVertex& v) {
        return line.origin + line.scale * glm::vec2(v.x, v.y + 12.0f * static_cast<float>(line.row));
    };
    std::vector<Box> boxes;
    for (int q = 0; q < quad_count; ++q) {
        const FontVertex* v = &quads[static_cast<std::size_t>(q) * 4];
        glm::vec2 a = place(v[0]), b = place(v[2]);
        boxes.push_back({glm::min(a, b), glm::max(a, b)});
    }
    return boxes;
}

// The outline: every glyph rectangle grown by a pixel or two, drawn first in black, so that white
// letters read over the white highlight and over the black background alike.
std::vector<Box> outlines_of(const std::vector<Box>& glyphs, float scale) {
    float outline = std::max(1.0f, std::round(scale / 2.0f));
    std::vector<Box> outlines;
    for (const Box& glyph : glyphs) outlines.push_back({glyph.low - outline, glyph.high + outline});
    return outlines;
}

void append_rect(std::vector<glm::vec2>& triangles, glm::vec2 a, glm::vec2 b) {
    for (glm::vec2 corner : {a, glm::vec2(b.x, a.y), b, a, b, glm::vec2(a.x, b.y)})
        triangles.push_back(corner);
}

// The rectangles the copy draws, as triangles: the outlines merged along the line into runs that
// overlap in height and lie within kRunGap of each other, so that the copy touches the pixels of
// the words and little else, in few quads.
std::vector<glm::vec2> cover_of(const std::vector<Box>& outlines, float scale) {
    std::vector<glm::vec2> quads;
    // stb_easy_font emits a line's glyphs left to right.
    for (std::size_t i = 0; i < outlines.size();) {
        Box run = outlines[i];
        std::size_t j = i + 1;
        for (; j < outlines.size() && outlines[j].low.x <= run.high.x + kRunGap * scale &&
               outlines[j].low.y < run.high.y && outlines[j].high.y > run.low.y;
             ++j) {
            run.low = glm::min(run.low, outlines[j].low);
            run.high = glm::max(run.high, outlines[j].high);
        }
        append_rect(quads, run.low, run.high);
        i = j;
    }
    return quads;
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

struct PixelRect {
    glm::ivec2 from, to;  // whole pixels, y down, `from` inclusive, `to` exclusive

    bool empty() const { return from.x >= to.x || from.y >= to.y; }
    auto key() const { return std::tie(from.y, from.x, to.y, to.x); }
    bool operator<(const PixelRect& other) const { return key() < other.key(); }
    bool operator==(const PixelRect& other) const { return key() == other.key(); }
};

// The pixels whose centres lie in the box (its low edges in, its high edges out), within `size`.
PixelRect pixels_of(const Box& box, glm::ivec2 size) {
    auto first_centre = [](glm::vec2 edge) { return glm::ivec2(glm::ceil(edge - 0.5f)); };
    return {glm::clamp(first_centre(box.low), glm::ivec2(0), size),
            glm::clamp(first_centre(box.high), glm::ivec2(0), size)};
}

PixelRect intersection(const PixelRect& a, const PixelRect& b) {
    return {glm::max(a.from, b.from), glm::min(a.to, b.to)};
}

// Sets the rectangle's pixels of an RGBA image of `size` (bottom row first) to `rgba`.
void fill(std::vector<std::uint8_t>& image, glm::ivec2 size, const PixelRect& rect,
          std::array<std::uint8_t, 4> rgba) {
    for (int y = rect.from.y; y < rect.to.y; ++y) {
        std::uint8_t* row = image.data() + static_cast<std::size_t>(size.y - 1 - y) * size.x * 4;
        for (int x = rect.from.x; x < rect.to.x; ++x) std::copy(rgba.begin(), rgba.end(), row + 4 * x);
    }
}

}  // namespace

// A line as the texture holds it: its rectangles, its cover and the pixels they lie in.
struct TextOverlay::Line {
    LineKey key;
    std::vector<Box> glyphs, outlines;
    std::vector<glm::vec2> cover;  // triangles
    PixelRect pixels{};

    Line(LineKey line, glm::ivec2 size) : key(std::move(line)), glyphs(glyph_boxes(key)) {
        outlines = outlines_of(glyphs, key.scale);
        cover = cover_of(outlines, key.scale);
        Box all{glm::vec2(1e30f), glm::vec2(-1e30f)};
        for (const Box& outline : outlines)
            all = {glm::min(all.low, outline.low), glm::max(all.high, outline.high)};
        pixels = outlines.empty() ? PixelRect{} : pixels_of(all, size);
    }
};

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
    copy_program_ = link_program("text copy", shader_source({}, {text_vert_source}),
                                 shader_source({}, {text_copy_frag_source}));
    copy_size_ = uniform_location(copy_program_, "framebuffer_size");
    copy_letters_ = uniform_location(copy_program_, "letters");
    make_vertex_array(quad_vao_, quad_vbo_);
    glGenTextures(1, &texture_);
}

TextOverlay::~TextOverlay() {
    glDeleteTextures(1, &texture_);
    glDeleteBuffers(1, &quad_vbo_);
    glDeleteVertexArrays(1, &quad_vao_);
    glDeleteProgram(copy_program_);
}

glm::vec2 TextOverlay::measure(const std::string& text) {
    std::string safe = printable(text);  // mutable, as stb_easy_font wants it
    return {static_cast<float>(stb_easy_font_width(safe.data())),
            static_cast<float>(stb_easy_font_height(safe.data()))};
}

// The letters, drawn on the CPU into `letters_` (the framebuffer's size, bottom row first as GL
// keeps a texture, transparent where no letter is) and sent to the texture, and the quads that copy
// them. Only the lines that changed are drawn again: each one's pixels, old and new, are cleared, and
// every line that meets them is drawn there again, all outlines first, then all letters. A pixel is
// then white where a letter covers it, black where only an outline does, whichever lines were drawn
// when: the texture holds what drawing everything anew would give. A help whose values change as a
// light is dragged sends a line or two, not the whole key list. (Drawn by the GL into the texture,
// a line's few hundred small quads cost more than the frame's copy of all the letters.)
void TextOverlay::draw_letters(const std::vector<TextPlacement>& blocks, int width, int height) {
    const glm::ivec2 size(width, height);
    const bool anew = drawn_size_ != size;
    std::vector<Line> next;
    std::vector<bool> kept(lines_.size(), false);
    std::vector<PixelRect> changed;
    for (LineKey& key : lines_of(blocks)) {
        auto same = std::find_if(lines_.begin(), lines_.end(), [&](const Line& l) { return l.key == key; });
        std::size_t at = static_cast<std::size_t>(same - lines_.begin());
        if (!anew && same != lines_.end() && !kept[at]) {
            kept[at] = true;
            next.push_back(std::move(*same));
        } else {
            next.emplace_back(std::move(key), size);
            changed.push_back(next.back().pixels);
        }
    }
    for (std::size_t i = 0; i < lines_.size(); ++i)
        if (!kept[i]) changed.push_back(lines_[i].pixels);
    if (anew) {
        letters_.assign(static_cast<std::size_t>(width) * height * 4, 0);
        changed = {{glm::ivec2(0), size}};
    }
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());  // a line changed in place

    glBindTexture(GL_TEXTURE_2D, texture_);
    if (anew) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, width);
    for (const PixelRect& rect : changed) {
        if (rect.empty()) continue;
        fill(letters_, size, rect, {0, 0, 0, 0});
        for (const auto& [boxes, shade] :
             {std::pair{&Line::outlines, std::uint8_t{0}}, {&Line::glyphs, std::uint8_t{255}}})
            for (const Line& line : next) {
                if (intersection(line.pixels, rect).empty()) continue;
                for (const Box& box : line.*boxes)
                    fill(letters_, size, intersection(pixels_of(box, size), rect),
                         {shade, shade, shade, 255});
            }
        lines_drawn_ += static_cast<std::size_t>(std::count_if(
            next.begin(), next.end(), [&](const Line& l) { return !intersection(l.pixels, rect).empty(); }));
        int bottom_row = height - rect.to.y;  // GL counts a texture's rows from the bottom
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, rect.from.x);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, bottom_row);
        glTexSubImage2D(GL_TEXTURE_2D, 0, rect.from.x, bottom_row, rect.to.x - rect.from.x,
                        rect.to.y - rect.from.y, GL_RGBA, GL_UNSIGNED_BYTE, letters_.data());
    }
    for (GLenum parameter : {GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS})
        glPixelStorei(parameter, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    std::vector<glm::vec2> quads;
    for (const Line& line : next) quads.insert(quads.end(), line.cover.begin(), line.cover.end());
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(quads.size() * sizeof(glm::vec2)), quads.data(),
                 GL_STATIC_DRAW);
    quad_vertices_ = static_cast<int>(quads.size());
    lines_ = std::move(next);
    drawn_ = blocks;
    drawn_size_ = size;
    ++letter_draws_;
}

void TextOverlay::draw(const std::vector<TextPlacement>& blocks, int width, int height) {
    if (blocks.empty() || width <= 0 || height <= 0) return;
    if (blocks != drawn_ || drawn_size_ != glm::ivec2(width, height)) draw_letters(blocks, width, height);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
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
