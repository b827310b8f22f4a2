// The CPU rasterizer against llvmpipe itself, primitive by primitive: random triangles (clipped,
// culled or not, some with corners on pixel centres and edges, where the fill rule decides) and
// random lines must cover exactly the same pixels. The reference follows llvmpipe's rules as
// measured on Mesa 22.3; this is the test that says so, and that fails first if a Mesa changes them.
#include <catch2/catch.hpp>

#include <array>
#include <random>
#include <string>
#include <vector>

#include <glad/gl.h>

#include "gpu_test_support.h"
#include "phonglab/core/rasterizer.h"

namespace phonglab {
namespace {

constexpr int kWidth = 64, kHeight = 32;  // powers of two: lattice points are exact in NDC, in float and double alike

GLuint compile(GLenum stage, const char* source) {
    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    REQUIRE(ok == GL_TRUE);
    return shader;
}

// gl_Position straight from the attribute; every fragment white.
struct ClipSpaceProgram {
    GLuint program = 0, vao = 0, vbo = 0;
    ClipSpaceProgram() {
        GLuint vs = compile(GL_VERTEX_SHADER,
                            "#version 330 core\nlayout(location = 0) in vec4 clip;\nvoid main() { gl_Position = clip; }\n");
        GLuint fs = compile(GL_FRAGMENT_SHADER,
                            "#version 330 core\nout vec4 colour;\nvoid main() { colour = vec4(1.0); }\n");
        program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        glDeleteShader(vs);
        glDeleteShader(fs);
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
    }
    ~ClipSpaceProgram() {
        glDeleteBuffers(1, &vbo);
        glDeleteVertexArrays(1, &vao);
        glDeleteProgram(program);
        glBindVertexArray(0);
        glUseProgram(0);
    }

    // The covered pixels, GL window coordinates (bottom row first), one byte each.
    std::vector<std::uint8_t> draw(GLenum mode, const std::vector<glm::vec4>& clip, bool cull) {
        glViewport(0, 0, kWidth, kHeight);
        glDisable(GL_DEPTH_TEST);
        if (cull) glEnable(GL_CULL_FACE);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glUseProgram(program);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(clip.size() * sizeof(glm::vec4)), clip.data(), GL_STREAM_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
        glDrawArrays(mode, 0, static_cast<GLsizei>(clip.size()));
        glDisable(GL_CULL_FACE);
        std::vector<std::uint8_t> rgba(kWidth * kHeight * 4), covered(kWidth * kHeight);
        glFinish();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        for (std::size_t i = 0; i < covered.size(); ++i) covered[i] = rgba[4 * i] > 127;
        return covered;
    }
};

std::vector<std::uint8_t> reference_coverage(GLenum mode, const std::vector<glm::vec4>& clip, bool cull) {
    std::vector<std::uint8_t> covered(kWidth * kHeight);
    RasterState state{kWidth, kHeight, cull ? CullFace::back : CullFace::none, kLlvmpipeHorizontalEdgeRule, 0};
    auto mark = [&](const Fragment& f) { covered[static_cast<std::size_t>(f.y) * kWidth + f.x] = 1; };
    auto vertex = [&](std::size_t i) {
        RasterVertex v;
        v.clip = glm::dvec4(clip[i]);  // the floats the GPU gets
        return v;
    };
    if (mode == GL_TRIANGLES)
        rasterize_triangle({vertex(0), vertex(1), vertex(2)}, state, mark);
    else
        rasterize_line({vertex(0), vertex(1)}, state, mark);
    return covered;
}

// A window-space point turned into clip space with a random w: perspective division gives it back.
glm::vec4 clip_of(double x, double y, double z_ndc, double w) {
    return glm::vec4(static_cast<float>((2.0 * x / kWidth - 1.0) * w), static_cast<float>((2.0 * y / kHeight - 1.0) * w),
                     static_cast<float>(z_ndc * w), static_cast<float>(w));
}

// count primitives of `corners` vertices: a third of them on the half-pixel lattice, w = 1 (where the
// fill rule and the diamond test decide), the others anywhere, some beyond the view volume.
std::vector<std::vector<glm::vec4>> random_primitives(int count, int corners, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> x(-16.0, kWidth + 16.0), y(-16.0, kHeight + 16.0), z(-1.3, 1.3),
        w(0.3, 3.0), size(0.3, 30.0);
    std::uniform_int_distribution<int> half_x(-4, 2 * kWidth + 4), half_y(-4, 2 * kHeight + 4);
    std::vector<std::vector<glm::vec4>> primitives;
    for (int p = 0; p < count; ++p) {
        std::vector<glm::vec4> clip;
        double cx = x(random), cy = y(random), s = size(random);
        for (int k = 0; k < corners; ++k) {
            if (p % 3 == 0)
                clip.push_back(clip_of(half_x(random) * 0.5, half_y(random) * 0.5, 0.0, 1.0));
            else
                clip.push_back(clip_of(cx + s * (x(random) / kWidth - 0.5), cy + s * (y(random) / kHeight - 0.5), z(random),
                                       w(random)));
        }
        primitives.push_back(clip);
    }
    return primitives;
}

void check_against_llvmpipe(GLenum mode, int corners, std::uint32_t seed) {
    test::headless().render(default_scene(), kWidth, kHeight);  // the context current at this size
    ClipSpaceProgram gpu;
    int compared = 0, covering = 0;
    for (const std::vector<glm::vec4>& clip : random_primitives(600, corners, seed)) {
        for (bool cull : {false, true}) {
            if (cull && mode != GL_TRIANGLES) continue;
            std::vector<std::uint8_t> expected = reference_coverage(mode, clip, cull), got = gpu.draw(mode, clip, cull);
            ++compared;
            if (std::find(got.begin(), got.end(), 1) != got.end()) ++covering;
            if (got == expected) continue;
            std::string where;
            for (int i = 0; i < kWidth * kHeight; ++i)
                if (got[i] != expected[i])
                    where += " (" + std::to_string(i % kWidth) + ", " + std::to_string(i / kWidth) + ")" +
                             (got[i] ? " llvmpipe" : " reference");
            std::string corners_text;
            for (const glm::vec4& c : clip)
                corners_text += " [" + std::to_string(c.x) + " " + std::to_string(c.y) + " " + std::to_string(c.z) + " " +
                                std::to_string(c.w) + "]";
            FAIL_CHECK("primitive" << corners_text << (cull ? " culled" : "") << " differs at" << where << "\n"
                                   << test::rasterizer_caveat(test::headless().gl_renderer()));
        }
    }
    CAPTURE(compared, covering);
    CHECK(covering > compared / 3);  // most of them drew something
}

}  // namespace

TEST_CASE("calibration: random triangles cover the pixels llvmpipe covers", "[gpu][calibration]") {
    check_against_llvmpipe(GL_TRIANGLES, 3, 20261212);
}

TEST_CASE("calibration: random lines cover the pixels llvmpipe covers", "[gpu][calibration]") {
    check_against_llvmpipe(GL_LINES, 2, 1212);
}

}  // namespace phonglab
