// The CPU rasterizer against llvmpipe itself, primitive by primitive: random triangles (clipped,
// culled or not, some with corners on pixel centres and edges, where the fill rule decides) and
// random lines must cover exactly the same pixels. The reference follows llvmpipe's rules as
// measured on Mesa 22.3; this is the test that says so, and that fails first if a Mesa changes them.
#include "catch_compat.h"

#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <glad/gl.h>

#include "gpu_test_support.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/model/lines.h"
#include "core/raster/rasterizer.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "gl/multisample_target.h"

namespace phonglab {
namespace {

constexpr int kWidth = 64,
              kHeight = 32;  // powers of two: lattice points are exact in NDC, in float and double alike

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
        GLuint vs = compile(
            GL_VERTEX_SHADER,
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

    // The covered pixels, GL window coordinates (bottom row first), one byte each; with samples > 1
    // drawn into a multisample framebuffer as gl::Renderer draws, and each byte the pixel's count of
    // covered samples, read from the resolved white-on-black (samples' mean).
    std::vector<std::uint8_t> draw(GLenum mode, const std::vector<glm::vec4>& clip, bool cull,
                                   int width = kWidth, int height = kHeight, int samples = 1) {
        std::optional<gl::MultisampleTarget> multisample;
        if (samples > 1) multisample.emplace().bind(width, height, samples);
        glViewport(0, 0, width, height);
        glDisable(GL_DEPTH_TEST);
        if (cull) glEnable(GL_CULL_FACE);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glUseProgram(program);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(clip.size() * sizeof(glm::vec4)), clip.data(),
                     GL_STREAM_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
        glDrawArrays(mode, 0, static_cast<GLsizei>(clip.size()));
        glDisable(GL_CULL_FACE);
        if (multisample) multisample->resolve();
        std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4),
            covered(static_cast<std::size_t>(width) * height);
        glFinish();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        for (std::size_t i = 0; i < covered.size(); ++i)
            covered[i] = samples > 1 ? static_cast<std::uint8_t>(std::lround(rgba[4 * i] * samples / 255.0))
                                     : rgba[4 * i] > 127;
        return covered;
    }
};

// As the GPU's draw(): 1 per covered pixel, or with a multisampled layout its covered samples.
std::vector<std::uint8_t> reference_coverage(GLenum mode, const std::vector<glm::vec4>& clip, bool cull,
                                             const SampleLayout& samples = {}) {
    std::vector<std::uint8_t> covered(kWidth * kHeight);
    RasterState state{kWidth, kHeight, cull ? CullFace::back : CullFace::none, kLlvmpipeHorizontalEdgeRule,
                      0};
    state.samples = samples;
    auto mark = [&](const Fragment& f) {
        covered[static_cast<std::size_t>(f.y) * kWidth + f.x] +=
            static_cast<std::uint8_t>(std::popcount(f.coverage));
    };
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
    return glm::vec4(static_cast<float>((2.0 * x / kWidth - 1.0) * w),
                     static_cast<float>((2.0 * y / kHeight - 1.0) * w), static_cast<float>(z_ndc * w),
                     static_cast<float>(w));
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
                clip.push_back(clip_of(cx + s * (x(random) / kWidth - 0.5),
                                       cy + s * (y(random) / kHeight - 0.5), z(random), w(random)));
        }
        primitives.push_back(clip);
    }
    return primitives;
}

// With `samples` > 1, at the context's sample positions for that count (as the reference's table has
// them: sample_pattern_test.cpp checks the two agree), each pixel's count of covered samples.
void check_against_llvmpipe(GLenum mode, int corners, std::uint32_t seed, int samples = 1, int count = 600) {
    test::headless().render(default_scene(), kWidth, kHeight);  // the context current at this size
    ClipSpaceProgram gpu;
    SampleLayout layout;
    if (samples > 1) {
        std::optional<SamplePattern> pattern = reference_sample_pattern(samples);
        REQUIRE(pattern);
        layout = sample_layout(pattern->positions);
    }
    int compared = 0, covering = 0, partly = 0;
    for (const std::vector<glm::vec4>& clip : random_primitives(count, corners, seed)) {
        for (bool cull : {false, true}) {
            if (cull && mode != GL_TRIANGLES) continue;
            std::vector<std::uint8_t> expected = reference_coverage(mode, clip, cull, layout),
                                      got = gpu.draw(mode, clip, cull, kWidth, kHeight, samples);
            ++compared;
            if (std::find_if(got.begin(), got.end(), [](std::uint8_t c) { return c > 0; }) != got.end())
                ++covering;
            partly +=
                std::count_if(got.begin(), got.end(), [&](std::uint8_t c) { return c > 0 && c < samples; });
            if (got == expected) continue;
            std::string where;
            for (int i = 0; i < kWidth * kHeight; ++i)
                if (got[i] != expected[i])
                    where += " (" + std::to_string(i % kWidth) + ", " + std::to_string(i / kWidth) + ")" +
                             (samples > 1 ? " llvmpipe " + std::to_string(got[i]) + " reference " +
                                                std::to_string(expected[i])
                              : got[i] ? " llvmpipe"
                                       : " reference");
            std::string corners_text;
            for (const glm::vec4& c : clip)
                corners_text += " [" + std::to_string(c.x) + " " + std::to_string(c.y) + " " +
                                std::to_string(c.z) + " " + std::to_string(c.w) + "]";
            FAIL_CHECK("primitive" << corners_text << (cull ? " culled" : "") << " differs at" << where
                                   << "\n"
                                   << test::rasterizer_caveat(test::headless().gl_renderer()));
        }
    }
    CAPTURE(compared, covering, partly);
    CHECK(covering > compared / 3);             // most of them drew something
    if (samples > 1) CHECK(partly > compared);  // and the edges' pixels are partly covered
}

}  // namespace

TEST_CASE("calibration: random triangles cover the pixels llvmpipe covers", "[gpu][calibration]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("the calibration"));
    check_against_llvmpipe(GL_TRIANGLES, 3, 20261212);
}

TEST_CASE("calibration: random lines cover the pixels llvmpipe covers", "[gpu][calibration]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("the calibration"));
    check_against_llvmpipe(GL_LINES, 2, 1212);
}

TEST_CASE("calibration: at 4 samples, random triangles cover as many samples per pixel as llvmpipe's",
          "[gpu][calibration][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("the calibration"));
    check_against_llvmpipe(GL_TRIANGLES, 3, 20261216, 4, 2000);
}

TEST_CASE(
    "calibration: at 4 samples, random lines (rectangles) cover as many samples per pixel as llvmpipe's",
    "[gpu][calibration][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("the calibration"));
    check_against_llvmpipe(GL_LINES, 2, 1216, 4, 2000);
}

// Depth per sample, at 4 samples: a random triangle, then a random triangle or line depth-tested
// against it (a line: as llvmpipe draws it multisampled, a rectangle). Per pixel, the samples where
// the second is seen must be those of the reference's per-sample depth test on each primitive's
// plane (a test at the pixel centre alone would see all or none of them).
void check_depth_per_sample(GLenum second, std::uint32_t seed) {
    test::headless().render(default_scene(), kWidth, kHeight);
    ClipSpaceProgram gpu;
    SampleLayout layout = sample_layout(reference_sample_pattern(4)->positions);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> x(-8.0, kWidth + 8.0), y(-8.0, kHeight + 8.0), z(-0.9, 0.9);
    const int second_corners = second == GL_TRIANGLES ? 3 : 2;
    int mixed = 0, compared = 0;
    for (int pair = 0; pair < 200; ++pair) {
        std::vector<glm::vec4> clip;
        for (int k = 0; k < 3 + second_corners; ++k)
            clip.push_back(clip_of(x(random), y(random), z(random), 1.0));
        // The GPU: the first triangle writes red, the second primitive (depth-tested against it) green.
        gl::MultisampleTarget target;
        target.bind(kWidth, kHeight, 4);
        glViewport(0, 0, kWidth, kHeight);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(gpu.program);
        glBindVertexArray(gpu.vao);
        glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(clip.size() * sizeof(glm::vec4)), clip.data(),
                     GL_STREAM_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
        glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
        glDrawArrays(second, 3, second_corners);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_DEPTH_TEST);
        target.resolve();
        std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kHeight * 4);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());

        // The reference: the same two primitives through a 4-sample depth buffer.
        RasterState state{kWidth, kHeight, CullFace::none, kLlvmpipeHorizontalEdgeRule, 0};
        state.samples = layout;
        DepthBuffer depth(kWidth * 4, kHeight);
        std::vector<std::uint8_t> seen(static_cast<std::size_t>(kWidth) * kHeight, 0);
        auto test_depth = [&](bool count) {
            return [&, count](const Fragment& f) {
                for (int s = 0; s < 4; ++s)
                    if ((f.coverage & (1u << s)) &&
                        depth.test_and_write(f.x * 4 + s, f.y, f.sample_depth(layout, s)) && count)
                        ++seen[static_cast<std::size_t>(f.y) * kWidth + f.x];
            };
        };
        auto vertex = [&](int k) {
            RasterVertex v;
            v.clip = glm::dvec4(clip[k]);
            return v;
        };
        rasterize_triangle({vertex(0), vertex(1), vertex(2)}, state, test_depth(false));
        if (second == GL_TRIANGLES)
            rasterize_triangle({vertex(3), vertex(4), vertex(5)}, state, test_depth(true));
        else
            rasterize_line({vertex(3), vertex(4)}, state, test_depth(true));
        std::string where;
        for (std::size_t i = 0; i < seen.size(); ++i) {
            auto got = static_cast<std::uint8_t>(std::lround(rgba[4 * i + 1] * 4 / 255.0));
            if (got > 0 && got < 4 && std::lround(rgba[4 * i] * 4 / 255.0) == 4) ++mixed;
            if (got != seen[i])
                where += " (" + std::to_string(i % kWidth) + ", " + std::to_string(i / kWidth) +
                         ") llvmpipe " + std::to_string(got) + " reference " + std::to_string(seen[i]);
        }
        ++compared;
        if (!where.empty()) FAIL_CHECK("pair " << pair << " differs at" << where);
    }
    CAPTURE(compared, mixed);
    CHECK(mixed > 20);  // pixels where the second is seen at some of the first's covered samples only
}

TEST_CASE("calibration: at 4 samples, triangles' depth is tested per sample, on each one's plane",
          "[gpu][calibration][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("the calibration"));
    check_depth_per_sample(GL_TRIANGLES, 415);
}

TEST_CASE("calibration: at 4 samples, lines' depth is tested per sample, on each one's plane",
          "[gpu][calibration][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("the calibration"));
    check_depth_per_sample(GL_LINES, 416);
}

// The normal lines of the default scene from the views where whole renders once differed from the
// reference by a line pixel a row off (eyes from normal_lines_views_test.cpp's seeded views), at
// 800x800, given to both rasterizers as the same float clip coordinates: all of them together must
// cover the same pixels except at line ties (rasterizer.h's CoverageTie), which are under 1 % of them:
// llvmpipe sets lines up in float (the diamond test, the end offsets, the slope), the reference in
// double, and a pixel centre within a float rounding of a line's edge goes either way.
TEST_CASE("calibration: the normal lines of the views that once differed cover the pixels llvmpipe covers",
          "[gpu][calibration]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("the calibration"));
    constexpr int kSize = 800;
    const glm::dvec3 eyes[] = {{-12.2205, -6.05707, 0.439888},
                               {3.18074, -17.7161, 0.579077},
                               {2.62452, -25.2769, 8.12598},
                               {3.98617, -5.07383, 2.78095},
                               {19.0589, -18.8954, 5.58679}};
    test::headless().render(default_scene(), kSize, kSize);  // the context current at this size
    ClipSpaceProgram gpu;
    for (const glm::dvec3& eye : eyes) {
        Scene scene = default_scene();
        scene.object.tessellation = 64;
        scene.camera.eye = eye;
        FrameSetup frame = frame_setup(scene, kSize, kSize);
        glm::mat4 mvp(frame.projection * frame.view);
        std::vector<glm::vec4> clip;
        for (const glm::vec3& p : normal_lines(build_object_mesh(scene.object), 1.0f))
            clip.push_back(mvp * glm::vec4(p, 1.0f));
        std::vector<std::uint8_t> expected(kSize * kSize), tie(kSize * kSize);
        RasterState state{kSize, kSize, CullFace::none, kLlvmpipeHorizontalEdgeRule, 0};
        state.ties.line_ties = true;
        for (std::size_t i = 0; i + 1 < clip.size(); i += 2) {
            RasterVertex a, b;
            a.clip = glm::dvec4(clip[i]);
            b.clip = glm::dvec4(clip[i + 1]);
            rasterize_line({a, b}, state, [&](const Fragment& f) {
                std::size_t at = static_cast<std::size_t>(f.y) * kSize + f.x;
                (f.ties.coverage_tie == CoverageTie::none ? expected : tie)[at] = 1;
            });
        }
        std::vector<std::uint8_t> got = gpu.draw(GL_LINES, clip, false, kSize, kSize);
        std::size_t covered = 0, ties = 0, drawn_at_ties = 0, differing = 0;
        for (std::size_t i = 0; i < got.size(); ++i) {
            covered += got[i];
            if (tie[i] && !expected[i]) {  // a tie of this line, and no other line draws the pixel for sure
                ++ties;
                drawn_at_ties += got[i];
            } else {
                differing += got[i] != expected[i];
            }
        }
        CAPTURE(eye.x, eye.y, eye.z, clip.size() / 2, covered, ties, drawn_at_ties, differing);
        CHECK(covered > 10000);
        CHECK(differing == 0);
        CHECK(ties * 100 < covered);  // ties are rare: under 1 % of the pixels
    }
}

}  // namespace phonglab
