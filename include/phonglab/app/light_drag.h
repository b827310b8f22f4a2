// A left drag moves the selected light on its orbit so that its marker follows the mouse on screen
// from any camera, over the poles and upside down too: the light turns about the camera's own up
// and right axes (through the orbit's centre), and the lab's θ and φ are read back from where it
// ends up. The orbit stays the lab's: x = R cos θ cos φ, y = R sin φ, z = R sin θ cos φ.
#pragma once

#include <glm/vec2.hpp>

#include "phonglab/core/camera.h"
#include "phonglab/core/orbit.h"

namespace phonglab::app {

// Which way the light turns per pixel (±1 for x and for y), decided when the button goes down:
// +1 where turning it the lab's way moves its marker with the mouse as this camera sees it, −1
// where that would move it against the mouse (a light on the far side of its orbit). Kept for the
// whole drag, so that a light dragged past the orbit's outline goes on round behind it, as a globe
// turned by hand does, instead of stopping there.
glm::dvec2 light_drag_sense(const Camera& camera, const Orbit& light);

// The light after a drag of `delta` window pixels (y down): turned by delta.x · pix2angle about the
// camera's up axis and by delta.y · pix2angle about its right axis (each times its sense), then
// written as θ and φ again (φ in [−90°, 90°], θ wrapped), the radius unchanged.
Orbit light_dragged(const Camera& camera, const Orbit& light, glm::dvec2 delta, glm::dvec2 sense,
                    double pix2angle_deg);

// The right drag's θ step per pixel, +1 or −1: lab 4's θ += dx · pix2angle turns the scene with
// the mouse while the camera is upright (cos φ ≥ 0); upside down the image is mirrored, so θ goes
// the other way.
double camera_drag_sense(const Orbit& camera);

}  // namespace phonglab::app
