// Orbit angles in degrees: exact quarter turns, exact wrapping, and the lab's mouse drag.
#include "phonglab/core/model/orbit.h"

#include <cmath>
#include <numbers>

#include "quarter_turns.h"

namespace phonglab {

CosSinDeg cos_sin_deg(double degrees) {
    // Wrap first (exactly), then reduce to the nearest multiple of 90°: 90°, 180°, … give exact 0 and ±1,
    // and the remainder, at most 45°, is exact too (Sterbenz).
    double wrapped = wrap_degrees(degrees);
    if (std::isnan(wrapped)) return {wrapped, wrapped};  // ±∞ or NaN: casting it to int would be undefined
    double quarter_turns = std::round(wrapped / 90.0);   // −2 … 2
    double rest = (wrapped - 90.0 * quarter_turns) * (std::numbers::pi / 180.0);
    auto [c, s] = add_quarter_turns(std::cos(rest), std::sin(rest), static_cast<long long>(quarter_turns));
    return {c, s};
}

double wrap_degrees(double degrees) {
    if (degrees >= -180.0 && degrees < 180.0) return degrees;  // keep every bit: adding 180 would round
    double wrapped = std::fmod(degrees, 360.0);  // exact, in (−360, 360); NaN for ±∞ and NaN
    // Both corrections are exact (Sterbenz: 180 ≤ |wrapped| < 360).
    if (wrapped < -180.0) return wrapped + 360.0;
    if (wrapped >= 180.0) return wrapped - 360.0;
    return wrapped;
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

double pix2angle_deg(int window_width) {
    return window_width > 0 ? 360.0 / window_width : 0.0;
}

}  // namespace phonglab
