// The look-at view, the perspective projection, their degenerate cases, and lab 4's orbit camera.
#include "phonglab/core/model/camera.h"

#include <cmath>
#include <numbers>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace phonglab {

namespace {

bool all_finite(glm::dvec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

glm::dmat4 view_matrix(const Camera& camera) {
    return glm::lookAt(camera.eye, camera.target, camera.up);
}

glm::dmat4 projection_matrix(const Camera& camera, int framebuffer_width, int framebuffer_height) {
    double aspect = framebuffer_width > 0 && framebuffer_height > 0
                        ? static_cast<double>(framebuffer_width) / framebuffer_height
                        : 1.0;
    return glm::perspective(glm::radians(camera.fovy_deg), aspect, camera.near, camera.far);
}

const char* camera_problem(const Camera& camera) {
    glm::dvec3 view = camera.target - camera.eye;
    double view_length = glm::length(view), up_length = glm::length(camera.up);
    // An infinite far plane or eye would pass the tests below and still give NaN in the matrices.
    if (!all_finite(camera.eye) || !all_finite(camera.target) || !all_finite(camera.up) ||
        !std::isfinite(view_length) || !std::isfinite(camera.far))
        return "eye, target, up and far must be finite";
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
    glm::dvec3 offset = camera.eye - camera.target;
    // forward × up is (sin θ, 0, −cos θ) times a positive factor for an orbit camera at every φ,
    // the poles included, where the offset alone has lost θ.
    glm::dvec3 right = glm::cross(-offset, camera.up);
    double theta = std::atan2(right.x, -right.z);
    // The offset along (cos θ, 0, sin θ) is R cos φ with its sign: negative beyond the pole.
    double horizontal = offset.x * std::cos(theta) + offset.z * std::sin(theta);
    constexpr double kDegrees = 180.0 / std::numbers::pi;
    return {glm::length(offset), wrap_degrees(theta * kDegrees),
            wrap_degrees(std::atan2(offset.y, horizontal) * kDegrees)};
}

}  // namespace phonglab
