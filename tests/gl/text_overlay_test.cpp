// The help's letters are drawn into their texture again only where a line changed (text_overlay.h):
// the frame must be the one that drawing the whole text anew gives, byte for byte.
#include <algorithm>
#include <string>
#include <vector>

#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/gl/text_overlay.h"

namespace phonglab {
namespace {

constexpr int kWidth = 320, kHeight = 240;

using Blocks = std::vector<gl::TextPlacement>;

// The default scene with the text over it (over the egg too: the letters blend over lit pixels).
Image frame_with(gl::TextOverlay& overlay, const Blocks& blocks) {
    HeadlessRenderer& gpu = test::headless();
    gpu.make_current(kWidth, kHeight);
    gpu.renderer().draw(default_scene(), kWidth, kHeight);
    overlay.draw(blocks, kWidth, kHeight);
    return gpu.renderer().read_pixels(kWidth, kHeight);
}

Image drawn_anew(const Blocks& blocks) {
    test::headless().make_current(kWidth, kHeight);
    gl::TextOverlay fresh;
    return frame_with(fresh, blocks);
}

int differing_pixels(const Image& a, const Image& b) {
    int differing = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            differing += !std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y));
    return differing;
}

const Blocks kBefore = {
    {"light 0  theta 60.0  phi 30.0\nambient 0.10 0.10 0.00\nH help", {8.0f, 8.0f}, 2.0f},
    {"N 64 (auto)\nsamples 1", {8.0f, 150.0f}, 1.0f},
};

}  // namespace

TEST_CASE("text overlay: a changed line is drawn again alone, and the frame is the whole text's",
          "[gpu][text]") {
    test::headless().make_current(kWidth, kHeight);
    gl::TextOverlay overlay;
    Image before = frame_with(overlay, kBefore);
    std::size_t lines_before = overlay.lines_drawn();
    CHECK(lines_before == 5);

    Blocks after = kBefore;
    after[0].text = "light 0  theta 60.0  phi 30.0\nambient 0.20 0.10 0.00\nH help";
    Image changed = frame_with(overlay, after);
    CHECK(overlay.lines_drawn() - lines_before == 1);  // the ambient line; its neighbours' boxes miss it
    CHECK(differing_pixels(changed, before) > 0);      // the change is on screen
    CHECK(differing_pixels(changed, drawn_anew(after)) == 0);
    CHECK(differing_pixels(before, drawn_anew(after)) > 0);  // the comparison tells the two texts apart
}

TEST_CASE("text overlay: a line gone, a block moved, a longer line: each as drawn anew", "[gpu][text]") {
    test::headless().make_current(kWidth, kHeight);
    gl::TextOverlay overlay;
    frame_with(overlay, kBefore);
    std::vector<Blocks> changes = {
        {kBefore[0]},                                                     // the second block gone
        {kBefore[0], {"N 64 (auto)\nsamples 1", {12.0f, 150.0f}, 1.0f}},  // back, 4 px further right
        {{"light 0  theta 60.0  phi 30.0  radius 20.0\nambient 0.10 0.10 0.00\nH help", {8.0f, 8.0f}, 2.0f},
         kBefore[1]},
        {{"light 0\n\nH help", {8.0f, 8.0f}, 2.0f}},  // an empty line between two
        kBefore,
        // a block over the first one's lines: clearing its box clears parts of theirs, drawn again
        {kBefore[0], kBefore[1], {"over\nand over", {40.0f, 14.0f}, 1.0f}},
        kBefore,  // and gone again
    };
    for (const Blocks& blocks : changes) {
        INFO("first block: " << blocks[0].text);
        CHECK(differing_pixels(frame_with(overlay, blocks), drawn_anew(blocks)) == 0);
    }
}

TEST_CASE("text overlay: an unchanged text draws no letters, and a moved one draws them all",
          "[gpu][text]") {
    test::headless().make_current(kWidth, kHeight);
    gl::TextOverlay overlay;
    Image first = frame_with(overlay, kBefore);
    std::size_t draws = overlay.letter_draws(), lines = overlay.lines_drawn();
    CHECK(differing_pixels(frame_with(overlay, kBefore), first) == 0);
    CHECK(overlay.letter_draws() == draws);
    Blocks moved = kBefore;
    for (gl::TextPlacement& block : moved) block.origin.x += 1.0f;
    CHECK(differing_pixels(frame_with(overlay, moved), drawn_anew(moved)) == 0);
    CHECK(overlay.lines_drawn() - lines == 10);  // the five lines where they go, and where they were
}

}  // namespace phonglab
