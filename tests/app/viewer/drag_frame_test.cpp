// While a drag lasts the frame keeps the N last drawn; at rest and after it, N is estimated again.
#include "catch_compat.h"

#include "phonglab/app/viewer/drag_frame.h"
#include "phonglab/core/render/auto_tessellation.h"

namespace phonglab::app {

TEST_CASE("a drag of an auto egg keeps the N drawn until the mouse rests or lets go", "[drag_frame]") {
    ViewerState s = initial_state(default_scene(), 800);
    REQUIRE(s.scene.object.tessellation == kAutoTessellation);
    CHECK(scene_to_draw(s, 40, false) == s.scene);  // no drag: estimated
    s = handle_event(s, ButtonEvent{MouseButton::right, true, {400.0, 400.0}}).state;
    s = handle_event(s, CursorEvent{{430.0, 400.0}}).state;
    CHECK(keeps_n(s, 40));
    CHECK(scene_to_draw(s, 40, false).object.tessellation == 40);
    CHECK(scene_to_draw(s, 40, true) == s.scene);  // at rest: estimated again
    CHECK(scene_to_draw(s, 0, false) == s.scene);  // nothing drawn yet: nothing to keep
    Scene kept = scene_to_draw(s, 40, false);
    kept.object.tessellation = kAutoTessellation;
    CHECK(kept == s.scene);  // nothing else differs
    s = handle_event(s, ButtonEvent{MouseButton::right, false, {430.0, 400.0}}).state;
    CHECK_FALSE(keeps_n(s, 40));
    CHECK(scene_to_draw(s, 40, false) == s.scene);
}

TEST_CASE("a fixed N and the sphere are drawn as they are during a drag", "[drag_frame]") {
    ViewerState s = initial_state(default_scene(), 800);
    s = handle_event(s, ButtonEvent{MouseButton::left, true, {400.0, 400.0}}).state;
    s.scene.object.tessellation = 64;
    CHECK(scene_to_draw(s, 40, false) == s.scene);
    s.scene.object.tessellation = kAutoTessellation;
    s.scene.object.shape = Shape::sphere;
    CHECK_FALSE(keeps_n(s, 40));
}

}  // namespace phonglab::app
