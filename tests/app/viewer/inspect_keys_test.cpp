// The viewer's T (term views, round the ring, Shift back) and I (inspect the pixel under the cursor).
#include "catch_compat.h"

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app {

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

}  // namespace phonglab::app
