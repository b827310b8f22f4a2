// The viewer's T (term views, round the ring, Shift back) and I (inspect the pixel under the cursor;
// I again there turns the inspector off; a change prints what it did at the pixel).
#include <algorithm>

#include "catch_compat.h"

#include "key_presses.h"

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/inspection_change.h"
#include "phonglab/core/render/inspection_report.h"

namespace phonglab::app {

using key_presses::pressed;

TEST_CASE("T cycles the term views and says each one's scale", "[controller]") {
    ViewerState s = initial_state(default_scene(), 800);
    Update u = handle_event(s, KeyEvent{Key::t});
    CHECK(u.state.scene.lighting.model.term == LightingTerm::ambient);
    CHECK(u.state.scene.lighting.model.term_scale == Approx(10.0));  // Σ ka·Ia = 0.1 at its brightest
    REQUIRE(u.lines.size() == 1);
    CHECK_THAT(u.lines[0], Catch::Matchers::ContainsSubstring("term view: ambient alone"));
    for (int k = 0; k < 5; ++k) u = handle_event(u.state, KeyEvent{Key::t});
    CHECK(u.state.scene.lighting.model.term == LightingTerm::colour);
    u = handle_event(u.state, KeyEvent{Key::t, false, true});
    CHECK(u.state.scene.lighting.model.term == LightingTerm::n_dot_l);
    CHECK(u.state.scene.lighting.model.term_scale == Approx(0.5));
}

TEST_CASE("I asks the viewer to inspect the pixel under the cursor", "[controller]") {
    Update u = handle_event(initial_state(default_scene(), 800), KeyEvent{Key::i});
    CHECK(u.effects == std::vector{Effect::inspect_pixel});
    CHECK(u.state.scene == default_scene());
}

namespace {

const glm::ivec2 kOnTheEgg{432, 378};  // a pixel of the default scene's egg in an 800×800 window

std::optional<PixelInspection> reading(const Scene& scene, glm::ivec2 pixel = kOnTheEgg) {
    return inspect_pixel(scene, 800, 800, pixel.x, pixel.y);
}

std::string whole_report(const Scene& scene, const PixelInspection& in) {
    DrawnColours drawn;
    drawn.gpu = in.terms.colour;
    return inspection_text(scene, in, drawn);
}

std::size_t line_count(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("I at the pixel already inspected turns the inspector off, elsewhere it moves there", "[inspector]") {
    const glm::ivec2 a{432, 378}, b{300, 420};
    InspectedPixel p;
    p.press_i(a);
    CHECK(p.pixel() == a);
    CHECK(p.due());
    p.take(default_scene(), std::nullopt, "report\n");
    p.press_i(a);
    CHECK_FALSE(p.pixel());
    CHECK_FALSE(p.due());
    p.follow(true, false);  // off, a change has nothing to read again
    CHECK_FALSE(p.due());
    p.press_i(a);  // and on again, with the whole report
    CHECK(p.pixel() == a);
    CHECK(p.take(default_scene(), std::nullopt, "report\n") == "report\n");

    SECTION("I at A then I at B is I at B alone") {
        InspectedPixel at_b;
        at_b.press_i(b);
        p.press_i(b);
        CHECK(p.pixel() == at_b.pixel());
        CHECK(p.due() == at_b.due());
        CHECK(p.take(default_scene(), reading(default_scene(), b), "report B\n") ==
              at_b.take(default_scene(), reading(default_scene(), b), "report B\n"));
    }
}

TEST_CASE("with the inspector on a change prints what it did at the pixel in at most two lines", "[inspector]") {
    Scene scene = default_scene();
    std::optional<PixelInspection> first = reading(scene);
    REQUIRE(first);
    InspectedPixel p;
    p.press_i(kOnTheEgg);
    std::string report = whole_report(scene, *first);
    CHECK(line_count(report) > 3);
    CHECK(p.take(scene, first, report) == report);  // I prints the whole report

    Update key = handle_event(initial_state(scene, 800), KeyEvent{Key::c});  // ambient.G
    key = handle_event(pressed(key.state, Key::c, 3), KeyEvent{Key::up});  // diffuse.G up
    REQUIRE(key.state.scene != scene);
    p.follow(true, false);
    REQUIRE(p.due());
    std::optional<PixelInspection> next = reading(key.state.scene);
    std::string change = p.take(key.state.scene, next, whole_report(key.state.scene, *next));
    INFO(change);
    CHECK(line_count(change) <= kMaxInspectionChangeLines);
    CHECK(key.lines.size() + line_count(change) <= 3);
    CHECK_THAT(change, Catch::Matchers::ContainsSubstring("pixel 432,378  colour ("));
    CHECK_THAT(change, Catch::Matchers::ContainsSubstring(", was ("));
    CHECK_THAT(change, Catch::Matchers::ContainsSubstring("light 0 diffuse kd*Id*max(N.L, 0) ("));

    SECTION("M changes every term: still two lines") {
        Scene fixed = key.state.scene;
        fixed.lighting.model.model = LightingModel::fixed_function;
        p.follow(true, false);
        std::optional<PixelInspection> after = reading(fixed);
        std::string text = p.take(fixed, after, whole_report(fixed, *after));
        INFO(text);
        CHECK(line_count(text) <= kMaxInspectionChangeLines);
    }
    SECTION("to per-vertex shading: what each light adds, not the vertex terms' zeros") {
        Scene vertex = key.state.scene;
        vertex.lighting.shading = ShadingRate::vertex;
        p.follow(true, false);
        std::optional<PixelInspection> after = reading(vertex);
        std::string text = p.take(vertex, after, whole_report(vertex, *after));
        INFO(text);
        CHECK(line_count(text) <= kMaxInspectionChangeLines);
        CHECK(text.find("ambient") == std::string::npos);
        CHECK_THAT(text, Catch::Matchers::ContainsSubstring("light 0 adds ("));
    }
    SECTION("a change during a drag is read once the drag ends") {
        p.follow(true, true);
        CHECK_FALSE(p.due());
        p.follow(false, false);
        CHECK(p.due());
    }
}

TEST_CASE("what a change did at the inspected pixel", "[inspector]") {
    Scene scene = default_scene();
    std::optional<PixelInspection> in = reading(scene);
    REQUIRE(in);
    std::vector<std::string> unchanged = inspection_change(scene, in, in, 432, 378);
    REQUIRE(unchanged.size() == 1);
    CHECK(unchanged[0].starts_with("pixel 432,378  colour ("));
    CHECK(inspection_change(scene, in, in, 432, 378)[0].ends_with(", unchanged"));
    CHECK(inspection_change(scene, in, std::nullopt, 432, 378).at(0).starts_with("pixel 432,378 sees no object now"));
    CHECK(inspection_change(scene, std::nullopt, std::nullopt, 432, 378).empty());
}

}  // namespace phonglab::app
