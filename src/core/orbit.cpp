#include "phonglab/core/orbit.h"

#include <cmath>
#include <numbers>

namespace phonglab {

CosSinDeg cos_sin_deg(double degrees) {
    // Reduce to the nearest multiple of 90° first, so that 90°, 180°, … give exact 0 and ±1.
    double quarter_turns = std::round(degrees / 90.0);
    double rest = (degrees - 90.0 * quarter_turns) * (std::numbers::pi / 180.0);
    double c = std::cos(rest), s = std::sin(rest);
    switch (static_cast<long long>(std::fmod(quarter_turns, 4.0) + 4.0) % 4) {
        case 0: return {c, s};
        case 1: return {-s, c};
        case 2: return {-c, -s};
        default: return {s, -c};
    }
}

double wrap_degrees(double degrees) {
    double wrapped = std::fmod(degrees + 180.0, 360.0);  // exact: fmod never rounds
    if (wrapped < 0.0) wrapped += 360.0;
    wrapped -= 180.0;
    return wrapped >= 180.0 ? wrapped - 360.0 : wrapped;
}

glm::dvec3 orbit_offset(const Orbit& orbit) {
    CosSinDeg theta = cos_sin_deg(orbit.theta_deg);
    CosSinDeg phi = cos_sin_deg(orbit.phi_deg);
    return orbit.radius * glm::dvec3(theta.cos * phi.cos, phi.sin, theta.sin * phi.cos);
}

Orbit orbit_from_offset(glm::dvec3 offset) {
    double radius = std::hypot(offset.x, offset.y, offset.z);
    double horizontal = std::hypot(offset.x, offset.z);
    constexpr double kDegrees = 180.0 / std::numbers::pi;
    return {radius, wrap_degrees(std::atan2(offset.z, offset.x) * kDegrees),
            std::atan2(offset.y, horizontal) * kDegrees};
}

Orbit orbit_dragged(Orbit orbit, double dx_pixels, double dy_pixels, double pix2angle) {
    orbit.theta_deg = wrap_degrees(orbit.theta_deg + dx_pixels * pix2angle);
    orbit.phi_deg = wrap_degrees(orbit.phi_deg + dy_pixels * pix2angle);
    return orbit;
}

double pix2angle_deg(int window_width) { return window_width > 0 ? 360.0 / window_width : 0.0; }

}  // namespace phonglab
