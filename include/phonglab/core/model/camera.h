// The camera: look-at view, perspective projection, and the orbit camera of lab 4.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "phonglab/core/model/orbit.h"

namespace phonglab {

struct Camera {
    glm::dvec3 eye{0.0, 0.0, 10.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};  // need not be perpendicular; must not be parallel to eye − target
    double fovy_deg = 70.0;
    double near = 0.1;
    double far = 300.0;

    bool operator==(const Camera&) const = default;
};

// gluLookAt(eye, target, up). Requires a camera that passes camera_problem().
glm::dmat4 view_matrix(const Camera& camera);

// gluPerspective with the framebuffer's aspect; a zero-sized framebuffer gets aspect 1, never NaN.
glm::dmat4 projection_matrix(const Camera& camera, int framebuffer_width, int framebuffer_height);

// Why the camera cannot make a view (a non-finite eye, target, up or far, eye on the target,
// up parallel to the view direction, near ≤ 0, far ≤ near, fovy outside (0°, 180°)), or nullptr.
const char* camera_problem(const Camera& camera);

// Lab 4's orbit camera: the eye on an orbit around the target, up = (0, ±1, 0) by the sign of cos φ.
// The camera it returns carries the true up vector (perpendicular to the view), so its view matrix
// is finite at φ = ±90° exactly and continuous through it.
Camera orbit_camera(const Camera& lens, const Orbit& orbit);

// The orbit of a camera's eye around its target, θ and φ chosen so that orbit_camera() gives back
// the same view (φ beyond ±90° when the camera's up points down; θ from up at the poles too).
Orbit camera_orbit(const Camera& camera);

}  // namespace phonglab
