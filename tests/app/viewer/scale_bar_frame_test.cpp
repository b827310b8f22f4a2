// The term views' scale bar as the viewer's own frame draws it, in a headless context: the ramp's
// columns go from black to white a grey level at a time, in its white frame, under letters where its
// labels are; the colour view has none.
#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/app/viewer/viewer_frame.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab {
namespace {

constexpr int kSize = 800;

// Pixels of the frame's letters (white) in a label's box.
int white_in(const Image& image, const app::TextBlock& label) {
    glm::ivec2 low(label.origin), high = low + glm::ivec2(label.scale * gl::TextOverlay::measure(label.text));
    int white = 0;
    for (int y = low.y; y < high.y; ++y)
        for (int x = low.x; x < high.x; ++x) white += image.pixel(x, y)[0] == 255 && image.pixel(x, y)[2] == 255;
    return white;
}

}  // namespace

TEST_CASE("term views: the viewer's attenuation view has a scale bar from black to white, the colour view none",
          "[gpu][terms]") {
    HeadlessRenderer& gpu = test::headless();
    gpu.make_current(kSize, kSize);
    gl::TextOverlay overlay;
    app::ViewerFrame frame(gpu.renderer(), overlay);
    app::ViewerState state = app::initial_state(default_scene(), kSize);
    state.window_height = kSize;
    state.scene = with_term_view(state.scene, LightingTerm::attenuation);
    frame.draw(state, {kSize, kSize}, 1.0f);
    REQUIRE(frame.scale_bar());
    const app::ScaleBar bar = *frame.scale_bar();
    Image image = gpu.renderer().read_pixels(kSize, kSize);
    const int row = bar.ramp_origin.y + bar.height / 2;
    int steps = 0;
    for (int level = 0; level < app::kScaleBarLevels; ++level) {
        const std::uint8_t* p = image.pixel(bar.ramp_origin.x + level * bar.column_width, row);
        INFO("level " << level << ": " << int(p[0]) << " " << int(p[1]) << " " << int(p[2]));
        steps += p[0] == level && p[1] == level && p[2] == level;
    }
    CHECK(steps == app::kScaleBarLevels);  // every column its grey: from 0 up to 255, a level a column
    CHECK(image.pixel(bar.ramp_origin.x - 1, row)[0] == 255);  // the frame, where the black end meets black
    REQUIRE(bar.labels.size() == 4);
    CHECK(bar.labels[1].text == "0");
    CHECK(bar.labels[3].text == "1");
    for (const app::TextBlock& label : bar.labels) CHECK(white_in(image, label) > 5);

    state.scene.lighting.model.term = LightingTerm::colour;
    frame.draw(state, {kSize, kSize}, 1.0f);
    CHECK_FALSE(frame.scale_bar());
    image = gpu.renderer().read_pixels(kSize, kSize);
    int grey_steps = 0;
    for (int level = 1; level < app::kScaleBarLevels; ++level)
        grey_steps += image.pixel(bar.ramp_origin.x + level * bar.column_width, row)[0] == level;
    CHECK(grey_steps < 8);  // the background where the bar was
}

}  // namespace phonglab
