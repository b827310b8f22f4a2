// A left drag puts the selected light where the mouse points on its orbit: the ray from the camera
// through the cursor meets the sphere of the orbit's radius about the origin, on the hemisphere the
// light was on when the button went down (the side facing the camera or the far side); where the
// ray passes the sphere by, the light goes to the sphere's outline in the cursor's direction, as an
// arcball does at its rim. The cursor keeps the offset from the marker it had at the press, so a
// press beside the marker moves it without a jump and a press on it keeps it under the cursor. The
// orbit stays the lab's: x = R cos θ cos φ, y = R sin φ, z = R sin θ cos φ.
#pragma once

#include <optional>

#include <glm/vec2.hpp>

#include "phonglab/core/model/camera.h"
#include "phonglab/core/model/orbit.h"

namespace phonglab::app {

// A camera and the window it draws into (window pixels: x right, y down, (0, 0) the top left corner).
struct WindowView {
    Camera camera;
    glm::ivec2 size{800, 800};
};

// What a press remembers for the rest of the drag.
struct LightGrab {
    glm::dvec2 offset{0.0};  // the marker's window position minus the cursor's at the press
    bool far_side = false;   // the light was on the orbit's hemisphere that faces away from the camera

    bool operator==(const LightGrab&) const = default;
};

// Where the centre of a light's marker appears in the window; none where it is behind the eye.
std::optional<glm::dvec2> light_on_window(const WindowView& view, const Orbit& light);

// True where the light is on the far side of its orbit as the camera sees it: beyond the plane of
// the orbit's outline, or anywhere on an orbit around the camera.
bool on_far_side(const Camera& camera, const Orbit& light);

// True where the light is on its orbit's outline as the camera sees it (within a billionth of the
// orbit's radius times the eye's distance, the rounding a drag to the outline leaves): where a drag
// past the outline puts it, on neither side.
bool on_outline(const Camera& camera, const Orbit& light);

// The press: the offset from the cursor to the marker and the light's hemisphere.
LightGrab grab_light(const WindowView& view, const Orbit& light, glm::dvec2 cursor);

// The light under cursor + grab.offset on its orbit sphere (the radius unchanged, φ in
// [−90°, 90°]); a window with no area leaves it where it is.
Orbit light_under_cursor(const WindowView& view, const Orbit& light, const LightGrab& grab,
                         glm::dvec2 cursor);

// The right drag's θ step per pixel, +1 or −1: lab 4's θ += dx · pix2angle turns the scene with
// the mouse while the camera is upright (cos φ ≥ 0); upside down the image is mirrored, so θ goes
// the other way.
double camera_drag_sense(const Orbit& camera);

}  // namespace phonglab::app
