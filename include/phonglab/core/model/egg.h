// The lab's parametric egg (labs 3 and 5): surface point, partial derivatives and both kinds of normal.
// X(u,v) = (f(u)·cos πv, g(u), f(u)·sin πv), u, v ∈ [0, 1]; see docs/lab-tasks.md.
#pragma once

#include <glm/vec3.hpp>

namespace phonglab {

// The profile curve at one u. f, g and their derivatives depend on u only, which is what lets the
// mesh evaluate them once per row instead of once per vertex.
struct EggProfile {
    double f;   // signed radius: negative for u < 0.5, positive for u > 0.5
    double df;  // f′(u)
    double g;   // height
    double dg;  // g′(u)
};
EggProfile egg_profile(double u);

// cos πv and sin πv, exact at every multiple of v = 1/2 (so the seam v = 1 lands on sin = 0).
struct CosSinPi {
    double cos;
    double sin;
};
CosSinPi cos_sin_pi(double v);

glm::dvec3 egg_point(double u, double v);
glm::dvec3 egg_du(double u, double v);  // ∂X/∂u
glm::dvec3 egg_dv(double u, double v);  // ∂X/∂v

// The seed's cross product N = X_u × X_v, not normalised. Zero at the three poles u ∈ {0, ½, 1};
// points outward for u < ½ and inward for u > ½.
glm::dvec3 egg_normal_cross(double u, double v);

// Lab task 4.5: the normalised cross product, the zero vector where the cross product is zero.
glm::dvec3 egg_normal_raw(double u, double v);

// Lab task 5.0: the outward unit normal, finite and continuous for every u, v in [0, 1]:
// (0, −1, 0) at u ∈ {0, 1}, (0, 1, 0) at u = ½, equal on both sides of the seam.
glm::dvec3 egg_normal_fixed(double u, double v);

}  // namespace phonglab
