// Newton along the view ray onto the egg or the sphere, in double; shaders/surface.glsl runs the same
// steps in float.
#include "core/model/surface_step.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/model/egg.h"

namespace phonglab {
namespace {

// dr²/dy at the poles: r²(y) continues past them along its tangent, so F stays convex and smooth
// beyond the egg's slab, where a step from the eye may land.
constexpr double kSquaredRadiusSlopeAtBottom = 2025.0 / 160.0;
constexpr double kSquaredRadiusSlopeAtTop = -2025.0 / 160.0 * 0.75 * 0.375;

// r²(y) = 2025·(1 − 4w)·w²·(1 − w)² with w = sqrt((y + 5) / 160), and its slope; 1 − 4w as
// (5 − y) / (10·(1 + 4w)), which keeps its digits near the top pole (egg.cpp does the same).
double egg_squared_radius(double y, double& slope) {
    if (y <= -5.0) {
        slope = kSquaredRadiusSlopeAtBottom;
        return slope * (y + 5.0);
    }
    if (y >= 5.0) {
        slope = kSquaredRadiusSlopeAtTop;
        return slope * (y - 5.0);
    }
    double w = std::sqrt((y + 5.0) / 160.0);
    double one_minus_4w = (5.0 - y) / (10.0 * (1.0 + 4.0 * w));
    slope = 2025.0 / 160.0 * (1.0 - w) * (one_minus_4w * (1.0 - 2.0 * w) - 2.0 * w * (1.0 - w));
    return 2025.0 * one_minus_4w * w * w * (1.0 - w) * (1.0 - w);
}

// Whether a ray meets the sphere |p| = radius about the origin, and where it enters: the egg lies
// within kEggBoundingSphereRadius of its centre, the sphere within its radius.
bool enters_bounding_sphere(glm::dvec3 origin, glm::dvec3 direction, double radius, double& entry) {
    double a = glm::dot(direction, direction), b = glm::dot(origin, direction),
           c = glm::dot(origin, origin) - radius * radius;
    double discriminant = b * b - a * c;
    entry = discriminant < 0.0 ? 0.0 : (-b - std::sqrt(discriminant)) / a;
    return discriminant >= 0.0;
}

// The normal shaded at an object-space point: ∇F's direction, or for raw egg normals the seed's sign
// (the seed's cross product points inward on the half u > ½, which is z > 0: ray_hit.cpp's egg_hit).
glm::dvec3 shaded_normal(const ObjectSettings& object, glm::dvec3 object_point) {
    glm::dvec3 normal = glm::normalize(surface_sample(object, object_point).gradient);
    if (object.shape == Shape::egg && object.normals == NormalMode::raw && object_point.z > 0.0) normal = -normal;
    return normal;
}

}  // namespace

SurfaceSample surface_sample(const ObjectSettings& object, glm::dvec3 p) {
    if (object.shape == Shape::sphere) return {glm::dot(p, p) - object.radius * object.radius, 2.0 * p};
    double slope = 0.0;
    double squared_radius = egg_squared_radius(p.y, slope);
    return {p.x * p.x + p.z * p.z - squared_radius, {2.0 * p.x, -slope, 2.0 * p.z}};
}

// The ray p(s) = mesh point + s·(mesh point − eye): s = 0 at the mesh, −1 at the eye (surface.glsl says
// why from the mesh's point).
SurfacePoint step_onto_surface(const ObjectSettings& object, const glm::dmat4& view, glm::dvec3 mesh_point_eye,
                               glm::dvec3 mesh_point) {
    glm::dvec3 eye(glm::inverse(view) * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    glm::dvec3 direction = mesh_point - eye;
    double s = 0.0, outside = -1.0;  // outside: an s in front of the surface (the eye at first)
    bool on_surface = true;
    int steps = 0;
    while (steps < kMaxSurfaceSteps) {
        SurfaceSample at = surface_sample(object, mesh_point + s * direction);
        ++steps;
        double slope = glm::dot(at.gradient, direction), next = 0.0;
        if (slope < 0.0) {  // F falls towards the surface: from inside a step lands in front, by convexity
            if (at.value > 0.0) outside = s;
            next = std::max(s - at.value / slope, outside);
        } else if (at.value <= 0.0) {
            next = outside;  // inside, past the deepest point: a step would head for the back
        } else {
            on_surface = false;  // outside, past the nearest approach: this ray misses
            break;
        }
        bool converged = std::abs(next - s) <= kSurfaceStepTolerance * (1.0 + s);
        s = next;
        if (converged) break;
    }
    glm::dvec3 normal = shaded_normal(object, mesh_point + s * direction);
    return {(1.0 + s) * mesh_point_eye, glm::dmat3(view) * normal, steps, on_surface};
}

// The ray p(s) = point + s·(point − eye), s = −1 at the eye (surface.glsl says why from the point).
SurfacePoint cast_onto_surface(const ObjectSettings& object, const glm::dmat4& view, glm::dvec3 point_eye,
                               glm::dvec3 point) {
    glm::dvec3 eye(glm::inverse(view) * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    glm::dvec3 direction = point - eye;
    double bound = (object.shape == Shape::sphere ? object.radius : kEggBoundingSphereRadius) * 1.0001;
    double entry = 0.0;
    bool on_surface = enters_bounding_sphere(point, direction, bound, entry);
    double s = std::max(entry, -1.0);
    int steps = 0;
    while (on_surface && steps < kMaxRayCastSteps) {
        SurfaceSample at = surface_sample(object, point + s * direction);
        ++steps;
        double slope = glm::dot(at.gradient, direction);
        if (at.value <= 0.0) break;  // inside by rounding at the root: the root itself
        if (!(slope < 0.0)) {
            on_surface = false;  // F rising while still outside: past the nearest approach, a miss
            break;
        }
        double next = s - at.value / slope;
        bool converged = std::abs(next - s) <= kSurfaceStepTolerance * (1.0 + s);
        s = next;
        if (converged) break;
    }
    glm::dvec3 normal = shaded_normal(object, point + s * direction);
    return {(1.0 + s) * point_eye, glm::dmat3(view) * normal, steps, on_surface};
}

}  // namespace phonglab
