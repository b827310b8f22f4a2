// The ray intersections: the egg as the convex solid x² + z² ≤ r(y)², bounded by its slab and
// cylinder and entered where the radial gap turns negative; the sphere as |p| ≤ r, by the quadratic.
#include "phonglab/core/model/ray_hit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "phonglab/core/model/egg.h"

namespace phonglab {
namespace {

struct Interval {
    double lo, hi;
    bool empty() const { return !(lo <= hi); }
    Interval operator&(Interval other) const { return {std::max(lo, other.lo), std::min(hi, other.hi)}; }
};

constexpr Interval kEverything{-INFINITY, INFINITY};
constexpr Interval kNothing{INFINITY, -INFINITY};

// The t where the ray's y lies in [−5, 5].
Interval slab(const Ray& ray) {
    if (ray.direction.y == 0.0) return std::abs(ray.origin.y) <= kEggHalfHeight ? kEverything : kNothing;
    double t0 = (-kEggHalfHeight - ray.origin.y) / ray.direction.y;
    double t1 = (kEggHalfHeight - ray.origin.y) / ray.direction.y;
    return {std::min(t0, t1), std::max(t0, t1)};
}

// The t where the ray lies within distance `radius` of the y axis.
Interval cylinder(const Ray& ray, double radius) {
    double a = ray.direction.x * ray.direction.x + ray.direction.z * ray.direction.z;
    double b = ray.origin.x * ray.direction.x + ray.origin.z * ray.direction.z;
    double c = ray.origin.x * ray.origin.x + ray.origin.z * ray.origin.z - radius * radius;
    if (a == 0.0) return c <= 0.0 ? kEverything : kNothing;
    double discriminant = b * b - a * c;
    if (discriminant < 0.0) return kNothing;
    double root = std::sqrt(discriminant);
    return {(-b - root) / a, (-b + root) / a};  // the cylinder is only a bound: no care for cancellation
}

// Distance from the axis minus the radius at that height: negative inside. Along a ray it is convex
// in t on the slab (a convex function minus the concave r of a linear y), so {gap < 0} is one interval.
double radial_gap(const Ray& ray, double t) {
    glm::dvec3 p = ray.origin + t * ray.direction;
    return std::sqrt(p.x * p.x + p.z * p.z) - egg_radius_at(p.y);
}

// A t in [lo, hi] with a negative gap, by golden-section descent on the convex gap; none when the
// bracket has shrunk to a 1e-15 share of the chord (a miss, or a touch too fine for any pixel to see).
std::optional<double> point_inside(const Ray& ray, double lo, double hi) {
    constexpr double kShrink = 0.6180339887498949;  // 1 / φ, and 0.618⁷² < 1e-15
    constexpr int kSteps = 72;
    double a = lo, b = hi;
    double c = b - kShrink * (b - a), d = a + kShrink * (b - a);
    double gap_c = radial_gap(ray, c), gap_d = radial_gap(ray, d);
    for (int step = 0; step < kSteps; ++step) {
        if (gap_c < 0.0) return c;
        if (gap_d < 0.0) return d;
        if (gap_c < gap_d) {
            b = d;
            d = c;
            gap_d = gap_c;
            c = b - kShrink * (b - a);
            gap_c = radial_gap(ray, c);
        } else {
            a = c;
            c = d;
            gap_c = gap_d;
            d = a + kShrink * (b - a);
            gap_d = radial_gap(ray, d);
        }
    }
    return std::nullopt;
}

// The entry point between `outside` (gap ≥ 0) and `inside` (gap < 0), bisected down to adjacent
// doubles (at most 64 halvings of a chord shorter than 2¹⁰ units reach them).
double entry_point(const Ray& ray, double outside, double inside) {
    for (int step = 0; step < 128; ++step) {
        double middle = 0.5 * (outside + inside);
        if (middle == outside || middle == inside) break;
        (radial_gap(ray, middle) < 0.0 ? inside : outside) = middle;
    }
    return outside;
}

// (u, v) of a point on the egg: X(u, v) = (f·cos πv, g, f·sin πv) with f < 0 below u = ½, so the half
// z ≤ 0 is u ≤ ½ with (cos πv, sin πv) = (−x, −z) / |f|, and the half z > 0 is 1 − u with (x, z) / |f|.
SurfaceHit egg_hit(double t, glm::dvec3 p, NormalMode normals) {
    double u_low = egg_u_at(p.y);
    bool lower = p.z <= 0.0;
    double angle = lower ? std::atan2(0.0 - p.z, 0.0 - p.x) : std::atan2(p.z, p.x);  // 0.0 − z: never −0
    SurfaceHit hit;
    hit.t = t;
    hit.position = p;
    hit.u = lower ? u_low : 1.0 - u_low;
    hit.v = std::clamp(angle / std::numbers::pi, 0.0, 1.0);
    hit.normal = normals == NormalMode::fixed ? egg_normal_fixed(hit.u, hit.v) : egg_normal_raw(hit.u, hit.v);
    return hit;
}

}  // namespace

std::optional<SurfaceHit> intersect_egg(const Ray& ray, NormalMode normals) {
    Interval span = slab(ray) & cylinder(ray, kEggBoundingRadius) & Interval{ray.t_min, ray.t_max};
    if (span.empty()) return std::nullopt;
    double start_gap = radial_gap(ray, span.lo);
    if (start_gap < 0.0) return std::nullopt;  // starts inside: only the clipped-away front was visible
    double t = span.lo;
    if (start_gap > 0.0) {
        std::optional<double> inside = point_inside(ray, span.lo, span.hi);
        if (!inside) return std::nullopt;
        t = entry_point(ray, span.lo, *inside);
    }
    return egg_hit(t, ray.origin + t * ray.direction, normals);
}

std::optional<SurfaceHit> intersect_sphere(const Ray& ray, double radius) {
    // |o + t·d|² = r²: a·t² + 2b·t + c = 0; roots q / a and c / q with q = −(b + sign(b)·√(b² − ac)),
    // which never subtracts nearly equal numbers.
    const glm::dvec3 &o = ray.origin, &d = ray.direction;
    double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
    double discriminant = b * b - a * c;
    if (discriminant < 0.0 || a == 0.0) return std::nullopt;
    double q = -(b + std::copysign(std::sqrt(discriminant), b));
    double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
    double entry = std::min(t0, t1);
    if (entry < ray.t_min || entry > ray.t_max) return std::nullopt;  // behind, starting inside, or beyond
    SurfaceHit hit;
    hit.t = entry;
    hit.position = o + entry * d;
    hit.normal = hit.position / radius;
    return hit;
}

}  // namespace phonglab
