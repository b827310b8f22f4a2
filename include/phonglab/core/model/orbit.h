// A point on a sphere around a centre, steered by mouse drags (lab 4 and lab 5 task 4.0).
// x = R cos θ cos φ, y = R sin φ, z = R sin θ cos φ; θ azimuth, φ elevation, both in degrees.
#pragma once

#include <glm/vec3.hpp>

namespace phonglab {

struct Orbit {
    double radius = 10.0;
    double theta_deg = 90.0;  // azimuth
    double phi_deg = 0.0;     // elevation

    bool operator==(const Orbit&) const = default;
};

// cos and sin of an angle in degrees, exact at every multiple of 90°.
struct CosSinDeg {
    double cos;
    double sin;
};
CosSinDeg cos_sin_deg(double degrees);

// An angle wrapped into [−180, 180), so that hours of dragging keep full precision.
double wrap_degrees(double degrees);

glm::dvec3 orbit_offset(const Orbit& orbit);  // the point relative to the centre

// The orbit whose offset is the given non-zero vector, with φ in [−90°, 90°].
Orbit orbit_from_offset(glm::dvec3 offset);

// The lab's drag: θ += dx·pix2angle, φ += dy·pix2angle, both wrapped (pix2angle = 360° / width).
Orbit orbit_dragged(Orbit orbit, double dx_pixels, double dy_pixels, double pix2angle_deg);

// The lab's pix2angle for a window of the given width in pixels; 0 for an empty window.
double pix2angle_deg(int window_width);

}  // namespace phonglab
