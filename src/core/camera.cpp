#include "phonglab/core/camera.h"

#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace phonglab {

glm::dmat4 view_matrix(const Camera& camera) { return glm::lookAt(camera.eye, camera.target, camera.up); }

glm::dmat4 projection_matrix(const Camera& camera, int framebuffer_width, int framebuffer_height) {
    double aspect = framebuffer_width > 0 && framebuffer_height > 0
                        ? static_cast<double>(framebuffer_width) / framebuffer_height
                        : 1.0;
    return glm::perspective(glm::radians(camera.fovy_deg), aspect, camera.near, camera.far);
}

const char* camera_problem(const Camera& camera) {
    glm::dvec3 view = camera.target - camera.eye;
    double view_length = glm::length(view), up_length = glm::length(camera.up);
    if (!(view_length > 0.0)) return "the eye is on the target";
    if (!(up_length > 0.0)) return "up is the zero vector";
    // sin of the angle between up and the view direction; below 1e-9 lookAt loses all precision.
    if (!(glm::length(glm::cross(view, camera.up)) > 1e-9 * view_length * up_length))
        return "up is parallel to the view direction";
    if (!(camera.near > 0.0)) return "near must be > 0";
    if (!(camera.far > camera.near)) return "far must be > near";
    if (!(camera.fovy_deg > 0.0 && camera.fovy_deg < 180.0)) return "fovy_deg must be in (0, 180)";
    return nullptr;
}

Camera orbit_camera(const Camera& lens, const Orbit& orbit) {
    CosSinDeg theta = cos_sin_deg(orbit.theta_deg);
    CosSinDeg phi = cos_sin_deg(orbit.phi_deg);
    Camera camera = lens;
    camera.eye = lens.target + orbit_offset(orbit);
    // forward × (0, sign cos φ, 0), normalised, is (sin θ, 0, −cos θ) for every φ; up = right × forward
    // is then (−cos θ sin φ, cos φ, −sin θ sin φ): never parallel to the view, even at φ = ±90°.
    camera.up = glm::dvec3(-theta.cos * phi.sin, phi.cos, -theta.sin * phi.sin);
    return camera;
}

Orbit camera_orbit(const Camera& camera) {
    Orbit orbit = orbit_from_offset(camera.eye - camera.target);
    glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
    glm::dvec3 true_up = camera.up - glm::dot(camera.up, forward) * forward;
    if (true_up.y < 0.0) {  // an upside-down camera: the same eye seen from beyond the pole
        orbit.theta_deg = wrap_degrees(orbit.theta_deg + 180.0);
        orbit.phi_deg = wrap_degrees(180.0 - orbit.phi_deg);
    }
    return orbit;
}

}  // namespace phonglab
