// The lab's parametric egg (labs 3 and 5): surface point, partial derivatives and both kinds of normal,
// and the same surface as one of revolution about y (its radius at a height).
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

// ---- the egg as a surface of revolution about y ----
// On [0, ½] g(u) = 160·w² − 5 with w = u(1 − u) rises monotonically, so w(y) = sqrt((y + 5) / 160) and
// the radius |f(u)| = 45·w·(1 − w)·sqrt(1 − 4w) are closed forms in y. r(y) is strictly concave on
// [−5, 5], so the egg is convex: what the ray-caster, the camera's clearance and the auto
// tessellation's bounds rely on.
inline constexpr double kEggHalfHeight = 5.0;
inline constexpr double kEggBoundingRadius = 3.64;  // above max r(y) = 3.633229…, at y ≈ −1.153
// Above max |p| = 5.009379… at y ≈ −4.886: just above the bottom pole the egg bulges past the
// sphere through both poles.
inline constexpr double kEggBoundingSphereRadius = 5.01;

double egg_radius_at(double y);                  // r(y) for y ∈ [−5, 5], 0 at both poles
double egg_u_at(double y);                       // the u ∈ [0, ½] with g(u) = y
glm::dvec3 egg_implicit_gradient(glm::dvec3 p);  // ∇(x² + z² − r(y)²): outward, finite at the poles too

}  // namespace phonglab
