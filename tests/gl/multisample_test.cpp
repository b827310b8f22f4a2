// gl::Renderer's multisampling: the counts the context offers, their sample positions, a count it
// does not offer refused, and the resolved image landing in the framebuffer bound before the draw.
#include "catch_compat.h"

#include <algorithm>
#include <vector>

#include <glad/gl.h>

#include "gpu_test_support.h"
#include "gl/multisample_target.h"

namespace phonglab {
namespace {

// The pixels with each alpha value: 0 … 255.
std::vector<int> alpha_histogram(const Image& image) {
    std::vector<int> histogram(256, 0);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) ++histogram[image.rgba[i]];
    return histogram;
}

}  // namespace

TEST_CASE("multisampling: the offered counts start at 1, ascend, and each allocates as many positions",
          "[gpu][multisample]") {
    std::vector<int> counts = test::headless().offered_sample_counts();
    CAPTURE(counts);
    REQUIRE(!counts.empty());
    CHECK(counts.front() == 1);
    CHECK(std::is_sorted(counts.begin(), counts.end()));
    CHECK(std::adjacent_find(counts.begin(), counts.end()) == counts.end());
    for (int samples : counts) {
        if (samples == 1) continue;
        std::vector<glm::vec2> positions = test::headless().sample_positions(samples);
        CAPTURE(samples);
        CHECK(static_cast<int>(positions.size()) == samples);
        for (glm::vec2 p : positions) {
            CHECK(p.x >= 0.0f);
            CHECK(p.x <= 1.0f);
            CHECK(p.y >= 0.0f);
            CHECK(p.y <= 1.0f);
        }
    }
}

TEST_CASE("multisampling: a count the context does not offer is refused", "[gpu][multisample]") {
    std::vector<int> counts = test::headless().offered_sample_counts();
    int missing = 2;
    while (std::find(counts.begin(), counts.end(), missing) != counts.end()) ++missing;
    Scene scene = default_scene();
    scene.samples = missing;
    CAPTURE(counts, missing);
    CHECK_THROWS_AS(test::headless().render(scene, 64, 64), gl::GlError);
}

TEST_CASE("multisampling: a framebuffer GL cannot make is refused, the bound one still bound",
          "[gpu][multisample]") {
    test::headless().make_current(16, 16);
    GLint max_samples = 0, draw_before = 0, draw_after = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_before);
    gl::MultisampleTarget target;
    CHECK_THROWS_AS(target.bind(16, 16, max_samples + 1), gl::GlError);
    while (glGetError() != GL_NO_ERROR) {  // GL_INVALID_VALUE from the storage: expected, cleared
    }
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_after);
    CHECK(draw_after == draw_before);
    CHECK(test::headless().render(default_scene(), 16, 16).width == 16);  // and drawing goes on
}

// The headless target is a pbuffer (EGL) or OSMesa's buffer: the renderer resolves into it, unchanged.
TEST_CASE(
    "multisampling: 4 samples resolve into the bound framebuffer, the outline's alpha a covered fraction",
    "[gpu][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_samples(4));  // llvmpipe offers 4, and most GPUs

    Scene scene = default_scene();
    Image one = test::headless().render(scene, 200, 200);
    scene.samples = 4;
    test::headless().make_current(200, 200);
    GLint draw_before = 0, read_before = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_before);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_before);
    Image four = test::headless().render(scene, 200, 200);
    GLint draw_after = 0, read_after = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_after);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_after);
    CHECK(draw_after == draw_before);
    CHECK(read_after == read_before);

    std::vector<int> alpha_one = alpha_histogram(one), alpha_four = alpha_histogram(four);
    int partial_one = 0, partial_four = 0;
    for (int a = 1; a < 255; ++a) {
        partial_one += alpha_one[a];
        partial_four += alpha_four[a];
    }
    CAPTURE(alpha_four[0], alpha_four[64], alpha_four[128], alpha_four[191], alpha_four[255]);
    CHECK(partial_one == 0);
    CHECK(partial_four == alpha_four[64] + alpha_four[128] + alpha_four[191]);  // 1, 2 or 3 of 4 samples
    CHECK(partial_four > 100);                                                  // the outline is antialiased
    CHECK(alpha_four[255] > 1000);
    // A second frame of the same size and count draws the same (its framebuffer kept, not remade).
    CHECK(test::headless().render(scene, 200, 200) == four);
    scene.samples = 1;
    CHECK(test::headless().render(scene, 200, 200) == one);  // and 1 sample is again drawn as before
}

}  // namespace phonglab
